"""Hardening of the pipeline (issue 4): determinism, interruption, reruns, restore, locking.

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

import pyarrow.parquet as pq
import pytest
import yaml
from workflow_fixtures import SMALL_CONFIG
from workflow_helpers import (
    job_counts,
    make_project,
    run_snakemake,
    start_snakemake,
    tree_digest,
    wait_for,
)

# The report is made by a test of test_workflow.py, not by the run itself.
NOT_RUN_OUTPUTS = ("report.html",)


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
        return list(sweeps.rglob("sweep.parquet")) if sweeps.exists() else []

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


def _dry_run(project: Path, config: str = SMALL_CONFIG) -> subprocess.CompletedProcess[str]:
    done = run_snakemake(project, "-n", "--cores", "2", "all", "archive", configfile=config)
    assert done.returncode == 0, done.stderr[-3000:]
    return done


def _write_config(project: Path, change: dict) -> str:
    config = yaml.safe_load((project / SMALL_CONFIG).read_text())
    for key, value in change.items():
        config[key].update(value) if isinstance(value, dict) else config.__setitem__(key, value)
    (project / "changed.yaml").write_text(yaml.safe_dump(config))
    return "changed.yaml"


def test_nothing_to_do_does_nothing(finished_copy: Path) -> None:
    done = _dry_run(finished_copy)
    assert "Nothing to be done" in done.stdout + done.stderr
    assert job_counts(done.stdout + done.stderr) == {}


def test_changing_one_grid_value_reruns_only_its_jobs(finished_copy: Path) -> None:
    """n = 1 -> 0.5 touches the three drag points' sweeps, not vacuum (which ignores n)."""
    config = _write_config(finished_copy, {"grid": {"n": [0.5]}})
    counts = job_counts(_dry_run(finished_copy, config).stdout)
    assert counts["sweep_angles"] == 3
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
    assert counts["sweep_angles"] == 4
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
    assert "sweep_angles" not in counts and "plot_trajectories" not in counts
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
