"""Bad config, everywhere it enters: schema, common.smk and arcmax.study.

Each case is a small config under tests/configs/bad/ merged onto config/config.yaml, as a user's
``--configfile`` is.  Every case is checked against :func:`arcmax.study.load_study` (what
common.smk runs before the DAG is built): one ConfigError whose one line names the key, the
value and what is allowed.  Every case (SNAKEMAKE_CASES) also runs through a real
``snakemake --cores 1``: it must exit non-zero before any job starts, print that one message
and no traceback, and change nothing under results/.
"""

from __future__ import annotations

import copy
import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml
from workflow_helpers import CONFIGS, REPO, job_counts, make_project, run_snakemake, tree_state

from arcmax.study import (
    NUMBER_PATTERN,
    ConfigError,
    angle_grid_deg,
    canonical_number,
    load_study,
    replace_grid,
    resolved_config,
    yaml_syntax_error,
)

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"
SHEET_SCHEMA = REPO / "workflow" / "schemas" / "grid_sheet.schema.yaml"

#: Case -> fragments the one-line message must hold: the key, the value, what is allowed.
CASES = {
    "unknown_model": ["grid.model[1]", "'plasma'", "one of vacuum, linear, quadratic, power"],
    "negative_n": ["grid.n[0]", "-1.0", ">= 0"],
    "zero_v0": ["grid.v0[0]", "0.0", "> 0"],
    "negative_v0": ["grid.v0[0]", "-2.0", "> 0"],
    "zero_g": ["g = 0", "> 0"],
    "negative_g": ["g = -9.81", "> 0"],
    "nan_n": ["grid.n[0]", "nan", "finite number"],
    "inf_v0": ["grid.v0[0]", "inf", "finite number"],
    "inf_g": ["g = inf", "finite number"],
    "string_n": ["grid.n[0]", "'fast'", "must be a number"],
    "string_g": ["g = 'one'", "must be a number"],
    "string_angle": ["angles.start", "'small'", "must be a number"],
    "power_without_p": ["grid.p is missing", "'power'", "0.25 <= p <= 4"],
    "power_p_zero": ["grid.p[0]", "0.0", "> 0"],
    "power_p_negative": ["grid.p[0]", "-1.5", "> 0"],
    "angles_above_90": ["angles.stop", "91.8", "<= 90"],
    "angles_start_zero": ["angles.start", "0.0", "> 0"],
    "angles_start_after_stop": ["angles.start = 60.0", "30.0", "start must be <= stop"],
    "angles_step_zero": ["angles.step", "0", "> 0"],
    "angles_step_negative": ["angles.step", "-0.9", "> 0"],
    "angles_not_closing": ["angles.stop = 10.0", "whole number of angles.step", "9.0", "13.0"],
    "fit_degree_too_high": ["fit.degrees[1] = 5", "below the number of swept angles (5)"],
    "empty_grid": ["grid.model = []", "empty", "at least one model"],
    "empty_n": ["grid.n = []", "empty", "at least one value"],
    "sheet_missing_column": [
        "grid_sheet",
        "missing_column.tsv",
        "missing column 'v0'",
        "model, n, v0, p",
    ],
    "sheet_duplicate_row": [
        "grid_sheet",
        "row 3 duplicates row 1",
        "model=linear/n=1.0",
        "appear once",
    ],
    "sheet_missing_file": ["grid_sheet", "nope.tsv", "no such file"],
    "study_parent": ["study = '../x'", "plain name"],
    "study_absolute": ["study = '/tmp/x'", "plain name"],
    "study_empty": ["study = ''", "plain name"],
    "unknown_key": ["grdi", "not a known key", "grid"],
    "beta_too_large": ["model=quadratic/n=100000.0/v0=10.0", "beta", "1e+07", "1e+06"],
    "fit_degrees_empty": ["fit.degrees", "[]", "at least 1"],
    "angles_too_many": ["angles.step", "1e-09", "at most 100000"],
    "power_p_too_small": ["p", "0.1", "[0.25, 4]"],
    # Study names: matched in full, and short enough for every path the study writes.
    "study_newline": ["study = 'nl\\n'", "plain name", "line breaks"],
    "study_too_long": ["240 characters", "'<study>.tar.gz' of 247 bytes", "shorter study name"],
    # Range axes, a beta axis.
    "n_and_beta": ["grid.n = [1.0]", "grid.beta = [1.0]", "exactly one of them"],
    "beta_axis_too_large": ["grid.beta = [1000000000000.0]", "must be <=", "BETA_MAX"],
    "beta_axis_overflow": ["grid.beta = 1.0", "v0 = 1e-200", "not a finite positive number"],
    "range_log_from_zero": ["grid.n.start = 0.0", "log range needs start > 0"],
    "range_num_zero": ["grid.v0.num = 0", ">= 1"],
    "range_start_after_stop": ["grid.p.start = 3.0", "grid.p.stop = 1.0", "start must be <= stop"],
    "range_one_value": ["grid.n.num = 1", "stop = start", "2.0"],
    "range_rounds_to_duplicates": ["grid.n = {start: 1.0", "both 1.0 at 12 significant digits"],
    "range_unknown_key": ["grid.n.step = 0.5", "not a known key", "num, scale, start, stop"],
    "range_missing_num": ["grid.n.num is missing", "required"],
    "range_bad_scale": ["grid.n.scale = 'cubic'", "one of linear, log"],
    "axis_scalar": ["grid.n = 1.0", "a list of values or a range {start, stop, num, scale}"],
    "grid_too_many_points": ["grid: 2000000 points", "at most 1000000"],
    "list_rounds_to_duplicates": ["grid.n = [0.3, 0.30000000000000004]", "both 0.3"],
    # A study file's grid is its own (no axis inherited from config/config.yaml).
    "grid_without_v0": ["grid.v0 is missing", "v0 > 0"],
    "grid_and_sheet": ["grid_sheet = 'tests/configs/sheets/good.tsv'", "grid = {", "one of them"],
    "featured_n_and_beta": ["plots.featured = {n: 1.0, beta: 1.0, v0: 1.0}", "exactly one"],
    # Angles that the 12-digit spelling cannot tell apart.
    "angles_round_to_duplicates": ["angles.step = 1e-11", "both 45.0", "step >= 1e-10"],
    # Inputs with no effect, refused as the CLI and the sheet's p on a linear row are.
    "p_without_power": ["grid.p = [1.5, 3.0]", "(linear, quadratic)", "add model 'power'"],
    "sheet_vacuum_with_n": ["row 2: n = 0.5", "'vacuum' has no drag", "empty or 0"],
    "sheet_negative_n": ["row 1: n = -1.0: must be >= 0"],
    "study_periodic": ["study = 'runabab", "repeated 20 times", "PeriodicWildcardError"],
    # Shard ids have four digits: at most 8192 shards a model.
    "shards_too_many": [
        "shard_size = 1",
        "9000 points",
        "16384 shards",
        "shard_size must be >= 2",
    ],
    # pandas took a long row's leading cells as its index: "model = '1'" named the wrong cell.
    "sheet_extra_cells": ["extra_cells.tsv", "row 2: 6 tab-separated cells", "header has 4"],
    "sheet_is_a_folder": ["grid_sheet = ", "configs/sheets': a folder, not a file"],
    # pandas renamed the second n to n.1, and the error named a column the file lacks.
    "sheet_column_twice": [
        "column_twice.tsv",
        "names column 'n' twice",
        "model, n, v0, p, each once",
    ],
    # Accepted before, as fit.degrees repeats were not: the same curve drawn twice.
    "trajectory_angles_repeat": ["plots.trajectory_angles", "must not repeat a value"],
}


