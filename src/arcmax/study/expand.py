"""The points of a config: a grid's axes expanded, or a grid sheet's rows checked and read."""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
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
from arcmax.study.config import NOT_FINITE_NUMBER, _load_yaml, _show
from arcmax.study.errors import ConfigError
from arcmax.study.grid import GridPoint

#: Columns of a grid sheet, one row per grid point.
SHEET_COLUMNS = ("model", "n", "v0", "p")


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
    v0s = axes["v0"]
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
                try:
                    scale = g / v0**p  # n = beta g / v0^p
                except (OverflowError, ZeroDivisionError):
                    scale = math.inf
                ns = [beta * scale for beta in strengths]
                for beta, n in zip(strengths, ns, strict=True):
                    if not math.isfinite(n) or (beta > 0.0 and n == 0.0):
                        raise ConfigError(
                            f"grid.beta = {beta!r} with v0 = {v0!r}, p = {p!r}, g = {g!r}: the "
                            f"drag strength n = beta g / v0^p = {n!r} is not a finite positive "
                            "number; use values of v0 and g nearer 1"
                        )
                digits = CANONICAL_DIGITS
                new = [
                    GridPoint(model=model, n=float(f"{n:.{digits}g}") + 0.0, v0=v0, p=p)
                    for n in ns
                ]
                # Points of one (model, p, v0) differ in n only: distinct n, distinct points.
                if len({pt.n for pt in new}) != len(new):
                    seen: dict[float, float] = {}
                    for point, beta in zip(new, strengths, strict=True):
                        if point.n in seen:
                            raise ConfigError(
                                f"grid.beta: values {seen[point.n]!r} and {beta!r} give the "
                                f"same point {point.partition} at {digits} significant "
                                "digits; give distinct values"
                            )
                        seen[point.n] = beta
                points += new
                betas += strengths
    return points, betas, {k: v for k, v in axes.items() if v is not None}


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


def _sheet_bounds(sheet_schema: str | Path | None) -> dict[str, Mapping[str, Any]]:
    """The per-column rules of the grid-sheet schema (its ``properties``)."""
    if sheet_schema is None:
        return {}
    return dict(_load_yaml(sheet_schema).get("properties", {}))


def _check_row_widths(path: Path, where: str) -> None:
    """Refuse a header that names a column twice, and a row with more cells than it has.

    pandas would rename a second ``n`` to ``n.1``, and take the extra leading cells of a long
    row as its index and read the rest shifted, so that the error named a column the file
    does not have (``n.1``) or the wrong one (``model = '1'``).
    """
    width = None
    row = 0
    with open(path, encoding="utf-8", errors="replace", newline="") as lines:
        for line in lines:  # (undecodable bytes: the table reader refuses the file)
            text = line.rstrip("\r\n")
            if not text.strip() or text.lstrip().startswith("#"):
                continue
            cells = text.split("\t")
            if width is None:
                width = len(cells)
                names = [name.strip() for name in cells]
                twice = [name for i, name in enumerate(names) if name in names[:i]]
                if twice:
                    raise ConfigError(
                        f"{where}: the header names column {twice[0]!r} twice; the columns "
                        f"must be {', '.join(SHEET_COLUMNS)}, each once"
                    )
                continue
            row += 1
            if len(cells) > width:
                raise ConfigError(
                    f"{where} row {row}: {len(cells)} tab-separated cells, but the header has "
                    f"{width} columns ({', '.join(SHEET_COLUMNS)})"
                )


