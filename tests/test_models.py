"""The models table: every copy of the drag models is derived from it or checked.

What a new model of :data:`arcmax.models.DRAG_MODELS` needs beyond its row is written in the
docs/how-to/add-drag-model.md; these tests are what fails when a copy has drifted.
"""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest
import yaml
from workflow_helpers import REPO

from arcmax import models
from arcmax.models import DRAG_MODELS, MODEL_PATTERN, MODELS, P_RANGE


def test_schema_enums_are_the_table() -> None:
    """Exact: both schemas' model enums list the table's names, in its order (regenerate with
    ``uv run python -m arcmax.models``)."""
    config = yaml.safe_load((REPO / "workflow/schemas/config.schema.yaml").read_text())
    sheet = yaml.safe_load((REPO / "workflow/schemas/grid_sheet.schema.yaml").read_text())
    assert config["properties"]["grid"]["properties"]["model"]["items"]["enum"] == list(MODELS)
    assert sheet["properties"]["model"]["enum"] == list(MODELS)


def test_schema_generator_is_idempotent_and_fixes_a_stale_enum(tmp_path) -> None:
    """The generator leaves current schemas alone and rewrites a stale enum line."""
    for name in models.SCHEMA_ENUMS:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(REPO / name, tmp_path / name)
    assert models.write_schema_enums(str(tmp_path)) == []
    name = "workflow/schemas/grid_sheet.schema.yaml"
    text = (tmp_path / name).read_text()
    (tmp_path / name).write_text(text.replace("enum: [vacuum, ", "enum: [", 1))
    assert models.write_schema_enums(str(tmp_path)) == [name]
    assert (tmp_path / name).read_text() == text


def test_wildcard_constraint_is_built_from_the_table() -> None:
    """common.smk constrains {model} with the table's pattern, not a copy of the names."""
    common = (REPO / "workflow/rules/common.smk").read_text()
    assert re.search(r"^\s+model=MODEL_PATTERN,$", common, re.M)
    for name in MODELS:
        assert re.fullmatch(MODEL_PATTERN, name)
    for other in ("plasma", "linearx", "", "vacuum|linear"):
        assert not re.fullmatch(MODEL_PATTERN, other)


def test_params_and_cli_read_the_table() -> None:
    from arcmax import cli, params

    assert params.MODELS is models.MODELS
    assert params.MODEL_EXPONENTS is models.MODEL_EXPONENTS
    assert params.P_RANGE is models.P_RANGE
    choices = next(
        a.choices
        for a in cli.build_parser()._subparsers._group_actions[0].choices["sweep"]._actions
        if a.dest == "model"
    )
    assert tuple(choices) == MODELS


def test_table_facts() -> None:
    """Exact: the paper's models and power-law drag, with the facts the grid and the
    validation derive from each row (a new row may follow them;
    docs/how-to/add-drag-model.md)."""
    paper = {"vacuum": 0.0, "linear": 1.0, "quadratic": 2.0, "power": None}
    assert list(MODELS)[:3] == ["vacuum", "linear", "quadratic"] and MODELS[-1] == "power"
    assert {m: models.MODEL_EXPONENTS[m] for m in paper} == paper
    assert models.MODELS_WITH_DRAG == {m.name for m in DRAG_MODELS if m.exponent != 0.0}
    assert "vacuum" not in models.MODELS_WITH_DRAG and "power" in models.MODELS_WITH_DRAG
    assert models.FREE_EXPONENT_MODELS == {"power"}
    assert models.FREE_MODEL == "power"
    assert P_RANGE == (0.25, 4.0)
    assert len(set(models.MODEL_COLOURS.values())) == len(MODELS)


def _exponents(model: models.DragModel) -> list[float | None]:
    return [None] if not model.free_exponent else [P_RANGE[0], 1.5, P_RANGE[1]]


@pytest.mark.parametrize(
    ("model", "p"),
    [(m.name, p) for m in DRAG_MODELS for p in _exponents(m)],
)
def test_every_model_of_the_table_meets_the_stated_accuracy(model: str, p: float | None) -> None:
    """Independent method: every row of the table, against a DOP853 integration at 1e-12.

    A new row is checked here without a new test: its sweep must agree with the time-domain
    reference (:mod:`arcmax.reference`) to 1e-9 relative, the engine's stated 1e-10 plus the
    reference's own error.
    """
    from references.dop853_reference import reference_sweep

    from arcmax import sweep

    theta = np.radians([5.0, 30.0, 60.0, 85.0])
    drag = models.MODEL_TABLE[model].has_drag
    kwargs = {"n": 0.7 if drag else 0.0, "v0": 2.0, "g": 9.81, "p": p}
    fast = sweep(model, theta_rad=theta, **kwargs)
    slow = reference_sweep(model, theta, **kwargs)
    for column in ("arc_length", "flight_time", "range"):
        np.testing.assert_allclose(fast[column].to_numpy(), slow[column], rtol=1e-9)