#: The cases of the first hardening round, and one of each new kind, also run through a real
#: snakemake (two at a time): exit non-zero before any job, one message, no traceback,
#: results/ unchanged.  (The other new cases share their kind's code path in common.smk.)
_SNAKEMAKE_NEW = {
    "study_newline",
    "study_too_long",
    "n_and_beta",
    "beta_axis_too_large",
    "range_log_from_zero",
    "range_rounds_to_duplicates",
    "axis_scalar",
    "grid_without_v0",
    "featured_n_and_beta",
    "angles_round_to_duplicates",
}
_NEW = set(list(CASES)[list(CASES).index("study_newline") :])
SNAKEMAKE_CASES = sorted((set(CASES) - _NEW) | _SNAKEMAKE_NEW)


def test_every_case_has_a_config() -> None:
    on_disk = {p.stem for p in (CONFIGS / "bad").glob("*.yaml")}
    assert on_disk == set(CASES)


@pytest.fixture(scope="module")
def bad_runs(tmp_path_factory: pytest.TempPathFactory):
    """Run snakemake on every bad case (two at a time), each in a project with old results."""

    def one(case: str):
        project = make_project(tmp_path_factory.mktemp(case))
        marker = project / "results" / "paper" / "maxima.csv"
        marker.parent.mkdir(parents=True)
        marker.write_text("an earlier result\n")
        before = tree_state(project / "results")
        done = run_snakemake(
            project, "--cores", "1", configfile=f"tests/configs/bad/{case}.yaml", timeout=120
        )
        return done, before, tree_state(project / "results"), project

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(SNAKEMAKE_CASES, pool.map(one, SNAKEMAKE_CASES), strict=True))


@pytest.mark.parametrize("case", SNAKEMAKE_CASES)
def test_bad_config_stops_snakemake_with_one_message(case: str, bad_runs) -> None:
    done, before, after, project = bad_runs[case]
    assert done.returncode != 0
    output = done.stdout + done.stderr
    lines = [line for line in output.splitlines() if line.startswith("arcmax: config error:")]
    assert len(lines) == 1, output
    for fragment in CASES[case]:
        assert fragment in lines[0], (fragment, lines[0])
    assert "Traceback" not in output and 'File "' not in output, output
    assert "rule " not in output and "Building DAG" not in output  # no job was considered
    assert after == before  # nothing under results/ changed
    assert not (project / "logs").exists()


