"""keep_sweeps: a study that keeps the sweeps of only some points (disk use at map scale).

The sweep jobs write full sweeps as Snakemake temporary files, the fits, maxima and figures
are made from them, and only the kept points' sweeps stay.  Checked against the same grid
with every sweep kept: the same optima, maxima and fits, the kept sweeps equal to those
points' rows of the full ones, ``arcmax verify`` OK on the archive, and a second run that
does nothing.
"""

from __future__ import annotations

import pandas as pd
import pytest
import yaml
from workflow_helpers import job_counts, make_project, run_snakemake

from arcmax.cli import main as arcmax_main

GRID = {
    "model": ["linear", "quadratic"],
    "n": [0.1, 0.3, 1.0, 3.0, 10.0],
    "v0": [1.0],
}


def _study(project, name: str, keep: int | None) -> str:
    config = {
        "study": name,
        "g": 1.0,
        "grid": GRID,
        "angles": {"start": 5.0, "stop": 85.0, "step": 5.0},
        "shard_size": 4,  # two shards a model: some hold no kept point
    }
    if keep is not None:
        config["keep_sweeps"] = keep
    path = project / f"{name}.yaml"
    path.write_text(yaml.safe_dump(config))
    return path.name


def _points(frame: pd.DataFrame) -> set[tuple]:
    return set(zip(frame["model"].astype(str), frame["n"], frame["v0"], strict=True))


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    project = make_project(tmp_path_factory.mktemp("keep") / "project")
    files = {
        name: _study(project, name, keep)
        for name, keep in (("every", None), ("third", 3), ("none", 0))
    }
    done = {}
    for name, file in files.items():
        run = run_snakemake(project, "--cores", "2", configfile=file, timeout=900)
        assert run.returncode == 0, run.stderr[-3000:]
        done[name] = run
    return project, files, done


def test_the_kept_sweeps_are_every_third_grid_point(runs):
    project, _, _ = runs
    full = pd.read_parquet(project / "results/every/sweeps")
    kept = pd.read_parquet(project / "results/third/sweeps")
    maxima = pd.read_parquet(project / "results/third/maxima.parquet")
    order = list(zip(maxima["model"].astype(str), maxima["n"], maxima["v0"], strict=True))
    assert _points(kept) == set(order[::3])
    merged = kept.merge(full, on=["model", "n", "v0", "theta_deg"], suffixes=("", "_full"))
    assert len(merged) == len(kept)
    for column in ("arc_length", "flight_time", "range"):
        assert (merged[column] == merged[f"{column}_full"]).all()
    assert not (project / "results/third/temp").exists() or not any(
        (project / "results/third/temp").rglob("*.parquet")
    )
    assert not (project / "results/none/sweeps").exists()


@pytest.mark.parametrize("study", ["third", "none"])
def test_the_results_of_every_point_are_those_of_the_full_study(runs, study):
    project, _, _ = runs
    for name in ("maxima.parquet", "fits/fits.parquet"):
        got = pd.read_parquet(project / f"results/{study}/{name}")
        want = pd.read_parquet(project / f"results/every/{name}")
        pd.testing.assert_frame_equal(got, want)
    got = pd.read_parquet(project / f"results/{study}/optima")
    want = pd.read_parquet(project / "results/every/optima")
    pd.testing.assert_frame_equal(got, want)
    assert (project / f"results/{study}/figures/fig10_theta_max_vs_beta.png").exists()


def test_a_second_run_does_nothing(runs):
    project, files, _ = runs
    again = run_snakemake(project, "--cores", "2", configfile=files["third"])
    assert again.returncode == 0, again.stderr[-3000:]
    assert job_counts(again.stderr) == {}, again.stderr[-3000:]
    assert not any((project / "results/third/temp").rglob("*.parquet"))


def test_the_archive_of_a_thinned_study_verifies(runs, capsys):
    project, files, _ = runs
    built = run_snakemake(project, "--cores", "2", "archive", configfile=files["third"])
    assert built.returncode == 0, built.stderr[-3000:]
    archive = project / "results/third.tar.gz"
    assert arcmax_main(["verify", str(archive)]) == 0, capsys.readouterr()


def test_a_restored_thinned_study_is_not_recomputed(runs, tmp_path):
    """The archive's documented restore (extract, then ``--touch`` once) leaves nothing to do:
    the missing temporary sweeps are not a reason to rerun."""
    import tarfile

    project, files, _ = runs
    built = run_snakemake(project, "--cores", "2", "archive", configfile=files["third"])
    assert built.returncode == 0, built.stderr[-3000:]
    fresh = make_project(tmp_path / "fresh")
    (fresh / "results").mkdir()
    (fresh / files["third"]).write_text((project / files["third"]).read_text())
    with tarfile.open(project / "results/third.tar.gz") as tar:
        tar.extractall(fresh / "results", filter="data")
    touched = run_snakemake(fresh, "--cores", "2", "--touch", configfile=files["third"])
    assert touched.returncode == 0, touched.stderr[-3000:]
    dry = run_snakemake(fresh, "-n", "--cores", "2", configfile=files["third"])
    assert dry.returncode == 0, dry.stderr[-3000:]
    assert set(job_counts(dry.stdout)) <= {"build_archive", "archive"}, dry.stdout[-3000:]
