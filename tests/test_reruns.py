"""Reruns follow what changes the results: the engine's code and the arcmax version.

The project is copied to a temporary folder and run with its own ``src/`` first on
``PYTHONPATH``, so that the test can edit the engine's code (and fake a version bump with a
``.dist-info`` of another version there) without touching the repository.
"""

from __future__ import annotations

import os
import subprocess
import textwrap
from pathlib import Path

from workflow_helpers import job_counts, make_project, snakemake_command

from arcmax.provenance import code_digest

STUDY = "tests/configs/shards.yaml"  # 9 shards: vacuum 1, linear 4, quadratic 4


def _run(project: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PYTHONPATH=str(project / "src"))
    env.pop("SNAKEMAKE_PROFILE", None)
    return subprocess.run(
        snakemake_command("--cores", "2", *args, configfile=STUDY),
        cwd=project,
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
    )


def _planned(project: Path, *args: str) -> dict[str, int]:
    done = _run(project, "-n", *args)
    assert done.returncode == 0, done.stderr[-3000:]
    return job_counts(done.stdout + done.stderr)


def test_code_digest_ignores_comments_and_docstrings(tmp_path):
    path = tmp_path / "m.py"
    path.write_text('"""Doc."""\n\ndef f(x):\n    """Doc."""\n    return 2 * x\n')
    before = code_digest([path], tmp_path)
    path.write_text('"""Other doc."""\n# a comment\n\ndef f(x):  # why\n\n    return 2 * x\n')
    assert code_digest([path], tmp_path) == before
    path.write_text('"""Doc."""\n\ndef f(x):\n    return 3 * x\n')
    assert code_digest([path], tmp_path) != before


def test_engine_changes_and_version_bumps_rerun_the_shards(tmp_path):
    project = make_project(tmp_path / "project")
    first = _run(project, "--until", "sweep_shard")
    assert first.returncode == 0, first.stderr[-3000:]
    assert _planned(project, "--until", "sweep_shard") == {}

    # A comment and a docstring in the engine change nothing: nothing reruns.
    vacuum = project / "src/arcmax/core/vacuum.py"
    original = vacuum.read_text()
    vacuum.write_text(original.replace('"""', '"""Reworded. ', 1) + "\n# a comment\n")
    assert _planned(project, "--until", "sweep_shard") == {}

    # A change of the engine's code reruns every shard, by itself.
    vacuum.write_text(original + "\n_UNUSED_CONSTANT = 1.0\n")
    planned = _run(project, "-n", "--until", "sweep_shard")
    assert job_counts(planned.stdout + planned.stderr).get("sweep_shard") == 9, planned.stdout
    assert "params" in (planned.stdout + planned.stderr).lower()
    vacuum.write_text(original)
    assert _planned(project, "--until", "sweep_shard") == {}

    # A version bump (a .dist-info of another version first on the path) reruns every shard,
    # and `snakemake archive` then succeeds instead of failing on shards of the old version.
    info = project / "src" / "arcmax-9.9.9.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: arcmax\nVersion: 9.9.9\n")
    assert _planned(project, "--until", "sweep_shard").get("sweep_shard") == 9
    archived = _run(project, "archive")
    assert archived.returncode == 0, archived.stderr[-3000:]
    log = project / "logs/shards/sweep_shard/model=vacuum/shard-0000.log"
    assert "computed by arcmax 9.9.9, engine" in log.read_text()
    assert (project / "results/shards.tar.gz").is_file()


def test_the_sweep_script_is_a_single_call():
    script = Path(__file__).resolve().parents[1] / "workflow/scripts/sweep_shard.py"
    code = [
        line
        for line in textwrap.dedent(script.read_text()).split('"""')[-1].splitlines()
        if line.strip()
    ]
    assert code == [
        "from arcmax.shard_job import sweep_shard",
        "sweep_shard(snakemake)  # noqa: F821",
    ]