def _merged(case: str, folder: str = "bad") -> dict:
    """The case merged onto config/config.yaml as Snakemake and common.smk do it."""
    return merge_onto_default(yaml.safe_load((CONFIGS / folder / f"{case}.yaml").read_text()))


def merge_onto_default(overlay: dict) -> dict:
    """Snakemake's merge of a --configfile onto config/config.yaml, then replace_grid."""
    from snakemake.utils import update_config

    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    update_config(config, copy.deepcopy(overlay))
    replace_grid(config, overlay)
    return config


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_config_raises_config_error(case: str) -> None:
    """The same cases straight through arcmax.study.load_study (a ValueError subclass)."""
    with pytest.raises(ConfigError) as info:
        load_study(_merged(case), SCHEMA, SHEET_SCHEMA, base_dir=REPO)
    assert isinstance(info.value, ValueError)
    for fragment in CASES[case]:
        assert fragment in str(info.value)
    assert "\n" not in str(info.value)


def test_shipped_configs_are_valid() -> None:
    """config/config.yaml and config/studies/survey.yaml pass, with the expected grids."""
    base = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    paper = load_study(copy.deepcopy(base), SCHEMA, SHEET_SCHEMA, base_dir=REPO)
    assert paper.name == "paper"
    assert [pt.partition for pt in paper.points] == [
        "model=vacuum/n=0.0/v0=1.0/p=0.0",
        "model=linear/n=1.0/v0=1.0/p=1.0",
        "model=quadratic/n=1.0/v0=1.0/p=2.0",
    ]
    assert len(paper.angles_deg) == 89 and paper.angles_deg[65] == 60.3
    assert paper.trajectory_angles_deg == (30.0, 48.0, 66.0, 84.0)
    from snakemake.utils import update_config

    survey_cfg = copy.deepcopy(base)
    update_config(
        survey_cfg, yaml.safe_load((REPO / "config" / "studies" / "survey.yaml").read_text())
    )
    survey = load_study(survey_cfg, SCHEMA, SHEET_SCHEMA, base_dir=REPO)
    models = {pt.model for pt in survey.points}
    assert models == {"vacuum", "linear", "quadratic", "power"}
    assert len(survey.points) == 3 + 15 + 15 + 45
    assert len(survey.angles_deg) == 180 and survey.angles_deg[-1] == 90.0
    assert max(pt.beta(survey.g) for pt in survey.points) <= 1000


def test_grid_sheet_is_read_and_canonicalised() -> None:
    config = yaml.safe_load((CONFIGS / "sheet.yaml").read_text())
    study = load_study(config, SCHEMA, SHEET_SCHEMA, base_dir=REPO)
    assert [pt.partition for pt in study.points] == [
        "model=vacuum/n=0.0/v0=1.0/p=0.0",
        "model=linear/n=0.5/v0=1.0/p=1.0",
        "model=quadratic/n=0.5/v0=1.0/p=2.0",
        "model=power/n=0.5/v0=1.0/p=0.3",  # 0.30000000000000004 in the sheet
    ]
    assert study.fit_degrees == (3,)
    assert study.featured == study.points[1:]  # one per medium: the first row of each


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (1, "1.0"),
        (1.0, "1.0"),
        (0.1 + 0.2, "0.3"),
        (1e-5, "1e-05"),
        (100, "100.0"),
        (-0.0, "0.0"),
        (2.5e-7, "2.5e-07"),
        (1 / 3, "0.333333333333"),
    ],
)
def test_canonical_number(value: float, text: str) -> None:
    import re

    assert canonical_number(value) == text
    assert re.fullmatch(NUMBER_PATTERN, text)
    assert canonical_number(float(text)) == text


def test_angle_grid_closes_on_stop() -> None:
    grid = angle_grid_deg(0.5, 90.0, 0.5)
    assert len(grid) == 180 and grid[0] == 0.5 and grid[-1] == 90.0
    assert angle_grid_deg(45.0, 45.0, 1.0) == (45.0,)
    assert all(repr(a) == canonical_number(a) for a in angle_grid_deg(1.8, 81.0, 0.9))


def test_schema_documents_every_key() -> None:
    """Every key of the schema, at every depth (range keys too), has a type and a description;
    every range key's default and bounds are stated (tests/README.md)."""
    schema = yaml.safe_load(SCHEMA.read_text())

    def walk(node: dict, path: str) -> None:
        for key, sub in node.get("properties", {}).items():
            assert "type" in sub, f"{path}{key}"
            assert "description" in sub, f"{path}{key}"
            walk(sub, f"{path}{key}.")

    walk(schema, "")
    for axis in ("n", "beta", "v0", "p"):
        spec = schema["properties"]["grid"]["properties"][axis]
        assert spec["type"] == ["array", "object"] and spec["required"] == ["start", "stop", "num"]
        assert spec["properties"]["num"]["minimum"] == 1
        assert spec["properties"]["scale"]["enum"] == ["linear", "log"]
        assert "default" in spec["properties"]["scale"]["description"]
        bound = {
            "n": "minimum",
            "beta": "minimum",
            "v0": "exclusiveMinimum",
            "p": "exclusiveMinimum",
        }
        for key in ("start", "stop"):
            assert spec["properties"][key][bound[axis]] == 0, (axis, key)
        assert spec["items"][bound[axis]] == 0


