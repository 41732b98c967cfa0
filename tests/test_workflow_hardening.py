"""Hardening of the pipeline: determinism, interruption, reruns, restore, locking.

Every test runs the real workflow (tests/configs/small.yaml) in its own copy of the project and
compares its files with those of the session's uninterrupted run (``small_run``).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import tarfile
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest
import yaml
from workflow_fixtures import SMALL_CONFIG
from workflow_helpers import (
    REPO,
    job_counts,
    make_project,
    run_snakemake,
    start_snakemake,
    tree_digest,
    wait_for,
)

# The report is made by a test of test_workflow.py, not by the run itself.
NOT_RUN_OUTPUTS = ("report.html",)


def _archived_members(project: Path) -> dict[str, bytes]:
    """The members of ``project``'s small.tar.gz by path in the study, without the manifest
    (to be repacked by ``build_archive``, which writes its own)."""
    with tarfile.open(_results(project) / "small.tar.gz") as tar:
        return {
            m.name.split("/", 1)[1]: tar.extractfile(m).read()
            for m in tar.getmembers()
            if m.isfile() and not m.name.endswith("manifest.json")
        }


def _results(project: Path) -> Path:
    return project / "results"


def _same_results(project: Path, reference: Path) -> None:
    got = tree_digest(_results(project), skip=NOT_RUN_OUTPUTS)
    want = tree_digest(_results(reference), skip=NOT_RUN_OUTPUTS)
    assert sorted(got) == sorted(want)
    different = [name for name in want if got[name] != want[name]]
    assert not different, different


@pytest.fixture(scope="module")
def contended_run(tmp_path_factory: pytest.TempPathFactory):
    """A second clean run, with a second snakemake started in its folder while it runs."""
    project = make_project(tmp_path_factory.mktemp("contended"))
    first = start_snakemake(project, "--cores", "2", "all", "archive", configfile=SMALL_CONFIG)
    locks = project / ".snakemake" / "locks"
    locked = wait_for(lambda: locks.is_dir() and any(locks.iterdir()), timeout=120)
    second = run_snakemake(project, "--cores", "1", configfile=SMALL_CONFIG)
    first_still_running = first.poll() is None
    status = first.wait(timeout=600)
    return project, locked, second, first_still_running, status


def test_two_clean_runs_are_byte_identical(contended_run, small_run: Path) -> None:
    """Parquet, CSV, JSON, figures (PNG, PDF) and the archive with its manifest, to the byte."""
    project, *_, status = contended_run
    assert status == 0, (project / "snakemake.out").read_text()[-3000:]
    _same_results(project, small_run)
    with tarfile.open(_results(project) / "small.tar.gz") as tar:
        manifest = tar.extractfile("small/manifest.json").read()
    with tarfile.open(_results(small_run) / "small.tar.gz") as tar:
        assert tar.extractfile("small/manifest.json").read() == manifest


def test_second_snakemake_is_refused_by_the_lock(contended_run, small_run: Path) -> None:
    """A second snakemake in a folder where one runs fails with Snakemake's lock message."""
    project, locked, second, first_still_running, status = contended_run
    assert locked
    assert first_still_running, "the first run ended before the second was refused"
    assert second.returncode != 0
    assert "LockException" in second.stderr or "cannot be locked" in second.stderr, second.stderr
    # ... and loses nothing from the first, which finishes with the same results.
    assert status == 0
    _same_results(project, small_run)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_interrupted_run_resumes_to_identical_results(
    signum: int, tmp_path: Path, small_run: Path
) -> None:
    """Stop a run in the middle of its sweeps; the next plain run finishes it, identically.

    SIGINT goes to the whole process group, as Ctrl-C does; SIGTERM to Snakemake alone, as
    ``kill`` does.  No truncated Parquet file may be left under a final name.
    """
    project = make_project(tmp_path / "project")
    run = start_snakemake(project, "--cores", "2", "all", "archive", configfile=SMALL_CONFIG)
    sweeps = _results(project) / "small" / "sweeps"

    def done_sweeps() -> list[Path]:
        return list(sweeps.rglob("shard-*.parquet")) if sweeps.exists() else []

    assert wait_for(lambda: len(done_sweeps()) >= 1, timeout=180)
    if signum == signal.SIGINT:
        os.killpg(run.pid, signum)
    else:
        run.send_signal(signum)
    try:
        status = run.wait(timeout=120)
    finally:
        if run.poll() is None:  # pragma: no cover - only if Snakemake ignores the signal
            os.killpg(run.pid, signal.SIGKILL)
    assert status != 0
    interrupted_at = len(done_sweeps())
    assert 1 <= interrupted_at < 4, "the signal came after the sweeps"
    for path in done_sweeps():  # every file under a final name is complete
        assert pq.read_table(path).num_rows == 89
    assert not (_results(project) / "small.tar.gz").exists()
    # Orphaned jobs, if any, must not write after Snakemake has gone.
    wait_for(lambda: False, timeout=1.0)
    resumed = run_snakemake(project, "--cores", "2", "all", "archive", configfile=SMALL_CONFIG)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    assert not list(_results(project).rglob("*.tmp"))
    _same_results(project, small_run)


