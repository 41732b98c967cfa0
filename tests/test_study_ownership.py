"""No run deletes or overwrites another study's results.

A study file that gives its own grid must give its own name, and a results folder belongs to
the study files that made it (:mod:`arcmax.data.ownership`): other study files under the
same name are refused before any job, with nothing in the folder touched, unless the run is
told ``--config overwrite=true``.  The workflow tests run real Snakemake studies, targeted at
``maxima.parquet`` (sweeps and maxima only) to stay short.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
import yaml
from workflow_helpers import make_project, run_snakemake, tree_state

from arcmax.data.ownership import (
    claim,
    owner_of,
    owner_record,
    ownership_conflict,
    read_owner,
)
from arcmax.study import ConfigError, require_own_name, take_overwrite

# --- the checks on their own -----------------------------------------------------------------


@pytest.mark.parametrize("key", ["grid", "grid_sheet"])
def test_a_study_file_with_its_own_grid_needs_its_own_name(key) -> None:
    with pytest.raises(ConfigError) as err:
        require_own_name({key: {"model": ["linear"]}}, "paper")
    assert str(err.value).startswith("study: ")
    assert f"its own {key}" in str(err.value) and "results/paper/" in str(err.value)
    require_own_name({key: {}, "study": "mine"}, "paper")  # named: fine
    require_own_name({"angles": {"step": 0.45}}, "paper")  # the default grid: fine


def test_overwrite_is_a_flag_of_the_run_not_of_the_study() -> None:
    for given, want in [(True, True), (False, False), ("true", True), ("False", False)]:
        config = {"study": "x", "overwrite": given}
        assert take_overwrite(config) is want
        assert "overwrite" not in config  # never validated, resolved or archived
    assert take_overwrite({"study": "x"}) is False
    with pytest.raises(ConfigError, match=r"overwrite = 'yes': must be true or false"):
        take_overwrite({"overwrite": "yes"})


def test_ownership_of_a_folder(tmp_path: Path) -> None:
    root = tmp_path / "results" / "s"
    never = []

    def no_call() -> list[str]:
        never.append(1)
        return ["called"]

    # A folder that does not exist, or holds no data, belongs to anyone.
    assert ownership_conflict(root, ["a.yaml"], no_call) is None
    (root / "figures").mkdir(parents=True)
    assert ownership_conflict(root, ["a.yaml"], no_call) is None
    assert not never
    # Data without a record: this run's if they agree with its config.
    (root / "maxima.parquet").write_bytes(b"")
    assert ownership_conflict(root, ["a.yaml"], list) is None
    conflict = ownership_conflict(root, ["a.yaml"], lambda: ["x.parquet: g = 1", "y"])
    assert (
        conflict
        == f"{root.as_posix()} holds results of another grid: x.parquet: g = 1 (and 1 more)"
    )
    # A record: only the same study files own it; the data are then not read.
    claim(root, ["a.yaml"])
    assert read_owner(root) == ["a.yaml"]
    assert ownership_conflict(root, ["a.yaml"], no_call) is None
    conflict = ownership_conflict(root, ["b.yaml"], no_call)
    assert conflict == f"{root.as_posix()} holds the results of a.yaml, not of b.yaml"
    assert not never
    # A record that cannot be read is nobody's.
    owner_record(root).write_text("{not json")
    assert "unknown study files" in ownership_conflict(root, ["a.yaml"], no_call)
    # The record is kept beside the logs, out of the results folder.
    assert owner_record(root) == tmp_path / "logs" / "s" / "owner.json"
    assert not list(root.glob("*.json"))
    # Results deleted by hand and the record left: a folder without data is anyone's.
    (root / "maxima.parquet").unlink()
    assert ownership_conflict(root, ["b.yaml"], no_call) is None


def test_owner_paths_are_normalised(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert owner_of(["./config/../config/config.yaml"]) == ["config/config.yaml"]
    assert owner_of([tmp_path / "s.yaml"]) == ["s.yaml"]


# --- in the workflow -------------------------------------------------------------------------


def _write(project: Path, name: str, config: dict) -> str:
    (project / name).write_text(yaml.safe_dump(config))
    return name


TWIN_A = {"study": "twin", "grid": {"model": ["vacuum", "linear"], "n": [1.0], "v0": [1.0]}}
TWIN_B = {"study": "twin", "grid": {"model": ["linear"], "n": [0.5, 2.0], "v0": [1.0]}}


@pytest.fixture(scope="module")
def paper_maxima(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A project whose default study has run as far as its maxima."""
    project = make_project(tmp_path_factory.mktemp("ownership"))
    done = run_snakemake(project, "--cores", "2", "results/paper/maxima.parquet")
    assert done.returncode == 0, done.stderr[-3000:]
    return project


def test_a_study_file_without_a_name_never_touches_the_default_study(paper_maxima) -> None:
    """The data loss this guards against: a study file with its own grid and no study: key
    took the name paper, overwrote its maxima and deleted its shards as stale."""
    project = paper_maxima
    before = tree_state(project / "results" / "paper")
    nameless = _write(project, "nostudy.yaml", {"grid": TWIN_B["grid"]})
    done = run_snakemake(project, "--cores", "2", configfile=nameless)
    assert done.returncode != 0
    assert "arcmax: config error: study: a study file that gives its own grid" in done.stderr
    assert "results/paper/" in done.stderr and "Traceback" not in done.stderr
    assert tree_state(project / "results" / "paper") == before
    assert read_owner(project / "results" / "paper") == ["config/config.yaml"]