# --- ranges, beta, featured, merging, YAML (issues 7 §4, 11 §4, 12 §2 and §5) ------------------


def _study(overlay: dict, **kwargs):
    return load_study(merge_onto_default(overlay), SCHEMA, SHEET_SCHEMA, base_dir=REPO, **kwargs)


def _grid(**axes) -> dict:
    return {"grid": {"model": ["linear"], "v0": [1.0], **axes}}


def test_shard_count_limit_is_the_four_digit_ids() -> None:
    # 8192 shards of one model (ids 0000-8191) are allowed, one more doubling is refused
    # (tests/configs/bad/shards_too_many.yaml), and the smallest shard_size the message
    # names is allowed.
    study = _study({**_grid(n={"start": 0, "stop": 1, "num": 8192}), "shard_size": 1})
    ids = [int(k) for _, k in study.shards]  # the non-empty ones of 8192
    assert len(ids) > 4096 and max(ids) <= 8191 and max(ids) > 8000
    with pytest.raises(ConfigError, match="shard_size must be >= 2"):
        _study({**_grid(n={"start": 0, "stop": 1, "num": 8193}), "shard_size": 1})
    assert _study({**_grid(n={"start": 0, "stop": 1, "num": 8193}), "shard_size": 2})


def test_range_axes_are_exact_at_the_ends_and_canonical() -> None:
    linear = _study(_grid(n={"start": 0, "stop": 1, "num": 5}))
    assert [pt.n for pt in linear.points] == [0.0, 0.25, 0.5, 0.75, 1.0]
    log = _study(_grid(n={"start": 1e-3, "stop": 1e3, "num": 7, "scale": "log"}))
    assert [pt.n for pt in log.points] == [1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0, 1000.0]
    thirds = _study(_grid(n={"start": 1e-3, "stop": 1.0, "num": 4, "scale": "log"}))
    assert [canonical_number(pt.n) for pt in thirds.points] == ["0.001", "0.01", "0.1", "1.0"]
    one = _study(_grid(n={"start": 2.5, "stop": 2.5, "num": 1}))
    assert [pt.n for pt in one.points] == [2.5]
    fine = _study(_grid(n={"start": 0.1, "stop": 0.7, "num": 7}))  # 0.1 + k 0.1, canonical
    assert [repr(pt.n) for pt in fine.points] == ["0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"]


def test_yaml11_exponent_numbers_are_read_as_numbers() -> None:
    """`n: [1e-3]` is a string to PyYAML (YAML 1.1); arcmax reads it as the number it is."""
    text = "grid:\n  model: [linear]\n  n: [1e-3, 2E+1]\n  v0: {start: 1, stop: 2e0, num: 2}\n"
    overlay = yaml.safe_load(text)
    assert overlay["grid"]["n"] == ["1e-3", "2E+1"]  # the quirk itself
    study = _study(overlay)
    assert sorted({pt.n for pt in study.points}) == [0.001, 20.0]
    assert sorted({pt.v0 for pt in study.points}) == [1.0, 2.0]
    with pytest.raises(ConfigError, match=r"grid.n\[0\] = 'fast': must be a number"):
        _study(_grid(n=["fast"]))
    with pytest.raises(ConfigError, match=r"grid.v0\[0\] = inf: must be a finite number"):
        _study({"grid": {"model": ["linear"], "n": [1.0], "v0": ["1e999"]}})


def test_a_grid_in_n_has_no_configured_betas() -> None:
    study = _study({"grid": {"model": ["linear"], "n": [0.5, 2.0], "v0": [1.0]}})
    assert study.betas == () and study.beta_of == {}
    resolved = resolved_config(study)["resolved"]
    assert [r["beta"] for r in resolved["points"]] == [pt.beta(study.g) for pt in study.points]


