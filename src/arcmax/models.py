"""The models table: every drag model, defined once.

A drag model is the exponent ``p`` of the drag ``F/m = -n |v|^(p-1) v``: fixed for the named
models, free (within :data:`P_RANGE`) for ``power``.  Everything else that knows the models
reads this table: :mod:`arcmax.params` (validation), :mod:`arcmax.study` (the grid, the grid
sheet's checks and the workflow's wildcard constraint, :data:`MODEL_PATTERN`), the CLI's
``--model`` choices, the result metadata's method label, and the figures' colours and labels.
The config schema's and the grid-sheet schema's model enums are checked against it by
``tests/test_models.py``.  How to add a model: README, "Adding a drag model".

Standard library only: the Snakemake process imports it to build the DAG.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

#: Range of the exponent ``p`` of model ``power`` for which the accuracy is promised and
#: tested (below 0.25, strong drag takes the descent beyond the method's panels).
P_RANGE = (0.25, 4.0)


@dataclass(frozen=True)
class DragModel:
    """One drag model.

    Attributes
    ----------
    name : str
        The model's name in configs, paths (``model=<name>``), tables and the API.
    exponent : float or None
        The velocity exponent ``p`` of the drag; None when it is free (given per point, in
        :data:`P_RANGE`).
    method : str
        How the engine computes it, as recorded in result metadata (``arcmax.method``).
    label : str
        How figures name it (``"linear"``; a free exponent adds `` p = <p>``).
    colour : str
        Its colour in every figure (the paper draws linear red and quadratic purple).
    """

    name: str
    exponent: float | None
    method: str
    label: str
    colour: str

    @property
    def has_drag(self) -> bool:
        """Whether the model takes a drag strength ``n`` (every model but vacuum)."""
        return self.exponent != 0.0

    @property
    def free_exponent(self) -> bool:
        """Whether each point gives its own ``p`` (model ``power``)."""
        return self.exponent is None


#: The drag models, in the order tables, grids and figures list them.
DRAG_MODELS: tuple[DragModel, ...] = (
    DragModel(
        name="vacuum",
        exponent=0.0,
        method="closed-form",
        label="vacuum",
        colour="#222222",
    ),
    DragModel(
        name="linear",
        exponent=1.0,
        method="closed-form+lambert-w; hodograph-quadrature near beta=0 and theta=0",
        label="linear",
        colour="#d62728",
    ),
    DragModel(
        name="quadratic",
        exponent=2.0,
        method="hodograph-quadrature, closed-form speed",
        label="quadratic",
        colour="#7b3294",
    ),
    DragModel(
        name="power",
        exponent=None,
        method="hodograph-quadrature, quadrature speed",
        label="power",
        colour="#1a9850",
    ),
)

#: The models by name.
MODEL_TABLE: dict[str, DragModel] = {model.name: model for model in DRAG_MODELS}

#: Model names, in table order.
MODELS: tuple[str, ...] = tuple(MODEL_TABLE)

#: Models and the velocity exponent ``p`` they stand for (None: given per point).
MODEL_EXPONENTS: dict[str, float | None] = {m.name: m.exponent for m in DRAG_MODELS}

#: Method label of each model, as recorded in result metadata.
MODEL_METHODS: dict[str, str] = {m.name: m.method for m in DRAG_MODELS}

#: One colour per model, in every figure.
MODEL_COLOURS: dict[str, str] = {m.name: m.colour for m in DRAG_MODELS}

#: How figures name each model.
MODEL_LABELS: dict[str, str] = {m.name: m.label for m in DRAG_MODELS}

#: The models with drag: they take a drag strength ``n`` (vacuum ignores it, n = 0).
MODELS_WITH_DRAG: frozenset[str] = frozenset(m.name for m in DRAG_MODELS if m.has_drag)

#: The models whose points each give their exponent ``p`` (``power``).
FREE_EXPONENT_MODELS: frozenset[str] = frozenset(m.name for m in DRAG_MODELS if m.free_exponent)

#: The model that other exponents are suggested to use (``power``).
FREE_MODEL: str = next(m.name for m in DRAG_MODELS if m.free_exponent)

#: A model name, as the workflow's ``{model}`` wildcard matches it (``vacuum|linear|...``).
MODEL_PATTERN: str = "|".join(re.escape(name) for name in MODELS)


#: The schemas whose model enum this table writes, relative to the repository root, and the
#: indentation of that ``enum:`` line (under ``grid.model.items`` and the sheet's ``model``).
SCHEMA_ENUMS = {
    "workflow/schemas/config.schema.yaml": "          enum: ",
    "workflow/schemas/grid_sheet.schema.yaml": "    enum: ",
}


def schema_enum_line(indent: str) -> str:
    """The schemas' enum of model names, in flow style: ``enum: [vacuum, linear, ...]``."""
    return f"{indent}[{', '.join(MODELS)}]"


def write_schema_enums(root: str = ".") -> list[str]:
    """Rewrite the model enum of each schema of :data:`SCHEMA_ENUMS` from this table.

    Each schema holds exactly one line that starts with its indentation and ``enum: [``,
    the model enum; it is replaced by :func:`schema_enum_line`.  Returns the schemas changed.
    """
    from pathlib import Path

    changed = []
    for name, indent in SCHEMA_ENUMS.items():
        path = Path(root, name)
        lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
        hits = [i for i, line in enumerate(lines) if line.startswith(f"{indent}[")]
        if len(hits) != 1:
            raise ValueError(f"{name}: expected one model enum line {indent!r}[...]")
        new = schema_enum_line(indent) + "\n"
        if lines[hits[0]] != new:
            lines[hits[0]] = new
            path.write_text("".join(lines), encoding="utf-8")
            changed.append(name)
    return changed


if __name__ == "__main__":  # pragma: no cover - python -m arcmax.models [root]
    import sys

    for name in write_schema_enums(sys.argv[1] if len(sys.argv) > 1 else "."):
        print(f"arcmax.models: rewrote the model enum of {name}")
