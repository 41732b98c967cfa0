"""A grid sheet: a TSV of one grid point per row (columns model, n, v0, p), checked column
by column against its schema (vectorised, for 10^5 rows) and read into grid points."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from arcmax.models import FREE_MODEL, MODEL_EXPONENTS, MODELS, MODELS_WITH_DRAG, P_RANGE
from arcmax.study.canonical import canonical_float
from arcmax.study.errors import ConfigError
from arcmax.study.grid import GridPoint
from arcmax.study.yaml_read import NOT_FINITE_NUMBER, _load_yaml

#: Columns of a grid sheet, one row per grid point.
SHEET_COLUMNS = ("model", "n", "v0", "p")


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

    where = f"grid_sheet {str(path)!r}"
    frame = _read_frame(path, where)
    rules = _sheet_bounds(sheet_schema)
    models = frame["model"].str.strip().to_numpy()
    allowed = rules.get("model", {}).get("enum", list(MODELS))
    bad = ~np.isin(models, allowed)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ConfigError(
            f"{where} row {i + 1}: model = {models[i]!r}: must be one of {', '.join(allowed)}"
        )
    columns = {col: _numbers(frame, col, rules.get(col, {}), where) for col in ("n", "v0", "p")}
    for col in [c for c in rules.get("required", ["model", "v0"]) if c in columns]:
        given, _ = columns[col]
        if not given.all():
            i = int(np.flatnonzero(~given)[0])
            raise ConfigError(f"{where} row {i + 1}: {col} is missing: it is required")
    return _sheet_points(models.tolist(), columns, where)


def _read_frame(path: Path, where: str) -> Any:
    """The sheet as a table of strings, its columns checked (names, none missing, no other)."""
    import pandas as pd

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
    return frame


def _numbers(frame: Any, col: str, rule: Mapping[str, Any], where: str) -> tuple[Any, Any]:
    """Column ``col`` as numbers: (given, values), each checked finite and against the
    schema's ``minimum`` and ``exclusiveMinimum`` (``rule``)."""
    import numpy as np
    import pandas as pd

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
    return given, numbers


def _sheet_points(
    models: list[str], columns: Mapping[str, tuple[Any, Any]], where: str
) -> list[GridPoint]:
    """The grid points of the checked rows: each row's model agrees with its n and p, and no
    row repeats another."""
    # Python lists: indexing numpy arrays element by element costs 10x more at 10^5 rows.
    n_given, n_values = (a.tolist() for a in columns["n"])
    p_given, p_values = (a.tolist() for a in columns["p"])
    v0_values = columns["v0"][1].tolist()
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