def test_beta_axis_gives_n_per_point_and_the_resolved_config_records_beta() -> None:
    overlay = {
        "g": 9.81,
        "grid": {
            "model": ["vacuum", "quadratic", "power"],
            "beta": [0.5, 2.0],
            "v0": [10.0, 20.0],
            "p": [1.5],
        },
    }
    study = _study(overlay)
    drag = [pt for pt in study.points if pt.model != "vacuum"]
    assert len(study.points) == 2 + 2 * 2 * 2
    betas = study.beta_of
    assert list(betas) == list(study.points)
    assert list(betas.values()) == list(study.betas)
    for pt in drag:
        beta = betas[pt]
        assert pt.n == float(canonical_number(beta * 9.81 / pt.v0**pt.p))
        assert pt.beta(9.81) == pytest.approx(beta, rel=1e-11)
    assert [pt.n for pt in study.points if pt.model == "vacuum"] == [0.0, 0.0]
    resolved = resolved_config(study)["resolved"]
    assert sorted({r["beta"] for r in resolved["points"] if r["model"] != "vacuum"}) == [0.5, 2.0]
    assert resolved["points"][0]["beta"] == 0.0
    # Featured by default: the first beta and first v0, one point per medium.
    assert [(pt.model, betas[pt], pt.v0) for pt in study.featured] == [
        ("quadratic", 0.5, 10.0),
        ("power", 0.5, 10.0),
    ]
    assert resolved["featured"][0]["beta"] == 0.5
    overlay["plots"] = {"featured": {"beta": 2.0, "v0": 20.0}}
    chosen = _study(overlay).featured
    assert [(pt.model, pt.v0) for pt in chosen] == [("quadratic", 20.0), ("power", 20.0)]
    assert [pt.beta(9.81) for pt in chosen] == pytest.approx([2.0, 2.0], rel=1e-11)


def test_beta_range_reads_the_engine_limit(monkeypatch: pytest.MonkeyPatch) -> None:
    """The beta bound is arcmax.params.BETA_MAX at call time, not a copy."""
    from arcmax import params

    overlay = _grid(beta=[50.0])
    _study(overlay)
    monkeypatch.setattr(params, "BETA_MAX", 10.0)
    with pytest.raises(
        ConfigError, match=r"grid.beta = \[50.0\]: holds beta = 50.0; must be <= 10"
    ):
        _study(overlay)
    with pytest.raises(ConfigError, match=r"model=linear/n=50.0/v0=1.0.*exceeds 10"):
        _study(_grid(n=[50.0]))


def test_n_grid_beyond_the_engine_range_names_the_worst_point() -> None:
    overlay = {"grid": {"model": ["quadratic"], "n": [1.0, 50000.0], "v0": [1.0, 10.0]}}
    with pytest.raises(ConfigError, match=r"model=quadratic/n=50000.0/v0=10.0/p=2.0.*5e\+06"):
        _study(overlay)


def test_sheet_with_an_n_per_model_features_every_model() -> None:
    """The natural sheet (n differs by model) draws every model's figures."""
    warnings: list[str] = []
    config = yaml.safe_load((CONFIGS / "sheet_per_model.yaml").read_text())
    study = load_study(
        merge_onto_default(config), SCHEMA, SHEET_SCHEMA, base_dir=REPO, warn=warnings.append
    )
    assert [pt.partition for pt in study.media] == [
        "model=linear/n=1.0/v0=1.0/p=1.0",
        "model=quadratic/n=0.01/v0=1.0/p=2.0",
        "model=power/n=0.5/v0=1.0/p=1.5",
    ]
    stems = study.figure_stems()
    assert "fig3_trajectories_quadratic" in stems["plot_trajectories"]
    assert "arc_length_power_p1.5" in stems["plot_arc_lengths"]
    assert warnings == []


def test_featured_point_missing_for_a_model_warns_naming_its_figures() -> None:
    warnings: list[str] = []
    config = yaml.safe_load((CONFIGS / "sheet_per_model.yaml").read_text())
    config["plots"] = {"featured": {"n": 1.0, "v0": 1.0}}
    study = load_study(
        merge_onto_default(config), SCHEMA, SHEET_SCHEMA, base_dir=REPO, warn=warnings.append
    )
    assert [pt.model for pt in study.media] == ["linear"]
    assert len(warnings) == 1
    for name in (
        "fig3_trajectories_quadratic",
        "fig6_arc_length_quadratic",
        "trajectories_power_p1.5",
        "arc_length_power_p1.5",
        "n = 1.0 and v0 = 1.0",
    ):
        assert name in warnings[0]


def test_vacuum_only_study_warns_that_single_point_figures_are_not_drawn() -> None:
    warnings: list[str] = []
    study = _study({"grid": {"model": ["vacuum"], "v0": [1.0]}}, warn=warnings.append)
    assert study.media == () and len(warnings) == 1 and "Figs. 2-7 and 9" in warnings[0]


def test_study_file_grid_replaces_the_default_grid() -> None:
    """No grid axis is inherited; other keys are, and are reported."""
    from snakemake.utils import update_config

    base = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    overlay = {"study": "x", "grid": {"model": ["power"], "beta": [1.0], "v0": [2.0], "p": [3.0]}}
    merged = copy.deepcopy(base)
    update_config(merged, copy.deepcopy(overlay))
    assert merged["grid"]["n"] == [1.0]  # what Snakemake's merge alone would leave
    inherited = replace_grid(merged, overlay)
    assert merged["grid"] == overlay["grid"]
    assert inherited == ["g", "angles", "fit", "plots"]
    partial = copy.deepcopy(base)
    update_config(partial, {"angles": {"step": 0.45}})
    assert replace_grid(partial, {"angles": {"step": 0.45}}) == [
        "study",
        "g",
        "grid",
        "angles.start",
        "angles.stop",
        "fit",
        "plots",
    ]
    assert partial["grid"] == base["grid"]  # no grid given: the default grid, whole
    untouched = copy.deepcopy(base)
    assert replace_grid(untouched, {}) == [] and untouched == base
    sheet = copy.deepcopy(base)
    replace_grid(sheet, {"grid_sheet": "s.tsv"})
    assert "grid" not in sheet