def _read_sheet(path: Path, sheet_schema: str | Path | None) -> list[GridPoint]:
    """Points of a grid sheet (TSV, one row per point, columns model, n, v0, p), in row order.

    The rows are checked column by column against ``workflow/schemas/grid_sheet.schema.yaml``
    (enum, minimum, exclusiveMinimum), vectorised, so that a sheet of 10^5 rows is checked in
    well under a second.
    """
    import numpy as np
    import pandas as pd

    where = f"grid_sheet {str(path)!r}"
    if path.is_dir():
        raise ConfigError(f"grid_sheet = {str(path)!r}: a folder, not a file")
    if not path.is_file():
        raise ConfigError(f"grid_sheet = {str(path)!r}: no such file")
    _check_row_widths(path, where)
    try:
        frame = pd.read_csv(path, sep="\t", dtype=str, keep_default_na=False, comment="#")
    except pd.errors.EmptyDataError:
        raise ConfigError(
            f"{where}: the file is empty; give a header line ({', '.join(SHEET_COLUMNS)}, "
            "tab-separated) and one row per grid point"
        ) from None
    except (pd.errors.ParserError, UnicodeDecodeError) as err:
        raise ConfigError(f"{where}: not a tab-separated table ({err})") from None
    frame.columns = [c.strip() for c in frame.columns]
    missing = [c for c in SHEET_COLUMNS if c not in frame.columns]
    if missing:
        raise ConfigError(
            f"{where}: missing column {missing[0]!r}; the columns must be "
            f"{', '.join(SHEET_COLUMNS)} (found {', '.join(frame.columns) or 'none'})"
        )
    extra = [c for c in frame.columns if c not in SHEET_COLUMNS]
    if extra:
        raise ConfigError(
            f"{where}: unknown column {extra[0]!r}; the columns must be {', '.join(SHEET_COLUMNS)}"
        )
    if frame.empty:
        raise ConfigError(f"{where}: the grid is empty; give at least one row")
    rules = _sheet_bounds(sheet_schema)
    models = frame["model"].str.strip().to_numpy()
    allowed = rules.get("model", {}).get("enum", list(MODELS))
    bad = ~np.isin(models, allowed)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ConfigError(
            f"{where} row {i + 1}: model = {models[i]!r}: must be one of {', '.join(allowed)}"
        )
    columns: dict[str, Any] = {}
    for col in ("n", "v0", "p"):
        text = frame[col].str.strip()
        given = (text != "").to_numpy()
        numbers = pd.to_numeric(text.where(text != "", "nan"), errors="coerce").to_numpy(float)
        for i in np.flatnonzero(given & np.isnan(numbers)):
            message = (
                "must be a finite number"
                if NOT_FINITE_NUMBER.fullmatch(text.iloc[i])
                else "must be a number (digits, with an optional dot and exponent)"
            )
            raise ConfigError(f"{where} row {i + 1}: {col} = {text.iloc[i]!r}: {message}")
        bad = given & ~np.isfinite(numbers)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ConfigError(
                f"{where} row {i + 1}: {col} = {text.iloc[i]!r}: must be a finite number"
            )
        rule = rules.get(col, {})
        for kind, test, words in (
            ("minimum", lambda x, b: x >= b, "must be >= {b!r}"),
            ("exclusiveMinimum", lambda x, b: x > b, "must be > {b!r}"),
        ):
            if kind in rule:
                bad = given & ~test(numbers, rule[kind])
                if bad.any():
                    i = int(np.flatnonzero(bad)[0])
                    raise ConfigError(
                        f"{where} row {i + 1}: {col} = {float(numbers[i])!r}: "
                        + words.format(b=rule[kind])
                    )
        columns[col] = (given, numbers)
    for col in [c for c in rules.get("required", ["model", "v0"]) if c in columns]:
        given, _ = columns[col]
        if not given.all():
            i = int(np.flatnonzero(~given)[0])
            raise ConfigError(f"{where} row {i + 1}: {col} is missing: it is required")
    # Python lists: indexing numpy arrays element by element costs 10x more at 10^5 rows.
    n_given, n_values = (a.tolist() for a in columns["n"])
    p_given, p_values = (a.tolist() for a in columns["p"])
    v0_values = columns["v0"][1].tolist()
    models = models.tolist()
    values = {v for col in (n_values, p_values, v0_values) for v in col if v == v}  # not NaN
    canon = {v: canonical_float(v) for v in values}
    canon_fixed = {m: canonical_float(e) for m, e in MODEL_EXPONENTS.items() if e is not None}
    points: list[GridPoint] = []
    seen: dict[GridPoint, int] = {}
    for i in range(len(models)):
        model, row = str(models[i]), i + 1
        fixed = MODEL_EXPONENTS[model]
        drag = model in MODELS_WITH_DRAG
        named = fixed is not None and drag  # linear, quadratic
        if p_given[i] and named and p_values[i] != fixed:
            raise ConfigError(
                f"{where} row {row}: p = {float(p_values[i])!r}: model {model!r} has p = "
                f"{fixed!r}; leave p empty or use model {FREE_MODEL!r}"
            )
        if not drag:  # vacuum: neither n nor p may be set
            for name, given, value in (("n", n_given, n_values), ("p", p_given, p_values)):
                if given[i] and value[i] != 0:
                    raise ConfigError(
                        f"{where} row {row}: {name} = {float(value[i])!r}: model {model!r} has "
                        f"no drag; leave {name} empty or 0"
                    )
        if fixed is None and not p_given[i]:
            raise ConfigError(
                f"{where} row {row}: p is missing: model {model!r} needs p, "
                f"{P_RANGE[0]:g} <= p <= {P_RANGE[1]:g}"
            )
        if drag and not n_given[i]:
            raise ConfigError(f"{where} row {row}: n is missing: model {model!r} needs n >= 0")
        point = GridPoint(  # as make_point builds it, from values canonicalised once each
            model=model,
            n=canon[n_values[i]] if n_given[i] and drag else 0.0,
            v0=canon[v0_values[i]],
            p=canon[p_values[i]] if fixed is None else canon_fixed[model],
        )
        if point in seen:
            raise ConfigError(
                f"{where} row {row} duplicates row {seen[point]} ({point.partition}); "
                "each grid point may appear once"
            )
        seen[point] = row
        points.append(point)
    return points
