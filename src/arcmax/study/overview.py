"""What a study is, in words and as data: the resolved config and the one-line summary."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from arcmax.study.canonical import canonical_number
from arcmax.study.expand import GRID_AXES, _axis
from arcmax.study.grid import GridPoint, Study


def _point_record(pt: GridPoint, beta: float | None, g: float) -> dict[str, Any]:
    return {
        "model": pt.model,
        "n": pt.n,
        "v0": pt.v0,
        "p": pt.p,
        "beta": beta if beta is not None else pt.beta(g),
    }


def resolved_config(study: Study) -> dict[str, Any]:
    """The config as run: the input with defaults, plus the expanded grid and angle list.

    ``resolved.points`` lists every point with its ``beta``: the configured value for a grid
    in ``beta``, else ``n v0^p / g``.  ``resolved.featured`` lists the featured points.
    """
    out = {k: v for k, v in study.config.items()}
    beta_of = study.beta_of
    out["resolved"] = {
        "points": [_point_record(pt, beta_of.get(pt), study.g) for pt in study.points],
        "angles_deg": list(study.angles_deg),
        "featured": [_point_record(pt, beta_of.get(pt), study.g) for pt in study.featured],
        "shard_size": study.shard_size,
    }
    return out


def _describe_axis(spec: Any, values: Sequence[float]) -> str:
    if isinstance(spec, Mapping):
        return (
            f"{len(values)} {spec.get('scale', 'linear')} from {canonical_number(values[0])} "
            f"to {canonical_number(values[-1])}"
        )
    shown = ", ".join(canonical_number(v) for v in values[:6])
    return f"[{shown}{', ...' if len(values) > 6 else ''}]"


def _count(k: int, noun: str) -> str:
    return f"{k} {noun}" + ("" if k == 1 else "s")


def study_summary(study: Study, inherited: Sequence[str] = (), sources: Sequence[str] = ()) -> str:
    """One line with the study's size and grid, printed before any job runs.

    ``points`` grid points, ``angles`` swept angles, ``sweeps = points x angles`` arc
    lengths; the grid's axes (or sheet); the config files and the keys taken from the default
    config (``inherited``, from :func:`replace_grid`).
    """
    counts: dict[str, int] = {}
    for pt in study.points:
        counts[pt.model] = counts.get(pt.model, 0) + 1
    per_model = ", ".join(f"{m} {c}" for m, c in counts.items())
    size = (
        f"{_count(len(study.points), 'point')} ({per_model}) x "
        f"{_count(len(study.angles_deg), 'angle')} = "
        f"{_count(len(study.points) * len(study.angles_deg), 'sweep value')}"
    )
    config = study.config
    if config.get("grid_sheet"):
        grid = f"grid_sheet {config['grid_sheet']}"
    else:
        grid_cfg = config.get("grid", {})
        axes = {key: _axis(grid_cfg, key) for key in GRID_AXES if key in grid_cfg}
        grid = "; ".join(
            [f"model [{', '.join(map(str, grid_cfg.get('model', [])))}]"]
            + [f"{k} {_describe_axis(grid_cfg[k], v)}" for k, v in axes.items() if v]
        )
    where = f" from {', '.join(sources)}" if sources else ""
    inherit = f"; from config/config.yaml: {', '.join(inherited)}" if inherited else ""
    return (
        f"study {study.name!r}{where}: {size}; {grid}; g = {canonical_number(study.g)}; "
        f"angles {canonical_number(study.angles_deg[0])} to "
        f"{canonical_number(study.angles_deg[-1])}{inherit}"
    )