def test_yaml_syntax_error_names_file_and_line(tmp_path) -> None:
    bad = tmp_path / "study.yaml"
    bad.write_text("study: x\ngrid:\n  model: [linear\n  n: [1.0]\n")
    message = yaml_syntax_error(bad)
    assert message is not None and message.startswith(f"{bad}:4:")
    assert "not valid YAML" in message and "\n" not in message
    assert yaml_syntax_error(REPO / "config" / "config.yaml") is None


def test_yaml_key_given_twice_is_refused_with_both_lines(tmp_path) -> None:
    """PyYAML keeps the last of a repeated key: the study would run n = [2.0] without a word."""
    twice = tmp_path / "twice.yaml"
    twice.write_text("study: x\ngrid:\n  model: [linear]\n  n: [1.0]\n  n: [2.0]\n  v0: [1.0]\n")
    assert yaml.safe_load(twice.read_text())["grid"]["n"] == [2.0]  # what Snakemake would run
    message = yaml_syntax_error(twice)
    assert message == (
        f"{twice}:5:3: not valid YAML: key 'n' given twice in one mapping (first at line 4); "
        "give each key once"
    )
    flow = tmp_path / "flow.yaml"
    flow.write_text("study: x\nfit: {degrees: [3], degrees: [4]}\n")
    assert "key 'degrees' given twice" in yaml_syntax_error(flow)
    top = tmp_path / "top.yaml"
    top.write_text("study: x\ng: 1.0\nstudy: y\n")
    assert yaml_syntax_error(top).startswith(f"{top}:3:1: not valid YAML: key 'study' given")
    # A merge key's values may be overridden (YAML's `<<`), and the same key in two mappings
    # is two keys.
    merged = tmp_path / "merged.yaml"
    merged.write_text("a: &base {x: 1, y: 2}\nb:\n  <<: *base\n  x: 3\nc: {x: 1}\n")
    assert yaml_syntax_error(merged) is None
    assert yaml.safe_load(merged.read_text())["b"] == {"x": 3, "y": 2}


@pytest.mark.parametrize(
    ("text", "read_as"),
    [
        ("010", "8"),
        ("1:30", "90"),
        ("1_0", "10"),
        ("0x10", "16"),
        ("0b11", "3"),
        ("1_0.5", "10.5"),
    ],
)
def test_yaml_numbers_that_yaml_1_1_reads_its_own_way_are_refused(tmp_path, text, read_as):
    """PyYAML (YAML 1.1) reads v0: [010] as 8: octal, where YAML 1.2 reads 10."""
    study = tmp_path / "study.yaml"
    study.write_text(f"study: x\ngrid:\n  model: [linear]\n  n: [1.0]\n  v0: [{text}]\n")
    assert yaml.safe_load(study.read_text())["grid"]["v0"] == [float(read_as)]
    assert yaml_syntax_error(study) == (
        f"{study}:5:8: not valid YAML: {text} is read as {read_as} by YAML 1.1 (PyYAML, which "
        "Snakemake reads configs with); write the number in plain decimal digits, with an "
        "optional dot and exponent"
    )


def test_yaml_numbers_in_plain_spellings_pass(tmp_path) -> None:
    plain = tmp_path / "plain.yaml"
    plain.write_text("a: [1, -2, +3, 0, -0, 1.5, .5, 5., 01.5, 1.0e+3, -.inf, .nan, '010']\n")
    assert yaml_syntax_error(plain) is None
    for path in [REPO / "config" / "config.yaml", *(REPO / "config" / "studies").glob("*.yaml")]:
        assert yaml_syntax_error(path) is None, path


def test_yaml_key_given_twice_in_a_study_file_stops_snakemake(tmp_path) -> None:
    project = make_project(tmp_path / "p")
    (project / "twice.yaml").write_text(
        "study: twice\ngrid:\n  model: [linear]\n  n: [1.0]\n  v0: [1.0]\n  n: [2.0]\n"
    )
    done = run_snakemake(project, "--cores", "1", configfile="twice.yaml", timeout=120)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    lines = [line for line in output.splitlines() if line.startswith("arcmax: config error:")]
    assert lines == [
        "arcmax: config error: twice.yaml:6:3: not valid YAML: key 'n' given twice in one "
        "mapping (first at line 4); give each key once"
    ], output
    assert "Traceback" not in output and "Building DAG" not in output
    assert not (project / "results" / "twice").exists() and not (project / "logs").exists()


