"""The column table: name, dtype, unit and meaning of every column of the study's datasets.

One entry per column name (:data:`COLUMNS`); the tables list their columns by name
(:data:`SWEEP_SHARD_COLUMNS`, :data:`OPTIMA_SHARD_COLUMNS`, :data:`MAXIMA_COLUMNS`, the fits'
:func:`fit_columns`).  Everything that documents a column reads it from here: the data card
(:mod:`arcmax.data.datacard`), the RO-Crate's ``variableMeasured`` entities
(:mod:`arcmax.data.crate`, through :func:`describe`) and the report's maxima table (through
:data:`UNITS`).  The Findings tables, whose columns are summary numbers rather than
quantities of a flight, have their own table: :data:`FINDINGS`.

A quantity that is both a column of a sweep (one value per angle) and of the optimum tables
(its value at the optimum) carries both meanings: :attr:`Column.description` and
:attr:`Column.at_optimum`.  Standard library only: the Snakemake process may import it.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from arcmax.api import SWEEP_COLUMNS as API_SWEEP_COLUMNS
from arcmax.data.column_type import Column, column_table
from arcmax.data.findings_columns import FINDINGS
from arcmax.models import MODELS
from arcmax.study import OPTIMUM_OBJECTIVES

_AT_OPTIMUM = "the engine's refined maximising angle (root of dL/dtheta)"
_UNRESOLVED = "maximising angles closer than this are not resolved by double precision"

#: Every column of the sweep and optima shards, ``maxima`` and ``fits``, by name.
COLUMNS: dict[str, Column] = column_table(
    # The grid point: the Hive partition ``model`` and the float parameters.
    Column("model", "string", "-", f"drag model: {', '.join(MODELS[:-1])} or {MODELS[-1]}"),
    Column(
        "n",
        "double",
        "1/s for linear, 1/m for quadratic, m^(1-p) s^(p-2) in general",
        "drag strength in F/m = -n |v|^(p-1) v (0 for vacuum)",
    ),
    Column("v0", "double", "m/s", "launch speed"),
    Column("g", "double", "m/s^2", "gravitational acceleration"),
    Column("p", "double", "-", "velocity exponent of the drag (0 vacuum, 1 linear, 2 quadratic)"),
    Column(
        "beta",
        "double",
        "- (n v0^p / g)",
        "drag number n v0^p / g (for a grid given in beta, the configured value, from which n "
        "was derived); theta* depends on beta alone",
    ),
    # The flight at one launch angle (a sweep row), or at the optimum.
    Column("theta_rad", "double", "rad", "launch angle"),
    Column("theta_deg", "double", "degrees", "launch angle (exactly the configured grid value)"),
    Column("arc_length", "double", "m", "length of the path from launch back to launch height"),
    Column(
        "flight_time",
        "double",
        "s",
        "time of flight back to launch height",
        "time of flight at theta_max_deg",
    ),
    Column("range", "double", "m", "horizontal distance at landing", "range at theta_max_deg"),
    Column("max_height", "double", "m", "apex height", "apex height at theta_max_deg"),
    Column("impact_speed", "double", "m/s", "speed at landing"),
    Column(
        "impact_angle_deg",
        "double",
        "degrees below the horizontal",
        "angle of the velocity at landing, below the horizontal",
    ),
    # The refined optimum (optima shards, maxima, fits).
    Column("theta_max_deg", "double", "degrees", _AT_OPTIMUM),
    Column("theta_max_rad", "double", "rad", _AT_OPTIMUM),
    Column(
        "theta_max_uncertainty_deg",
        "double",
        "degrees (angles this close to theta_max_deg are not resolved)",
        _UNRESOLVED,
    ),
    Column("arc_length_max", "double", "m", "arc length at theta_max_deg"),
    Column("range_theta_max_deg", "double", "degrees", "launch angle that maximises the range"),
    Column(
        "range_theta_max_uncertainty_deg",
        "double",
        "degrees",
        "range-maximising angles closer than this are not resolved by double precision",
    ),
    Column("range_max", "double", "m", "the largest range, at range_theta_max_deg"),
    # The grid maximum (maxima): the paper's method.
    Column(
        "grid_theta_max_deg",
        "double",
        "degrees",
        "the swept angle with the largest arc length (the paper's method)",
    ),
    Column("grid_arc_length_max", "double", "m", "arc length at grid_theta_max_deg"),
    # The polynomial fits (fits; coef_<k> and fit_d<d>_theta_max_deg: :func:`column`).
    Column("degree", "int64", "-", "degree of the fitted polynomial"),
    Column(
        "rms_residual", "double", "m", "root-mean-square residual of the fit over the swept angles"
    ),
    Column("r_squared", "double", "-", "coefficient of determination of the fit"),
    Column("fit_theta_max_deg", "double", "degrees", "angle of the fitted polynomial's maximum"),
    Column("fit_arc_length_max", "double", "m", "fitted polynomial's maximum arc length"),
    Column(
        "fit_theta_max_error_deg",
        "double",
        "degrees",
        "fitted maximum's angle minus theta_max_deg",
    ),
)

_COEF = re.compile(r"coef_(\d+)")
_FIT_MAX = re.compile(r"fit_d(.*)_theta_max_deg")


def column(name: str) -> Column | None:
    """The entry of ``name``: :data:`COLUMNS`, or a numbered one (``coef_3``, ``fit_d3_...``)."""
    if name in COLUMNS:
        return COLUMNS[name]
    if match := _COEF.fullmatch(name):
        k = int(match[1])
        return Column(
            name,
            "double",
            "m" if k == 0 else f"m/rad^{k}",
            f"coefficient of theta^{k} (theta in rad) in the fit a + b theta + ...",
        )
    if match := _FIT_MAX.fullmatch(name):
        return Column(
            name,
            "double",
            "degrees",
            f"maximising angle of the degree-{match[1]} polynomial fit",
        )
    return None


#: Parameter columns of every shard row, before the quantities (all float64; ``model`` is the
#: Hive partition ``model=<m>``).
PARAMETER_COLUMNS = ("n", "v0", "p", "g", "beta")

#: Columns of :func:`arcmax.sweep`, in order: the angle, then the flight there (the API's).
SWEEP_COLUMNS = API_SWEEP_COLUMNS

#: Columns of the range optimum, in the optimum tables when it is computed.
_RANGE_OPTIMUM_COLUMNS = (
    ("range_theta_max_deg", "range_theta_max_uncertainty_deg", "range_max")
    if "range" in OPTIMUM_OBJECTIVES
    else ()
)

#: Columns of a sweep shard: the parameters, then :data:`SWEEP_COLUMNS`.
SWEEP_SHARD_COLUMNS = (*PARAMETER_COLUMNS, *SWEEP_COLUMNS)

#: Columns of an optima shard: the parameters, then the refined arc-length optimum and the
#: flight there (the keys of :func:`arcmax.optimum`), then the range optimum when available.
OPTIMA_SHARD_COLUMNS = (
    *PARAMETER_COLUMNS,
    "theta_max_deg",
    "theta_max_rad",
    "theta_max_uncertainty_deg",
    "arc_length_max",
    "flight_time",
    "range",
    "max_height",
    "impact_speed",
    "impact_angle_deg",
    *_RANGE_OPTIMUM_COLUMNS,
)

#: Columns of ``maxima.parquet`` / ``maxima.csv`` before the ``fit_d<d>_theta_max_deg`` ones.
MAXIMA_COLUMNS = (
    "model",
    "n",
    "v0",
    "g",
    "p",
    "beta",
    "theta_max_deg",
    "theta_max_uncertainty_deg",
    "arc_length_max",
    "flight_time",
    "range",
    "max_height",
    *_RANGE_OPTIMUM_COLUMNS,
    "grid_theta_max_deg",
    "grid_arc_length_max",
)


def maxima_columns(degrees: list[int] | tuple[int, ...]) -> list[str]:
    """All columns of ``maxima``: :data:`MAXIMA_COLUMNS`, then one fit maximum per degree."""
    return [*MAXIMA_COLUMNS, *(f"fit_d{d}_theta_max_deg" for d in degrees)]


def fit_columns(degrees: list[int] | tuple[int, ...]) -> list[str]:
    """All columns of ``fits`` for the fitted ``degrees``, in the files' order."""
    return [
        "model",
        "n",
        "v0",
        "g",
        "p",
        "beta",
        "degree",
        *(f"coef_{k}" for k in range(max(degrees) + 1)),
        "rms_residual",
        "r_squared",
        "fit_theta_max_deg",
        "fit_arc_length_max",
        "theta_max_deg",
        "fit_theta_max_error_deg",
    ]


#: Unit of every column of :data:`COLUMNS`, by name.
UNITS = {name: c.unit for name, c in COLUMNS.items()}


def field_metadata(table: str, names: Iterable[str]) -> dict[str, dict[str, str]]:
    """The Parquet field metadata of columns ``names`` of a table kind: ``unit`` and
    ``description`` (:func:`describe`), for the columns the table documents."""
    out = {}
    for name in names:
        unit, description = describe(table, name)
        if unit is not None:
            out[name] = {"unit": unit, "description": description}
    return out


def describe(table: str, name: str) -> tuple[str | None, str]:
    """Unit and description of column ``name`` of a table kind (``sweeps``, ``maxima``, ...).

    ``table`` is the first part of the file's path without suffix: ``sweeps``, ``optima``,
    ``maxima``, ``fits`` or ``findings``.  The unit is None for a column the table does not
    know (the tests refuse it), with the description ``undocumented column``.
    """
    entry = FINDINGS.get(name) if table == "findings" else column(name)
    if entry is None:
        return None, "undocumented column"
    return entry.unit, entry.meaning(table)
