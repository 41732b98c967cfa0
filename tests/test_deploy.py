"""The workflow as a catalog workflow: a Snakemake module of a host project, and snakedeploy.

- A host Snakefile with ``module arcmax: snakefile: <clone>/workflow/Snakefile`` builds the
  study of its config by default, removes stale shards after the run (the entry Snakefile's
  onsuccess), and archives a ``source/`` that reruns the study byte for byte.
- An archive whose ``source/`` lacks what a rerun needs fails ``arcmax verify``.
- ``snakedeploy deploy-workflow`` from a local git repository, with the one extra step that
  snakedeploy needs for a local path (it writes ``"workflow/Snakefile"`` relative to the
  deployed ``workflow/`` folder), runs the default study.
- A Snakemake without arcmax (and numpy) stops with one line saying what to install, and
  with numpy beside it reads the workflow with the clone's ``src/`` on ``sys.path``.

The conda route (``--sdm conda``, which installs the clone into the jobs' environment with
the ``pip:`` lines of workflow/envs/arcmax.yaml) needs conda-forge and is not tested here.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest
import yaml
from workflow_helpers import REPO, job_counts, make_project, run_snakemake

from arcmax.data import archive
from arcmax.data.archive import REQUIRED_SOURCES
from arcmax.data.verify import verify_archive

STUDY = "shards"


def _host(tmp_path: Path) -> tuple[Path, Path]:
    """A clone of the project and a host project that uses its workflow as a module."""
    clone = make_project(tmp_path / "arcmax")
    host = tmp_path / "host"
    (host / "config").mkdir(parents=True)
    config = yaml.safe_load((REPO / "config/config.yaml").read_text())
    config.update(yaml.safe_load((REPO / "tests/configs/shards.yaml").read_text()))
    (host / "config/config.yaml").write_text(yaml.safe_dump(config))
    (host / "Snakefile").write_text(
        'configfile: "config/config.yaml"\n\n\n'
        "module arcmax:\n"
        f'    snakefile:\n        "{clone}/workflow/Snakefile"\n'
        "    config:\n        config\n\n\n"
        "use rule * from arcmax as arcmax_*\n"
    )
    return clone, host


def _results_match_the_manifest(crate: Path, rerun: Path) -> None:
    manifest = json.loads((crate / "manifest.json").read_text())["files"]
    made = sorted(p.relative_to(rerun).as_posix() for p in rerun.rglob("*") if p.is_file())
    results = {n for n in manifest if "/" in n and not n.startswith("source/")}
    assert results and results <= set(made), sorted(results - set(made))
    for name in results:
        digest = hashlib.sha256((rerun / name).read_bytes()).hexdigest()
        assert digest == manifest[name]["sha256"], name


def test_a_host_project_uses_the_workflow_as_a_module(tmp_path):
    clone, host = _host(tmp_path)
    stray = host / f"results/{STUDY}/sweeps/model=linear/shard-0007.parquet"
    stray.parent.mkdir(parents=True)
    stray.write_bytes(b"PAR1")
    done = run_snakemake(host, "--cores", "2", "arcmax_all", "arcmax_archive", timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    # the module's `all` is the default target, and the onsuccess cleanup ran
    planned = run_snakemake(host, "-n", "--cores", "2")
    assert "Nothing to be done" in planned.stdout + planned.stderr
    assert not stray.exists()
    assert "removed 1 stale file" in done.stderr
    # the archive holds the clone's workflow and package, not the host's Snakefile
    path = host / f"results/{STUDY}.tar.gz"
    assert verify_archive(path) == []
    with tarfile.open(path) as tar:
        tar.extractall(tmp_path / "restored", filter="data")
    crate = tmp_path / "restored" / STUDY
    source = crate / "source"
    for name in REQUIRED_SOURCES:
        assert (source / name).read_bytes() == (clone / name).read_bytes(), name
    # and it runs the study again, to the same bytes
    again = run_snakemake(source, "--cores", "2", configfile="../config.yaml", timeout=900)
    assert again.returncode == 0, again.stderr[-3000:]
    _results_match_the_manifest(crate, source / "results" / STUDY)


def test_an_incomplete_source_fails_verify(small_run, tmp_path, monkeypatch):
    # The archive of a module run as it was built from the host's folder: source/ held the
    # host's Snakefile and config only.  Building one is refused; verify refuses one built
    # anyway (here with the build's own check switched off).
    with tarfile.open(small_run / "results" / "small.tar.gz") as tar:
        tar.extractall(tmp_path, filter="data")
    crate = tmp_path / "small"
    config = yaml.safe_load((crate / "config.yaml").read_text())
    files = [
        str(p)
        for p in sorted(crate.rglob("*"))
        if (
            p.is_file()
            and p.relative_to(crate).parts[0]
            in ("sweeps", "optima", "fits", "figures", "findings")
        )
        or p.name in ("maxima.parquet", "maxima.csv", "maxima.html")
    ]
    host = tmp_path / "host"
    (host / "config").mkdir(parents=True)
    (host / "Snakefile").write_text("module arcmax: ...\n")
    (host / "config/config.yaml").write_text("study: small\n")
    sources = [str(host / "Snakefile"), str(host / "config/config.yaml")]
    with pytest.raises(ValueError, match=r"source/workflow/Snakefile: missing"):
        archive.build_study_archive(
            tmp_path / "refused.tar.gz", crate, files, config, sources, source_root=host
        )
    assert not (tmp_path / "refused.tar.gz").exists()
    monkeypatch.setattr(archive, "missing_sources", lambda names: [])
    built = archive.build_study_archive(
        tmp_path / "small.tar.gz", crate, files, config, sources, source_root=host
    )
    monkeypatch.undo()
    problems = verify_archive(built)
    for name in ("workflow/Snakefile", "src/arcmax/__init__.py", "uv.lock", "pyproject.toml"):
        assert f"small/source/{name}: missing; the archive's source/ cannot run the study " in (
            "\n".join(problems)
        ), problems
    assert "small/source/Snakefile: missing" not in "\n".join(problems)


def _snakedeploy() -> list[str]:
    for command in (["snakedeploy"], ["uvx", "snakedeploy"]):
        if shutil.which(command[0]) is None:
            continue
        try:
            ok = subprocess.run([*command, "--version"], capture_output=True, timeout=300)
        except subprocess.TimeoutExpired:
            continue
        if ok.returncode == 0:
            return command
    pytest.skip("snakedeploy is not available (uvx snakedeploy needs PyPI once)")


def _git_repository(where: Path) -> Path:
    repo = make_project(where)
    git = ["git", "-c", "user.name=test", "-c", "user.email=test@example.org"]
    for args in (["init", "-q", "-b", "main"], ["add", "-A"], ["commit", "-q", "-m", "arcmax"]):
        subprocess.run([*git, *args], cwd=repo, check=True, capture_output=True)
    return repo


def _deploy(tmp_path: Path) -> tuple[Path, Path]:
    command = _snakedeploy()
    repo = _git_repository(tmp_path / "arcmax")
    dest = tmp_path / "deployed"
    done = subprocess.run(
        [*command, "deploy-workflow", str(repo), str(dest), "--branch", "main"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    snakefile = dest / "workflow" / "Snakefile"
    text = snakefile.read_text()
    # The one extra step for a local repository: snakedeploy writes the module's path
    # relative to the repository, which Snakemake reads relative to dest/workflow/.
    assert '"workflow/Snakefile"' in text
    snakefile.write_text(text.replace('"workflow/Snakefile"', f'"{repo}/workflow/Snakefile"'))
    return repo, dest


def test_snakedeploy_from_a_local_git_repository_runs_the_default_study(tmp_path):
    _, dest = _deploy(tmp_path)
    assert (dest / "config/config.yaml").read_bytes() == (REPO / "config/config.yaml").read_bytes()
    done = run_snakemake(dest, "--cores", "2", timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    maxima = dest / "results/paper/maxima.parquet"
    assert maxima.is_file() and (dest / "results/paper/figures").is_dir()
    import pandas as pd

    linear = pd.read_parquet(maxima).set_index("model").loc["linear"]
    assert linear["theta_max_deg"] == pytest.approx(60.2995, abs=1e-4)  # the paper's value


def test_a_snakemake_without_arcmax_says_what_to_install(tmp_path):
    _, dest = _deploy(tmp_path)
    venv = tmp_path / "snakemake-only"
    uv = shutil.which("uv")
    version = subprocess.run(
        [sys.executable, "-c", "import snakemake; print(snakemake.__version__)"],
        capture_output=True,
        text=True,
    ).stdout.strip()
    python = venv / "bin" / "python"
    made = uv and subprocess.run(
        f"{uv} venv -q {venv} --python {sys.executable} && "
        f"{uv} pip install -q --python {python} snakemake=={version}",
        shell=True,
        capture_output=True,
        timeout=600,
    )
    if not made or made.returncode != 0:
        pytest.skip("cannot make an environment with Snakemake alone (uv and PyPI needed)")

    def dry_run():
        return subprocess.run(
            [str(python), "-m", "snakemake", "-n", "--cores", "2"],
            cwd=dest,
            capture_output=True,
            text=True,
            timeout=300,
        )

    done = dry_run()
    assert done.returncode != 0
    assert "ModuleNotFoundError" not in done.stderr and "Traceback" not in done.stderr
    assert "needs the arcmax package (and numpy) in Snakemake's own environment" in done.stderr
    numpy = subprocess.run(
        [str(sys.executable), "-c", "import numpy; print(numpy.__version__)"],
        capture_output=True,
        text=True,
    ).stdout.strip()
    subprocess.run(
        [uv, "pip", "install", "-q", "--python", str(python), f"numpy=={numpy}"],
        check=True,
        capture_output=True,
        timeout=600,
    )
    done = dry_run()  # arcmax from the clone's src/, numpy from the environment
    assert done.returncode == 0, done.stderr[-3000:]
    counts = job_counts(done.stdout + done.stderr)
    assert counts["sweep_shard"] == 3 and counts["all"] == 1