def test_yaml_syntax_error_in_default_config_stops_snakemake_with_file_and_line(tmp_path) -> None:
    project = make_project(tmp_path / "p")
    config = project / "config" / "config.yaml"
    config.write_text(config.read_text().replace("study: paper", "study: paper\n\tg: 1"))
    done = run_snakemake(project, "-n", "--cores", "1", timeout=120)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    lines = [line for line in output.splitlines() if line.startswith("arcmax: config error:")]
    assert len(lines) == 1 and "config/config.yaml:" in lines[0], output
    assert "Traceback" not in output


def test_angle_hints_offer_allowed_values() -> None:
    """A hinted step is allowed; hinted stops lie in (0, 90]."""
    with pytest.raises(ConfigError) as info:
        angle_grid_deg(1.0, 1.000001, 1e-11)
    hint = float(re.search(r"use a step >= ([0-9.e+-]+)\)", str(info.value)).group(1))
    assert hint > 1e-11
    with pytest.raises(ConfigError) as again:
        angle_grid_deg(1.0, 1.000001, hint)
    assert "at most" not in str(again.value)  # the hinted step fits the cap
    with pytest.raises(ConfigError) as closing:
        angle_grid_deg(0.5, 90.0, 0.7)
    assert "nearest allowed stop is 89.4" in str(closing.value)
    assert "90.1" not in str(closing.value)


def test_the_size_line_counts_in_the_singular_too() -> None:
    from arcmax.study.overview import study_summary

    study = _study({"grid": {"model": ["linear"], "n": [1.0], "v0": [1.0]}})
    line = study_summary(study)
    assert f"1 point (linear 1) x {len(study.angles_deg)} angles = " in line, line


def test_a_range_study_dry_runs_and_prints_its_size_once(tmp_path) -> None:
    """The size before any job, once, also in a dry run; the DAG builds."""
    project = make_project(tmp_path / "p")
    done = run_snakemake(project, "-n", "--cores", "2", configfile="tests/configs/ranges.yaml")
    output = done.stdout + done.stderr
    assert done.returncode == 0, output[-3000:]
    lines = [line for line in output.splitlines() if line.startswith("arcmax: study 'ranges'")]
    assert len(lines) == 1, output
    # 2 vacuum + 7 beta x 2 v0 x (linear + 4 p) = 72 points, 17 angles.
    assert "72 points (vacuum 2, linear 14, power 56) x 17 angles = 1224 sweep values" in lines[0]
    assert "beta 7 log from 0.001 to 1000.0" in lines[0]
    assert "from config/config.yaml: plots" in lines[0]
    assert job_counts(output).get("sweep_shard", 0) >= 1


def test_many_exponents_feature_the_first_a_middle_and_the_last() -> None:
    """A map over many p draws a few single-point figures, not one pair per exponent."""
    warnings: list[str] = []
    ps = [0.25, 0.5, 1.0, 1.5, 2.5, 3.0, 4.0]
    study = _study(
        {"grid": {"model": ["linear", "power"], "n": [1.0], "v0": [1.0], "p": ps}},
        warn=warnings.append,
    )
    assert [(pt.model, pt.p) for pt in study.media] == [
        ("linear", 1.0),
        ("power", 0.25),
        ("power", 1.5),
        ("power", 4.0),
    ]
    assert warnings == []
    few = _study({"grid": {"model": ["power"], "n": [1.0], "v0": [1.0], "p": ps[:3]}})
    assert [pt.p for pt in few.media] == ps[:3]


def test_an_archived_config_with_its_resolved_block_loads_and_is_checked() -> None:
    """An archive's config.yaml (resolved_config) runs again as a config: its ``resolved``
    block must be what the config resolves to, else the rerun is not the archived study."""
    study = load_study(merge_onto_default({"study": "r"}), SCHEMA, SHEET_SCHEMA)
    archived = yaml.safe_load(yaml.safe_dump(resolved_config(study), sort_keys=False))
    again = load_study(copy.deepcopy(archived), SCHEMA, SHEET_SCHEMA)
    assert again.points == study.points and again.angles_deg == study.angles_deg
    assert "resolved" not in again.config

    moved = copy.deepcopy(archived)
    moved["resolved"]["points"][1]["beta"] = 2.0
    with pytest.raises(ConfigError) as info:
        load_study(moved, SCHEMA, SHEET_SCHEMA)
    message = str(info.value)
    assert message.startswith("resolved.points[1] = {model: 'linear', n: 1.0, v0: 1.0, p: 1.0, ")
    assert "beta: 2.0}" in message and "would not be the archived study" in message

    fewer = copy.deepcopy(archived)
    fewer["resolved"]["angles_deg"].pop()
    with pytest.raises(ConfigError, match=r"resolved.angles_deg lists 88 entries, but this "):
        load_study(fewer, SCHEMA, SHEET_SCHEMA)
    other = copy.deepcopy(archived)
    other["g"] = 9.81  # the config changed, its resolved block not
    with pytest.raises(ConfigError, match=r"^resolved.points\[1\] = "):
        load_study(other, SCHEMA, SHEET_SCHEMA)
    partial = copy.deepcopy(archived)
    del partial["resolved"]["featured"]
    with pytest.raises(ConfigError, match="resolved: must be a mapping of points, angles_deg"):
        load_study(partial, SCHEMA, SHEET_SCHEMA)


