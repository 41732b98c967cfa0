"""The points of a config's grid: its axes (lists or ranges) checked and expanded.

A grid sheet's rows are read by :mod:`arcmax.study.sheet`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from arcmax.models import (
    FREE_EXPONENT_MODELS,
    FREE_MODEL,
    MODEL_EXPONENTS,
    MODELS,
    MODELS_WITH_DRAG,
    P_RANGE,
)
from arcmax.study.canonical import CANONICAL_DIGITS, canonical_float, canonical_number
from arcmax.study.config import _show
from arcmax.study.errors import ConfigError
from arcmax.study.grid import GridPoint

#: Most grid points a study may hold: ten times the largest study the pipeline is sized for
#: (10^5 points), and it stops a typo in a range's ``num`` before any point is built.
MAX_GRID_POINTS = 1_000_000


#: Grid axes: ``n`` and ``beta`` are alternatives (exactly one for a grid with drag).
GRID_AXES = ("n", "beta", "v0", "p")


def _range_values(spec: Mapping[str, Any], where: str) -> list[float]:
    """The values of a range axis ``{start, stop, num, scale}``, start and stop exact."""
    start, stop, num = float(spec["start"]), float(spec["stop"]), int(spec["num"])
    scale = spec.get("scale", "linear")
    if start > stop:
        raise ConfigError(
            f"{where}.start = {start!r} with {where}.stop = {stop!r}: start must be <= stop"
        )
    if num > MAX_GRID_POINTS:
        raise ConfigError(
            f"{where}.num = {num}: at most {MAX_GRID_POINTS} values (grid points) are allowed"
        )
    if num == 1:
        if stop != start:
            raise ConfigError(
                f"{where}.num = 1: a range of one value needs stop = start "
                f"(got start {start!r}, stop {stop!r}); or give num >= 2"
            )
        return [start]
    if scale == "log":
        if start <= 0.0:
            raise ConfigError(
                f"{where}.start = {start!r}: a log range needs start > 0 (scale: log); "
                "use scale: linear to start at 0"
            )
        lo, hi = math.log10(start), math.log10(stop)
        values = [10.0 ** (lo + (hi - lo) * k / (num - 1)) for k in range(num)]
    else:
        values = [start + (stop - start) * k / (num - 1) for k in range(num)]
    values[0], values[-1] = start, stop
    return values


def _axis(grid: Mapping[str, Any], key: str) -> tuple[float, ...] | None:
    """The canonical values of grid axis ``key`` (list or range), or None if it is not given.

    Values that are the same at :data:`CANONICAL_DIGITS` significant digits are an error:
    they would be one grid point.
    """
    if key not in grid:
        return None
    spec = grid[key]
    where = f"grid.{key}"
    raw = _range_values(spec, where) if isinstance(spec, Mapping) else [float(v) for v in spec]
    values = tuple(canonical_float(v) for v in raw)
    if len(set(values)) < len(values):
        seen: dict[float, int] = {}
        for i, v in enumerate(values):
            if v in seen:
                raise ConfigError(
                    f"{where} = {_show(spec)}: values {seen[v]} and {i} ({raw[seen[v]]!r} and "
                    f"{raw[i]!r}) are both {canonical_number(v)} at {CANONICAL_DIGITS} "
                    "significant digits; give distinct values (a range: fewer values or a "
                    "wider span)"
                )
            seen[v] = i
    return values


def _grid_points(
    grid: Mapping[str, Any], g: float
) -> tuple[list[GridPoint], list[float], dict[str, tuple[float, ...]]]:
    """Expand the grid: its points, the configured beta of each (beta grids) and its axes."""
    models = list(grid.get("model", []))
    if not models:
        shown = "is missing" if "model" not in grid else "= []"
        raise ConfigError(f"grid.model {shown}: the grid is empty; give at least one model")
    axes = {key: _axis(grid, key) for key in GRID_AXES}
    strength = _check_axes(grid, models, axes)
    v0s = axes["v0"]
    assert v0s is not None
    strengths = axes[strength] or ()
    count = sum(
        len(v0s)
        if m not in MODELS_WITH_DRAG
        else len(strengths) * len(v0s) * (len(axes["p"] or ()) if m in FREE_EXPONENT_MODELS else 1)
        for m in models
    )
    if count > MAX_GRID_POINTS:
        raise ConfigError(
            f"grid: {count} points; at most {MAX_GRID_POINTS} are allowed (fewer values, or "
            "several studies)"
        )
    points: list[GridPoint] = []
    betas: list[float] = []  # parallel to points, for a beta grid
    # Axis values are canonical already, so points are built directly (make_point would
    # canonicalise each value again, a third of the time at 10^5 points).
    for model in models:
        if model not in MODELS_WITH_DRAG:  # vacuum: n = 0, its own p
            p = canonical_float(MODEL_EXPONENTS[model] or 0.0)
            points += [GridPoint(model=model, n=0.0, v0=v0, p=p) for v0 in v0s]
            if strength == "beta":
                betas += [0.0] * len(v0s)  # vacuum: no drag
            continue
        fixed = MODEL_EXPONENTS[model]
        ps = axes["p"] if fixed is None else (canonical_float(fixed),)
        assert ps is not None
        for p in ps:
            if strength == "n":
                points += [
                    GridPoint(model=model, n=n, v0=v0, p=p) for n in strengths for v0 in v0s
                ]
                continue
            for v0 in v0s:
                points += _beta_points(model, p, v0, strengths, g)
                betas += strengths
    return points, betas, {k: v for k, v in axes.items() if v is not None}


def _check_axes(
    grid: Mapping[str, Any], models: list[str], axes: Mapping[str, tuple[float, ...] | None]
) -> str:
    """Check that the axes fit the models; returns the axis of the drag strength (n or beta)."""
    drag = [m for m in models if m in MODELS_WITH_DRAG]
    if axes["v0"] is None:
        raise ConfigError("grid.v0 is missing: give at least one launch speed v0 > 0")
    if not axes["v0"]:
        raise ConfigError("grid.v0 = []: the grid is empty; give at least one v0 > 0")
    strength = "n"
    if drag:
        if axes["n"] is not None and axes["beta"] is not None:
            raise ConfigError(
                f"grid.n = {_show(grid['n'])} and grid.beta = {_show(grid['beta'])}: give "
                "exactly one of them (beta = n v0^p / g; each point gets n = beta g / v0^p)"
            )
        if axes["n"] is None and axes["beta"] is None:
            raise ConfigError(
                f"grid.n is missing: model {drag[0]!r} needs drag strengths; give exactly one "
                "of grid.n and grid.beta"
            )
        strength = "n" if axes["n"] is not None else "beta"
        if not axes[strength]:
            raise ConfigError(
                f"grid.{strength} = []: the grid of model {drag[0]!r} is empty; give at least "
                "one value"
            )
    free = [m for m in models if m in FREE_EXPONENT_MODELS]
    if free and not axes["p"]:
        shown = "is missing" if axes["p"] is None else "= []"
        raise ConfigError(
            f"grid.p {shown}: model {free[0]!r} needs at least one exponent p, "
            f"{P_RANGE[0]:g} <= p <= {P_RANGE[1]:g}"
        )
    if axes["p"] and not free:
        raise ConfigError(
            f"grid.p = {_show(grid['p'])}: no model of grid.model ({', '.join(models)}) takes "
            f"an exponent, so p would have no effect; remove grid.p, or add model "
            f"{FREE_MODEL!r} to grid.model"
        )
    if strength == "beta" and drag:
        from arcmax import params

        top = max(axes["beta"] or (0.0,))
        if top > params.BETA_MAX:
            raise ConfigError(
                f"grid.beta = {_show(grid['beta'])}: holds beta = {top!r}; must be <= "
                f"{params.BETA_MAX:g}, the largest drag number for which the accuracy is "
                "promised (arcmax.params.BETA_MAX)"
            )
    return strength


def _beta_points(
    model: str, p: float, v0: float, betas: tuple[float, ...], g: float
) -> list[GridPoint]:
    """The points of one (model, p, v0) of a beta grid: n = beta g / v0^p, each distinct."""
    try:
        scale = g / v0**p  # n = beta g / v0^p
    except (OverflowError, ZeroDivisionError):
        scale = math.inf
    ns = [beta * scale for beta in betas]
    for beta, n in zip(betas, ns, strict=True):
        if not math.isfinite(n) or (beta > 0.0 and n == 0.0):
            raise ConfigError(
                f"grid.beta = {beta!r} with v0 = {v0!r}, p = {p!r}, g = {g!r}: the "
                f"drag strength n = beta g / v0^p = {n!r} is not a finite positive "
                "number; use values of v0 and g nearer 1"
            )
    digits = CANONICAL_DIGITS
    new = [GridPoint(model=model, n=float(f"{n:.{digits}g}") + 0.0, v0=v0, p=p) for n in ns]
    # Points of one (model, p, v0) differ in n only: distinct n, distinct points.
    if len({pt.n for pt in new}) != len(new):
        seen: dict[float, float] = {}
        for point, beta in zip(new, betas, strict=True):
            if point.n in seen:
                raise ConfigError(
                    f"grid.beta: values {seen[point.n]!r} and {beta!r} give the "
                    f"same point {point.partition} at {digits} significant "
                    "digits; give distinct values"
                )
            seen[point.n] = beta
    return new


def _sorted_points(
    points: list[GridPoint], betas: list[float]
) -> tuple[list[GridPoint], list[float]]:
    """Points in grid order (model as in :data:`MODELS`, then n, v0, p), betas alongside.

    One ``numpy.lexsort`` instead of a Python sort on tuple keys: a third of the time at
    10^5 points.  Points are distinct already (grid axes are checked distinct, beta and
    sheet points too), so the order is total.
    """
    import numpy as np

    if len(points) < 2:
        return points, betas
    rank = {model: i for i, model in enumerate(MODELS)}
    order = np.lexsort(
        (
            np.fromiter((pt.p for pt in points), float, len(points)),
            np.fromiter((pt.v0 for pt in points), float, len(points)),
            np.fromiter((pt.n for pt in points), float, len(points)),
            np.fromiter((rank[pt.model] for pt in points), int, len(points)),
        )
    ).tolist()
    return [points[i] for i in order], ([betas[i] for i in order] if betas else betas)