@pytest.fixture()
def finished_copy(tmp_path: Path, small_run: Path) -> Path:
    """A copy of the finished session run (results and Snakemake metadata, mtimes kept)."""
    project = tmp_path / "copy"
    shutil.copytree(small_run, project, symlinks=True)
    (project / "results" / "small" / "report.html").unlink(missing_ok=True)
    return project


def _dry_run(
    project: Path, config: str = SMALL_CONFIG, *extra: str
) -> subprocess.CompletedProcess[str]:
    done = run_snakemake(
        project, "-n", "--cores", "2", "all", "archive", *extra, configfile=config
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return done


def _write_config(project: Path, change: dict) -> str:
    """Edit the study file in place, as its user would (another file under the same study
    name would be another study, refused: tests/test_study_ownership.py)."""
    config = yaml.safe_load((project / SMALL_CONFIG).read_text())
    for key, value in change.items():
        config[key].update(value) if isinstance(value, dict) else config.__setitem__(key, value)
    (project / SMALL_CONFIG).write_text(yaml.safe_dump(config))
    return SMALL_CONFIG


def test_nothing_to_do_does_nothing(finished_copy: Path) -> None:
    done = _dry_run(finished_copy)
    assert "Nothing to be done" in done.stdout + done.stderr
    assert job_counts(done.stdout + done.stderr) == {}


def test_a_stray_file_is_removed_when_nothing_else_is_to_do(finished_copy: Path) -> None:
    """A 0-byte file put into sweeps/ broke pandas.read_parquet of the folder, and a run with
    nothing to do left it there (Snakemake runs no onsuccess hook then): the stale-output
    rule removes it, and the next run has nothing to do."""
    sweeps = finished_copy / "results" / "small" / "sweeps"
    (sweeps / "extra.parquet").write_bytes(b"")
    counts = job_counts(_dry_run(finished_copy).stdout)
    assert counts == {"remove_stale_outputs": 1, "all": 1}, counts
    done = run_snakemake(finished_copy, "--cores", "2", configfile=SMALL_CONFIG)
    assert done.returncode == 0, done.stderr[-3000:]
    assert not (sweeps / "extra.parquet").exists()
    assert "arcmax: removed 1 stale file(s) of results/small" in done.stderr
    assert len(pd.read_parquet(sweeps)) > 0
    done = _dry_run(finished_copy)
    assert "Nothing to be done" in done.stdout + done.stderr


def test_changing_one_grid_value_reruns_only_its_jobs(finished_copy: Path) -> None:
    """n = 1 -> 0.5 touches the three drag models' shards, not vacuum (which ignores n)."""
    config = _write_config(finished_copy, {"grid": {"n": [0.5]}})
    counts = job_counts(_dry_run(finished_copy, config).stdout)
    assert counts["sweep_shard"] == 3
    for rule in (
        "fit_polynomials",
        "collect_maxima",
        "plot_arc_lengths",
        "plot_summary",
        "plot_trajectories",
        "build_archive",
    ):
        assert counts[rule] == 1


def test_changing_the_angle_grid_reruns_sweeps_and_dependents(finished_copy: Path) -> None:
    config = _write_config(finished_copy, {"angles": {"start": 1.8, "stop": 80.1, "step": 0.9}})
    counts = job_counts(_dry_run(finished_copy, config).stdout)
    assert counts["sweep_shard"] == 4
    for rule in (
        "fit_polynomials",
        "collect_maxima",
        "plot_arc_lengths",
        "plot_summary",
        "build_archive",
    ):
        assert counts[rule] == 1
    assert "plot_trajectories" not in counts  # trajectories do not depend on the sweep angles


def test_changing_a_fit_degree_reruns_only_fits_and_after(finished_copy: Path) -> None:
    config = _write_config(finished_copy, {"fit": {"degrees": [3, 6]}})
    counts = job_counts(_dry_run(finished_copy, config).stdout)
    assert "sweep_shard" not in counts and "plot_trajectories" not in counts
    assert counts["fit_polynomials"] == 1 and counts["collect_maxima"] == 1


def test_restored_archive_is_not_recomputed(tmp_path: Path, small_run: Path) -> None:
    """Extract an archive into a fresh clone: with `--touch` once, nothing is recomputed.

    The documented command (README of the archive, workflow/README.md):
    ``tar -xzf small.tar.gz -C results/ && snakemake --cores 2 --touch``.
    """
    project = make_project(tmp_path / "fresh")
    (project / "results").mkdir()
    with tarfile.open(_results(small_run) / "small.tar.gz") as tar:
        tar.extractall(project / "results", filter="data")
    touched = run_snakemake(project, "--cores", "2", "--touch", configfile=SMALL_CONFIG)
    assert touched.returncode == 0, touched.stderr[-3000:]
    # --touch marks outputs (logs included) up to date without running a job: every log it
    # leaves is empty, while a job that ran writes its first line at once.
    written = [p for p in (project / "logs").rglob("*.log") if p.stat().st_size > 0]
    assert not written, f"jobs ran during --touch: {written}"
    done = _dry_run(project)
    counts = job_counts(done.stdout)
    assert set(counts) <= {"build_archive", "archive"}, counts  # the archive is not restored
    # The restored results are the archived ones, byte for byte.
    restored = tree_digest(_results(project) / "small")
    original = tree_digest(_results(small_run) / "small", skip=NOT_RUN_OUTPUTS)
    assert {k: v for k, v in restored.items() if k in original} == original


# --- sharded studies and a dataset that is exactly its grid ---------------------------------

SHARDS_CONFIG = "tests/configs/shards.yaml"


def _study(project: Path, config: str):
    """The Study of ``config`` layered over config/config.yaml, as Snakemake reads them."""
    from arcmax.study import load_study

    merged = yaml.safe_load((project / "config" / "config.yaml").read_text())
    for key, value in yaml.safe_load((project / config).read_text()).items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = {**merged[key], **value}
        else:
            merged[key] = value
    return load_study(merged, REPO / "workflow" / "schemas" / "config.schema.yaml")


def _shard_jobs(output: str) -> set[tuple[str, str]]:
    """(model, shard) of every sweep_shard job of a dry run's output."""
    jobs = set()
    for block in output.split("rule sweep_shard:")[1:]:
        for line in block.splitlines():
            if line.strip().startswith("wildcards:"):
                fields = dict(f.strip().split("=", 1) for f in line.split(":", 1)[1].split(","))
                jobs.add((fields["model"], fields["shard"]))
                break
    return jobs


def _change_shards_config(project: Path, n: list[float], **extra) -> str:
    config = yaml.safe_load((project / SHARDS_CONFIG).read_text())
    config["grid"]["n"] = n
    config.update(extra)
    (project / "changed.yaml").write_text(yaml.safe_dump(config))
    return "changed.yaml"


@pytest.fixture(scope="module")
def shards_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished run of the multi-shard study tests/configs/shards.yaml (9 shard jobs)."""
    project = make_project(tmp_path_factory.mktemp("shards_run"))
    done = run_snakemake(project, "--cores", "2", configfile=SHARDS_CONFIG)
    assert done.returncode == 0, done.stderr[-3000:]
    return project


@pytest.fixture()
def shards_copy(tmp_path: Path, shards_run: Path) -> Path:
    project = tmp_path / "copy"
    shutil.copytree(shards_run, project, symlinks=True)
    return project


def test_shard_layout_and_jobs(shards_run: Path) -> None:
    study = _study(shards_run, SHARDS_CONFIG)
    assert len(study.shards) == 9
    files = sorted(
        p.relative_to(shards_run / "results" / "shards").as_posix()
        for p in (shards_run / "results" / "shards" / "sweeps").rglob("*.parquet")
    )
    assert files == sorted(f"sweeps/model={m}/shard-{k}.parquet" for m, k in study.shards)
    table = pd.read_parquet(shards_run / "results" / "shards" / "sweeps")
    assert len(table) == 13 * 8 and table.groupby(["model", "n"]).size().eq(8).all()
    # Rows sorted by (n, v0, p, theta) in each shard; row groups of 16 points carry statistics.
    for path in (shards_run / "results" / "shards" / "sweeps").rglob("*.parquet"):
        frame = pd.read_parquet(path)
        assert frame.equals(frame.sort_values(["n", "v0", "p", "theta_rad"], ignore_index=True))
        stats = pq.ParquetFile(path).metadata.row_group(0).column(0).statistics
        assert stats is not None and stats.has_min_max


@pytest.mark.parametrize(
    "n",
    [
        [0.1, 0.2, 0.5, 1.0, 3.0, 5.0],  # one value changed (2 -> 3)
        [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0],  # one value added
        [0.1, 0.5, 1.0, 2.0, 5.0],  # one value removed
    ],
    ids=["changed", "added", "removed"],
)
def test_one_grid_value_reruns_only_the_shards_that_hold_it(shards_run: Path, n) -> None:
    """The rerun shards are exactly those whose points changed; the others stay."""
    config = _change_shards_config(shards_run, n)
    # Another study file under the same name: a dry run of it must be told to overwrite.
    done = _dry_run(shards_run, config, "--config", "overwrite=true")
    old = _study(shards_run, SHARDS_CONFIG).shards
    new = _study(shards_run, config).shards
    changed = {key for key, pts in new.items() if old.get(key) != pts}
    assert _shard_jobs(done.stdout) == changed
    assert 0 < len(changed) <= 4 < len(new)  # two models: at most two shards each
    counts = job_counts(done.stdout)
    for rule in ("fit_polynomials", "collect_maxima", "plot_summary", "build_archive"):
        assert counts[rule] == 1


def test_dag_of_a_large_study_has_few_jobs() -> None:
    """10^5 points give about a hundred shards (128 of 744-811 points at the default 800),
    each within 10% of their mean, ``points / shards``, assigned fast; the schema documents
    the same default."""
    import time

    from arcmax.study import DEFAULT_SHARD_SIZE, make_point, shard_points

    points = [
        make_point("power", 1e-3 * (1 + i), 1.0, 0.25 + 0.01 * j)
        for i in range(1000)
        for j in range(100)
    ]
    start = time.perf_counter()
    shards = shard_points(points, DEFAULT_SHARD_SIZE)
    assert time.perf_counter() - start < 5.0
    sizes = [len(pts) for pts in shards.values()]
    assert DEFAULT_SHARD_SIZE == 800
    assert len(shards) == 128 and sum(sizes) == 100_000
    mean = 100_000 / 128
    assert 0.9 * mean < min(sizes) and max(sizes) < 1.1 * mean
    schema = yaml.safe_load((REPO / "workflow" / "schemas" / "config.schema.yaml").read_text())
    assert schema["properties"]["shard_size"]["default"] == DEFAULT_SHARD_SIZE


def test_shrunk_grid_leaves_no_stale_outputs(shards_copy: Path) -> None:
    """Rerun under the same name without quadratic and on a shorter angle grid."""
    config = yaml.safe_load((shards_copy / SHARDS_CONFIG).read_text())
    config["grid"]["model"] = ["vacuum", "linear"]
    config["angles"]["stop"] = 60.0
    (shards_copy / SHARDS_CONFIG).write_text(yaml.safe_dump(config))  # edited in place
    done = run_snakemake(shards_copy, "--cores", "2", configfile=SHARDS_CONFIG)
    assert done.returncode == 0, done.stderr[-3000:]
    root = shards_copy / "results" / "shards"
    sweeps = pd.read_parquet(root / "sweeps")
    assert set(sweeps["model"].astype(str)) == {"vacuum", "linear"}
    assert sweeps["theta_deg"].max() == 60.0
    assert not (root / "sweeps" / "model=quadratic").exists()
    assert not (root / "optima" / "model=quadratic").exists()
    figures = {p.stem for p in (root / "figures").iterdir()}
    assert "fig6_arc_length_quadratic" not in figures and "fig5_arc_length_linear" in figures
    records = (shards_copy / "logs" / "shards" / "stale_outputs").glob("*.txt")
    log = "".join(record.read_text() for record in records)
    assert "results/shards/sweeps/model=quadratic/shard-0000.parquet" in log
    assert "results/shards/figures/fig3_trajectories_quadratic.png" in log
    assert "stale" in done.stderr
    # Exactly the current grid remains.
    study = _study(shards_copy, SHARDS_CONFIG)
    on_disk = {p.as_posix() for p in root.rglob("*.parquet") if "sweeps" in p.parts}
    assert on_disk == {(shards_copy / study.sweep_path(k)).as_posix() for k in study.shards}


def test_a_copied_shard_is_refused_naming_the_file(shards_copy: Path) -> None:
    """A quadratic shard copied over a linear one: the study-wide jobs fail, naming it."""
    root = shards_copy / "results" / "shards"
    for table in ("sweeps", "optima"):
        shutil.copy(
            root / table / "model=quadratic" / "shard-0001.parquet",
            root / table / "model=linear" / "shard-0001.parquet",
        )
    before = (root / "maxima.parquet").read_bytes()
    done = run_snakemake(shards_copy, "--cores", "2", configfile=SHARDS_CONFIG)
    assert done.returncode != 0
    logs = "".join(p.read_text() for p in (shards_copy / "logs" / "shards").glob("*.log"))
    assert "model=linear/shard-0001.parquet" in logs
    assert "arcmax.model = 'quadratic', expected 'linear'" in logs
    # Snakemake removed the old maxima before the job; the failed job wrote nothing new.
    maxima = root / "maxima.parquet"
    assert not maxima.exists() or maxima.read_bytes() == before


@pytest.mark.parametrize(
    "change",
    [{"g": 9.81}, {"angles": {"start": 1.8, "stop": 80.1, "step": 0.9}}],
    ids=["g", "angles"],
)
def test_restore_then_config_change_never_archives_a_mismatch(
    tmp_path: Path, small_run: Path, change: dict
) -> None:
    """Restore the archive, change the config: the data are never blessed under the new
    config.  Unpacked, the folder has no owner record, and its data are another grid's: every
    run of the changed config is refused before any job, naming a shard; told to overwrite,
    `--touch` still refuses, naming the files, and the archive is either recomputed (and
    verifies) or refused by the archive build."""
    project = make_project(tmp_path / "fresh")
    (project / "results").mkdir()
    with tarfile.open(_results(small_run) / "small.tar.gz") as tar:
        tar.extractall(project / "results", filter="data")
    config = _write_config(project, change)
    for args in (("--touch",), ("archive",)):
        done = run_snakemake(project, "--cores", "2", *args, configfile=config)
        assert done.returncode != 0
        assert (
            "arcmax: refusing to write into results/small/: results/small holds results of "
            "another grid: " in done.stderr
        )
        assert "/model=linear/shard-0000.parquet: " in done.stderr
        assert "Traceback" not in done.stderr
    overwrite = ("--config", "overwrite=true")
    touched = run_snakemake(project, "--cores", "2", "--touch", *overwrite, configfile=config)
    assert touched.returncode != 0
    assert "refusing --touch" in touched.stderr
    assert "sweeps/model=linear/shard-0000.parquet" in touched.stderr
    assert "Traceback" not in touched.stderr
    done = run_snakemake(project, "--cores", "2", "archive", *overwrite, configfile=config)
    if done.returncode == 0:  # then the data were recomputed: config and data must agree
        from arcmax.data.verify import verify_archive

        assert verify_archive(_results(project) / "small.tar.gz") == []
        return
    assert not (_results(project) / "small.tar.gz").exists()
    log = (project / "logs" / "small" / "build_archive.log").read_text()
    assert "disagree with its config" in log
    assert "sweeps/model=linear/shard-0000.parquet" in log


def test_verify_checks_config_against_data(tmp_path: Path, small_run: Path) -> None:
    """An archive whose config.yaml says g = 9.81 over data made with g = 1 fails verify."""
    from arcmax.data.container import build_archive
    from arcmax.data.verify import verify_archive

    members = _archived_members(small_run)
    assert verify_archive(_results(small_run) / "small.tar.gz") == []
    config = yaml.safe_load(members["config.yaml"])
    config["g"] = 9.81
    members["config.yaml"] = yaml.safe_dump(config, sort_keys=False).encode()
    build_archive(tmp_path / "small.tar.gz", "small", members)
    problems = verify_archive(tmp_path / "small.tar.gz")
    assert any(
        "sweeps/model=linear/shard-0000.parquet" in line and "g = 9.81" in line
        for line in problems
    ), problems
    assert any("maxima.parquet" in line for line in problems), problems


def test_verify_checks_each_shards_rows_and_id(tmp_path: Path, small_run: Path) -> None:
    """Beyond the checksums (which a tamperer can recompute): a shard whose rows are not its
    points' (one row dropped), or whose file name is not its id (a shard renamed), fails."""
    import io

    import pyarrow.parquet as pq

    from arcmax.data.container import build_archive
    from arcmax.data.verify import verify_archive

    members = _archived_members(small_run)
    optima = "optima/model=linear/shard-0000.parquet"
    table = pq.read_table(io.BytesIO(members[optima]))
    dropped = io.BytesIO()
    pq.write_table(table.slice(1), dropped)  # the schema keeps its arcmax.* metadata
    cut = dict(members, **{optima: dropped.getvalue()})
    build_archive(tmp_path / "cut.tar.gz", "small", cut)
    problems = verify_archive(tmp_path / "cut.tar.gz")
    rows = f"has {table.num_rows - 1} rows where its {table.num_rows} points make {table.num_rows}"
    assert any(line.startswith(f"small/{optima}: ") and rows in line for line in problems), (
        problems
    )

    sweep = "sweeps/model=linear/shard-0000.parquet"
    renamed = {
        (k.replace("shard-0000", "shard-0001") if k == sweep else k): v for k, v in members.items()
    }
    build_archive(tmp_path / "renamed.tar.gz", "small", renamed)
    problems = verify_archive(tmp_path / "renamed.tar.gz")
    assert any(
        "sweeps/model=linear/shard-0001.parquet" in line
        and "is named shard 0001 but holds shard 0000" in line
        for line in problems
    ), problems


def test_a_shard_whose_pages_cannot_be_read_is_neither_archived_nor_verified(
    tmp_path: Path, small_run: Path
) -> None:
    """A damaged page header, the footer intact: the footer checks passed it, and an archive
    of it verified OK, though pandas and pyarrow cannot read the shard."""
    import pyarrow.parquet as pq

    from arcmax.data.archive import _check_consistent
    from arcmax.data.container import build_archive
    from arcmax.data.verify import verify_archive

    members = _archived_members(small_run)
    sweep = "sweeps/model=linear/shard-0000.parquet"
    damaged = bytearray(members[sweep])
    damaged[8] ^= 0xFF  # inside the first page header, after the magic bytes
    path = tmp_path / "shard.parquet"
    path.write_bytes(bytes(damaged))
    pq.read_metadata(path)  # the footer still reads
    with pytest.raises(OSError):
        pq.read_table(path)
    bad = dict(members, **{sweep: bytes(damaged)})
    config = yaml.safe_load(members["config.yaml"])
    with pytest.raises(ValueError, match=r"shard-0000\.parquet: unreadable"):
        _check_consistent(config, bad)
    build_archive(tmp_path / "damaged.tar.gz", "small", bad)  # as a tamperer would, re-hashed
    problems = verify_archive(tmp_path / "damaged.tar.gz")
    assert any(line.startswith(f"small/{sweep}: unreadable") for line in problems), problems


def test_the_archive_runs_again_from_its_own_source_to_the_same_bytes(
    tmp_path: Path, small_run: Path
) -> None:
    """The crate's workflow is complete: unpacked anywhere, `snakemake --configfile
    ../config.yaml` in its source/ reruns the study (the archived config.yaml, with the
    resolved block it is checked against) and makes every result file byte for byte."""
    import hashlib
    import json

    with tarfile.open(_results(small_run) / "small.tar.gz") as tar:
        tar.extractall(tmp_path, filter="data")
    crate = tmp_path / "small"
    source = crate / "source"
    for name in ("Snakefile", "uv.lock", "pyproject.toml", "config/config.yaml"):
        assert (source / name).is_file(), name
    assert (source / "src" / "arcmax" / "engine.py").read_bytes() == (
        REPO / "src" / "arcmax" / "engine.py"
    ).read_bytes()
    done = run_snakemake(source, "--cores", "2", configfile="../config.yaml", timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    manifest = json.loads((crate / "manifest.json").read_text())["files"]
    rerun = source / "results" / "small"
    made = sorted(p.relative_to(rerun).as_posix() for p in rerun.rglob("*") if p.is_file())
    assert made and set(made) <= set(manifest)
    for name in made:
        digest = hashlib.sha256((rerun / name).read_bytes()).hexdigest()
        assert digest == manifest[name]["sha256"], name
    # and every result of the archive was made again
    results = {n for n in manifest if "/" in n and not n.startswith("source/")}
    assert results <= set(made), sorted(results - set(made))