def test_json_study_files_are_checked_as_json(tmp_path) -> None:
    """Snakemake reads a config as JSON first: tabs (JSON allows them, YAML does not) pass,
    and a key given twice in one object is refused, as in YAML."""
    import json

    tabbed = tmp_path / "tabbed.json"
    tabbed.write_text(json.dumps({"study": "tj", "grid": {"n": [1.0]}}, indent="\t"))
    assert yaml_syntax_error(tabbed) is None
    twice = tmp_path / "twice.json"
    twice.write_text('{"study": "a", "g": 1.0, "g": 2.0}')
    assert yaml_syntax_error(twice) == (
        f"{twice}: not valid JSON: key 'g' given twice in one object; give each key once"
    )


def test_yaml_loopholes_of_merge_keys_and_tags_are_closed(tmp_path) -> None:
    merges = tmp_path / "merges.yaml"
    merges.write_text("angles: {<<: {start: 10}, <<: {start: 20}, stop: 80, step: 10}\n")
    assert "key '<<' given twice" in yaml_syntax_error(merges)
    tagged = tmp_path / "tagged.yaml"
    tagged.write_text('grid: {n: [!!int "0x10"]}\n')
    assert "0x10 is read as 16" in yaml_syntax_error(tagged)
    fine = tmp_path / "fine.yaml"
    fine.write_text('grid: {n: [!!float "1.5", !!int "2"]}\n')
    assert yaml_syntax_error(fine) is None


def test_a_null_resolved_block_is_refused() -> None:
    config = merge_onto_default({"study": "r"})
    config["resolved"] = None
    with pytest.raises(ConfigError, match="resolved: must be a mapping of points"):
        load_study(config, SCHEMA, SHEET_SCHEMA)


@pytest.mark.parametrize(
    ("cell", "message"),
    [
        ("1_0", "n = '1_0': must be a number (digits, with an optional dot and exponent)"),
        ("fast", "n = 'fast': must be a number (digits, with an optional dot and exponent)"),
        ("nan", "n = 'nan': must be a finite number"),
        ("-inf", "n = '-inf': must be a finite number"),
    ],
)
def test_a_sheet_cell_that_is_no_number_says_so(tmp_path, cell, message) -> None:
    """Python's float reads 1_0 as 10 (pandas does not), so the sheet had called it "not a
    finite number"; it is not a number in a sheet."""
    sheet = tmp_path / "sheet.tsv"
    sheet.write_text(f"model\tn\tv0\tp\nlinear\t{cell}\t1.0\t\n")
    with pytest.raises(ConfigError) as info:
        load_study(merge_onto_default({"grid_sheet": str(sheet)}), SCHEMA, SHEET_SCHEMA)
    assert str(info.value).endswith(f"row 1: {message}"), str(info.value)


def _study_with(overlay: dict, tmp_path: Path):
    from snakemake.utils import update_config

    config = yaml.safe_load((REPO / "config/config.yaml").read_text())
    update_config(config, overlay)
    if "grid_sheet" in overlay:
        config.pop("grid", None)
    return load_study(config, SCHEMA, SHEET_SCHEMA, base_dir=tmp_path)


def test_an_empty_grid_sheet_is_one_config_error(tmp_path: Path) -> None:
    (tmp_path / "empty.tsv").write_text("")
    with pytest.raises(ConfigError, match="the file is empty"):
        _study_with({"grid_sheet": "empty.tsv"}, tmp_path)


def test_config_angles_below_the_smallest_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match=r"angles.start = 1e-160: must be at least"):
        _study_with({"angles": {"start": 1e-160, "stop": 1e-160, "step": 1.0}}, tmp_path)
    with pytest.raises(ConfigError, match=r"plots.trajectory_angles\[0\] = 1e-160"):
        _study_with({"plots": {"trajectory_angles": [1e-160, 30.0]}}, tmp_path)


def test_keep_sweeps_takes_counts_from_zero(tmp_path: Path) -> None:
    from arcmax.study import kept_points

    study = _study_with({"keep_sweeps": 2}, tmp_path)
    assert study.keep_sweeps == 2 and study.thins_sweeps
    assert kept_points(list(range(7)), 3) == [0, 3, 6]
    assert kept_points(list(range(7)), 1) == list(range(7))
    assert kept_points(list(range(7)), 0) == []
    for bad in (-1, 1.5, "all"):
        with pytest.raises(ConfigError, match="keep_sweeps") as info:
            _study_with({"keep_sweeps": bad}, tmp_path)
        assert "\n" not in str(info.value)