def test_another_study_file_under_the_same_name_is_refused_then_overwrites(
    paper_maxima, tmp_path: Path
) -> None:
    project = make_project(tmp_path / "twins")
    first = _write(project, "a.yaml", TWIN_A)
    done = run_snakemake(project, "--cores", "2", "results/twin/maxima.parquet", configfile=first)
    assert done.returncode == 0, done.stderr[-3000:]
    root = project / "results" / "twin"
    assert json.loads(owner_record(root).read_text()) == {"sources": ["a.yaml"]}
    before = tree_state(root)

    second = _write(project, "b.yaml", TWIN_B)
    for args in [("--cores", "2"), ("-n", "--cores", "2"), ("--cores", "2", "archive")]:
        done = run_snakemake(project, *args, configfile=second)
        assert done.returncode != 0, args
        line = [s for s in done.stderr.splitlines() if s.startswith("arcmax: refusing")]
        assert line == [
            "arcmax: refusing to write into results/twin/: results/twin holds the results of "
            "a.yaml, not of b.yaml. Give this study a name of its own (study: <name> in its "
            "study file), or add --config overwrite=true to replace those results."
        ], done.stderr[-2000:]
        assert tree_state(root) == before

    # Without the record (a folder unpacked or made by hand), the data still tell.
    owner_record(root).unlink()
    done = run_snakemake(project, "-n", "--cores", "2", configfile=second)
    assert done.returncode != 0
    assert "results/twin holds results of another grid: " in done.stderr
    assert "not a point of the config's grid" in done.stderr
    claim(root, ["a.yaml"])

    # Told to, the second study replaces the first; the folder is then the second's.
    done = run_snakemake(
        project,
        "--cores",
        "2",
        "results/twin/maxima.parquet",
        "--config",
        "overwrite=true",
        configfile=second,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert read_owner(root) == ["b.yaml"]
    maxima = pd.read_parquet(root / "maxima.parquet")
    assert sorted(maxima["n"]) == [0.5, 2.0]
    assert not (root / "sweeps" / "model=vacuum").exists()  # the first study's, removed
    # ... and the first study's file is now the other one.
    done = run_snakemake(project, "-n", "--cores", "2", configfile=first)
    assert done.returncode != 0 and "holds the results of b.yaml, not of a.yaml" in done.stderr


def test_the_same_study_file_edited_keeps_its_folder(paper_maxima, tmp_path: Path) -> None:
    """A study's own grid may change: the edited file is the same study."""
    project = make_project(tmp_path / "edited")
    first = _write(project, "a.yaml", TWIN_A)
    target = "results/twin/maxima.parquet"
    done = run_snakemake(project, "--cores", "2", target, configfile=first)
    assert done.returncode == 0, done.stderr[-3000:]
    _write(project, "a.yaml", TWIN_B)
    done = run_snakemake(project, "--cores", "2", target, configfile=first)
    assert done.returncode == 0, done.stderr[-3000:]
    assert sorted(pd.read_parquet(project / "results" / "twin" / "maxima.parquet")["n"]) == [
        0.5,
        2.0,
    ]


# --- targets of another study ----------------------------------------------------------------


def test_command_line_paths_are_the_targets_and_the_report() -> None:
    from arcmax.data.ownership import command_line_paths, study_of_target

    argv = ["snakemake", "--cores", "2", "--configfile", "a.yaml", "b.yaml", "-n", "archive"]
    assert command_line_paths(argv) == ["2", "archive"]  # --configfile takes words up to -n
    argv = ["snakemake", "-d", "w", "--report", "results/b/report.html", "results/c.tar.gz"]
    assert command_line_paths(argv) == ["results/b/report.html", "results/c.tar.gz"]
    assert command_line_paths(["snakemake", "--report=results/b/r.html"]) == ["results/b/r.html"]
    assert study_of_target("results/b/report.html") == "b"
    assert study_of_target("./results/../results/c.tar.gz") == "c"
    assert study_of_target("results/README.md") is None
    assert study_of_target("logs/b/x.log") is None


@pytest.mark.parametrize(
    "args",
    [
        ("--report", "results/baseball/report.html"),
        ("--report=results/baseball/report.html",),
        ("--cores", "2", "results/baseball.tar.gz"),
        ("--cores", "2", "-n", "results/baseball/maxima.parquet"),
    ],
)
def test_a_target_of_another_study_is_refused(tmp_path: Path, args) -> None:
    """Without --configfile the study is the paper's: its report must not be written into
    another study's folder (the run had printed "Report created.")."""
    project = make_project(tmp_path / "p")
    done = run_snakemake(project, *args)
    assert done.returncode != 0
    assert (
        "arcmax: results/baseball" in done.stderr
        and "belongs to study 'baseball', but this run's study is 'paper' "
        "(config/config.yaml): add --configfile <the study file of 'baseball'>, or name a "
        "path under results/paper/."
        in done.stderr
    ), done.stderr[-2000:]
    assert not (project / "results").exists()


def test_the_refusal_names_the_other_studys_file(tmp_path: Path) -> None:
    project = make_project(tmp_path / "p")
    claim(project / "results" / "baseball", ["config/studies/baseball.yaml"])
    done = run_snakemake(project, "--report", "results/baseball/report.html")
    assert done.returncode != 0
    assert "add --configfile config/studies/baseball.yaml, or" in done.stderr
    # The study's own paths are not refused.
    done = run_snakemake(project, "-n", "--cores", "2", "results/paper/maxima.parquet")
    assert done.returncode == 0, done.stderr[-2000:]
