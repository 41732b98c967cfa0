"""The study's datasets: sweep files, refined optima, the maxima table, and reading them back.

A sweep file holds :data:`arcmax.SWEEP_COLUMNS` for one grid point; the grid point itself is
spelled by its Hive-style folder (``model=<m>/n=<n>/v0=<v0>/p=<p>``), so that
``pandas.read_parquet``, :mod:`pyarrow.dataset` and DuckDB (``hive_partitioning=true``) read a
study's ``sweeps/`` folder as one table with ``model``, ``n``, ``v0`` and ``p`` as columns.
Those readers infer the partition columns as strings; :func:`read_sweeps` reads them as
floats.  Each file's schema metadata (:func:`sweep_metadata`) records the arcmax version, the
grid point, ``g``, the engine's method and its stated accuracy, and no timestamps.
"""

from __future__ import annotations

import json
import os
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from arcmax.study import GridPoint, canonical_number

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd
    import pyarrow as pa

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
    "grid_theta_max_deg",
    "grid_arc_length_max",
)

#: Types of the Hive partition columns, for readers that should not infer them as strings.
PARTITION_TYPES = {"model": "string", "n": "float64", "v0": "float64", "p": "float64"}

#: Units of every column the pipeline writes, for the data card.
UNITS = {
    "theta_rad": "rad",
    "theta_deg": "degrees",
    "arc_length": "m",
    "flight_time": "s",
    "range": "m",
    "max_height": "m",
    "impact_speed": "m/s",
    "impact_angle_deg": "degrees below the horizontal",
    "model": "-",
    "n": "1/s for linear, 1/m for quadratic, m^(1-p) s^(p-2) in general",
    "v0": "m/s",
    "g": "m/s^2",
    "p": "-",
    "beta": "- (n v0^p / g)",
    "theta_max_deg": "degrees",
    "theta_max_uncertainty_deg": "degrees (angles this close to theta_max_deg are not resolved)",
    "arc_length_max": "m",
    "grid_theta_max_deg": "degrees",
    "grid_arc_length_max": "m",
}


def engine_method(model: str) -> tuple[str, float]:
    """The engine's method name and stated relative accuracy for ``model``, read at run time."""
    from arcmax.engine import METHODS

    name, accuracy = METHODS[model]
    return str(name), float(accuracy)


def sweep_metadata(point: GridPoint, g: float) -> dict[str, str]:
    """Schema metadata of a sweep file: version, grid point, g, method, accuracy; no times."""
    from arcmax import __version__

    method, accuracy = engine_method(point.model)
    return {
        "arcmax.version": __version__,
        "arcmax.model": point.model,
        "arcmax.n": canonical_number(point.n),
        "arcmax.v0": canonical_number(point.v0),
        "arcmax.p": canonical_number(point.p),
        "arcmax.g": canonical_number(g),
        "arcmax.beta": repr(point.beta(g)),
        "arcmax.method": method,
        "arcmax.stated_relative_accuracy": repr(accuracy),
    }


#: Fewest angles per joblib task when a sweep job has several threads.
MIN_ANGLES_PER_TASK = 64


def sweep_table(
    point: GridPoint, g: float, angles_deg: Sequence[float], n_jobs: int = 1
) -> pa.Table:
    """Sweep one grid point over ``angles_deg`` and return it as a :class:`pyarrow.Table`.

    The table has :data:`arcmax.SWEEP_COLUMNS` (no partition columns: the path holds them)
    and the metadata of :func:`sweep_metadata`.  With ``n_jobs > 1`` (the job's ``threads``)
    the angles are split into chunks of at least :data:`MIN_ANGLES_PER_TASK` swept in
    parallel by joblib threads; every angle is computed independently, so the table is the
    same to the bit.
    """
    import numpy as np
    import pyarrow as pa

    from arcmax.api import SWEEP_COLUMNS, sweep_arrays

    degrees = np.asarray(angles_deg, dtype=np.float64)
    kwargs = point.engine_kwargs(g)
    tasks = min(int(n_jobs), degrees.size // MIN_ANGLES_PER_TASK)
    if tasks > 1:
        from joblib import Parallel, delayed

        chunks = np.array_split(np.radians(degrees), tasks)
        parts = Parallel(n_jobs=tasks, prefer="threads")(
            delayed(sweep_arrays)(theta_rad=chunk, **kwargs) for chunk in chunks
        )
        frame = {name: np.concatenate([part[name] for part in parts]) for name in SWEEP_COLUMNS}
    else:
        frame = sweep_arrays(theta_rad=np.radians(degrees), **kwargs)
    frame["theta_deg"] = degrees  # exactly the configured angles, not degrees(radians(x))
    # Arrays from raw buffers: pa.array() on NumPy input would import pandas (~0.5 s a job).
    columns = {
        name: pa.Array.from_buffers(
            pa.float64(),
            len(frame[name]),
            [None, pa.py_buffer(np.ascontiguousarray(frame[name], dtype=np.float64))],
        )
        for name in SWEEP_COLUMNS
    }
    table = pa.table(columns)
    meta = {k.encode(): v.encode() for k, v in sweep_metadata(point, g).items()}
    return table.replace_schema_metadata(meta)


def optimum_record(point: GridPoint, g: float) -> dict[str, Any]:
    """The engine's refined optimum for a grid point, with the method and version."""
    from arcmax import __version__
    from arcmax.api import optimum

    record = dict(optimum(**point.engine_kwargs(g)))
    method, accuracy = engine_method(point.model)
    record.update(
        {
            "p": point.p,
            "arcmax_version": __version__,
            "method": method,
            "stated_relative_accuracy": accuracy,
        }
    )
    return record


def write_sweep(
    point: GridPoint,
    g: float,
    angles_deg: Sequence[float],
    sweep_path: str | os.PathLike[str],
    optimum_path: str | os.PathLike[str],
    n_jobs: int = 1,
) -> None:
    """Compute and write one grid point's sweep (Parquet) and refined optimum (JSON)."""
    from arcmax.io import write_json, write_parquet

    write_parquet(sweep_table(point, g, angles_deg, n_jobs), sweep_path)
    write_json(optimum_record(point, g), optimum_path)


def read_sweep(path: str | os.PathLike[str]) -> tuple[pd.DataFrame, dict[str, str]]:
    """One sweep file as a DataFrame, and its ``arcmax.*`` metadata (prefix dropped)."""
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    meta = {
        k.decode()[len("arcmax.") :]: v.decode()
        for k, v in (table.schema.metadata or {}).items()
        if k.startswith(b"arcmax.")
    }
    return table.to_pandas(), meta


def read_optimum(path: str | os.PathLike[str]) -> dict[str, Any]:
    """A refined optimum written by :func:`write_sweep`."""
    return json.loads(Path(path).read_text())


def read_points(
    points: Sequence[Mapping[str, Any]],
    sweep_paths: Sequence[str | os.PathLike[str]],
    optimum_paths: Sequence[str | os.PathLike[str]],
) -> tuple[list[GridPoint], list[pd.DataFrame], list[dict[str, Any]]]:
    """The grid points of a study-wide job with their sweeps and refined optima, in order.

    ``points`` are the rule's point parameters (model, n, v0, p), aligned with the paths.
    """
    from arcmax.study import make_point

    return (
        [make_point(**pt) for pt in points],
        [read_sweep(path)[0] for path in sweep_paths],
        [read_optimum(path) for path in optimum_paths],
    )


def partitioning() -> Any:
    """The Hive partitioning of a sweeps folder, with float partition columns."""
    import pyarrow as pa
    import pyarrow.dataset as ds

    fields = [
        (name, pa.string() if t == "string" else pa.float64())
        for name, t in PARTITION_TYPES.items()
    ]
    return ds.partitioning(pa.schema(fields), flavor="hive")


def read_sweeps(folder: str | os.PathLike[str]) -> pd.DataFrame:
    """All sweep files of a study as one DataFrame, ``n``, ``v0`` and ``p`` as floats.

    Rows are sorted by model, n, v0, p and launch angle.
    """
    import pandas as pd

    frame = pd.read_parquet(folder, partitioning=partitioning())
    frame["model"] = frame["model"].astype(str)
    return frame.sort_values(["model", "n", "v0", "p", "theta_rad"], ignore_index=True)


def maxima_table(
    points: Sequence[GridPoint],
    g: float,
    sweeps: Sequence[pd.DataFrame],
    optima: Sequence[Mapping[str, Any]],
    degrees: Sequence[int],
) -> pd.DataFrame:
    """One row per grid point: refined optimum, grid maximum (the paper's method), fit maxima.

    The fit maxima come from :func:`arcmax.fit.fit_polynomial`, the function behind
    ``fits.parquet``, so the two agree to the bit; computing them here rather than reading
    ``fits.parquet`` lets the maxima job run alongside the fit job.

    Parameters
    ----------
    points : sequence of GridPoint
        The grid, in output order.
    g : float
        Gravity, m/s^2.
    sweeps, optima : sequences
        Each point's sweep table and refined optimum, in the order of ``points``.
    degrees : sequence of int
        The fitted degrees, for the ``fit_d<d>_theta_max_deg`` columns.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`MAXIMA_COLUMNS` then ``fit_d<d>_theta_max_deg`` for each degree.
    """
    import pandas as pd

    from arcmax.fit import fit_polynomial

    rows = []
    for point, frame, best in zip(points, sweeps, optima, strict=True):
        k = int(frame["arc_length"].to_numpy().argmax())
        row: dict[str, Any] = {
            "model": point.model,
            "n": point.n,
            "v0": point.v0,
            "g": g,
            "p": point.p,
            "beta": point.beta(g),
            "theta_max_deg": float(best["theta_max_deg"]),
            "theta_max_uncertainty_deg": float(best["theta_max_uncertainty_deg"]),
            "arc_length_max": float(best["arc_length_max"]),
            "flight_time": float(best["flight_time"]),
            "range": float(best["range"]),
            "max_height": float(best["max_height"]),
            "grid_theta_max_deg": float(frame["theta_deg"].iloc[k]),
            "grid_arc_length_max": float(frame["arc_length"].iloc[k]),
        }
        for degree in degrees:
            fit = fit_polynomial(frame["theta_rad"], frame["arc_length"], degree)
            row[f"fit_d{degree}_theta_max_deg"] = fit.theta_max_deg
        rows.append(row)
    columns = [*MAXIMA_COLUMNS, *(f"fit_d{d}_theta_max_deg" for d in degrees)]
    table = pd.DataFrame(rows, columns=columns)
    for problem in check_maxima(table):
        warnings.warn(problem, RuntimeWarning, stacklevel=2)
    return table


#: Relative margin by which a swept arc length may exceed the refined maximum (the engine's
#: stated accuracy is far tighter; this only catches a refined optimum that is not a maximum).
_GRID_BEATS_REFINED_RTOL = 1e-9


def check_maxima(maxima: pd.DataFrame) -> list[str]:
    """Rows where a swept angle has a longer arc than the refined optimum: a wrong optimum."""
    problems = []
    for row in maxima.itertuples():
        if row.grid_arc_length_max > row.arc_length_max * (1 + _GRID_BEATS_REFINED_RTOL):
            problems.append(
                f"{row.model} n={row.n!r} v0={row.v0!r} p={row.p!r}: the swept angle "
                f"{row.grid_theta_max_deg!r} deg has arc length {row.grid_arc_length_max!r}, "
                f"longer than the refined optimum's {row.arc_length_max!r} at "
                f"{row.theta_max_deg!r} deg"
            )
    return problems


_SWEEP_DOCS = {
    "theta_rad": "launch angle",
    "theta_deg": "launch angle (exactly the configured grid value)",
    "arc_length": "length of the path from launch back to launch height",
    "flight_time": "time of flight back to launch height",
    "range": "horizontal distance at landing",
    "max_height": "apex height",
    "impact_speed": "speed at landing",
    "impact_angle_deg": "angle of the velocity at landing, below the horizontal",
}
_MAXIMA_DOCS = {
    "model": "drag model: vacuum, linear, quadratic or power",
    "n": "drag strength in F/m = -n |v|^(p-1) v (0 for vacuum)",
    "v0": "launch speed",
    "g": "gravitational acceleration",
    "p": "velocity exponent of the drag (0 vacuum, 1 linear, 2 quadratic)",
    "beta": "drag number n v0^p / g; theta* depends on beta alone",
    "theta_max_deg": "the engine's refined maximising angle (root of dL/dtheta)",
    "arc_length_max": "arc length at theta_max_deg",
    "flight_time": "time of flight at theta_max_deg",
    "range": "range at theta_max_deg",
    "max_height": "apex height at theta_max_deg",
    "grid_theta_max_deg": "the swept angle with the largest arc length (the paper's method)",
    "grid_arc_length_max": "arc length at grid_theta_max_deg",
}


def data_card(config: Mapping[str, Any], software: Mapping[str, str]) -> str:
    """The ``README.md`` of a study archive: contents, columns with units, how to read them.

    Parameters
    ----------
    config : mapping
        The resolved config (:func:`arcmax.study.resolved_config`).
    software : mapping
        Package versions (:func:`arcmax.archive.software_versions`).
    """
    from arcmax.params import MODELS

    name = config["study"]
    points = config["resolved"]["points"]
    models = [m for m in MODELS if any(pt["model"] == m for pt in points)]
    angles = config["resolved"]["angles_deg"]
    fit_degrees = list(config["fit"]["degrees"])
    degrees = ", ".join(map(str, fit_degrees))
    g = float(config["g"])

    def rows(docs: Mapping[str, str]) -> str:
        return "\n".join(
            f"| `{col}` | {UNITS.get(col, '-')} | {text} |" for col, text in docs.items()
        )

    fit_cols = "\n".join(
        f"| `fit_d{d}_theta_max_deg` | degrees | maximising angle of the degree-{d} fit |"
        for d in fit_degrees
    )
    versions = "\n".join(f"- {k}: {v}" for k, v in software.items())
    return f"""# arcmax study `{name}`

Launch angles that maximise the arc length of a projectile, in vacuum and in media with drag
`F/m = -n |v|^(p-1) v`, computed by arcmax {software.get("arcmax", "")} over a grid of
{len(points)} points (models: {", ".join(models)}; g = {g:g} m/s^2), each swept over
{len(angles)} launch angles from {angles[0]:g} to {angles[-1]:g} degrees.

## Files

- `sweeps/model=<m>/n=<n>/v0=<v0>/p=<p>/sweep.parquet`: one Parquet file per grid point,
  Hive-partitioned.  Every point has all four levels: `p` is 0, 1, 2 for vacuum, linear,
  quadratic, and vacuum has `n = 0`.  The schema metadata (`arcmax.*` keys) records the arcmax
  version, the grid point, `g`, the engine's method and its stated relative accuracy.
- `optima/<same partition>/optimum.json`: the engine's refined optimum of each point.
- `fits/fits.parquet`, `fits/fits.csv`: polynomial fits (degrees {degrees}) of arc length
  against angle in radians, one row per (grid point, degree).
- `maxima.parquet`, `maxima.csv`: one row per grid point.
- `figures/*.png`, `figures/*.pdf`: the paper's Figures 2-9 and theta* against beta.
- `config.yaml`: the resolved config (defaults filled in, grid and angles expanded).
- `software.json`, `uv.lock`: the software that made the results.
- `manifest.json`: SHA-256 and size of every other file.  Check with `arcmax verify
  {name}.tar.gz`.

## Columns of the sweeps (plus the partition columns `model`, `n`, `v0`, `p`)

| column | unit | meaning |
|---|---|---|
{rows(_SWEEP_DOCS)}

## Columns of `maxima`

| column | unit | meaning |
|---|---|---|
{rows(_MAXIMA_DOCS)}
{fit_cols}

## Columns of `fits`

`model, n, v0, g, p, beta` as above; `degree`; `coef_0` ... `coef_k`, the coefficients of
`a + b theta + c theta^2 + ...` (`coef_k` multiplies `theta^k`, theta in rad, arc length in m;
empty above the row's degree); `rms_residual` (m); `r_squared`; `fit_theta_max_deg` and
`fit_arc_length_max` (m), the fit's maximum inside the swept range; `theta_max_deg`, the
refined optimum; `fit_theta_max_error_deg`, fit minus refined (degrees).

## Reading the data

The partition values are text in the paths; the readers below infer them as strings unless
told otherwise.

```python
import pandas as pd
sweeps = pd.read_parquet("sweeps")                 # one table; model, n, v0, p as strings
sweeps = sweeps.astype({{"n": float, "v0": float, "p": float}})
maxima = pd.read_csv("maxima.csv")                 # or pd.read_parquet("maxima.parquet")

import pyarrow.dataset as ds
table = ds.dataset("sweeps", format="parquet", partitioning="hive").to_table()

import arcmax.datasets                             # typed partition columns
sweeps = arcmax.datasets.read_sweeps("sweeps")
```

```sql
-- DuckDB
SELECT model, CAST(n AS DOUBLE) AS n, CAST(v0 AS DOUBLE) AS v0, CAST(p AS DOUBLE) AS p,
       max(arc_length) AS arc_length_max
FROM read_parquet('sweeps/**/*.parquet', hive_partitioning = true)
GROUP BY ALL ORDER BY ALL;
```

## Restoring into a clone without recomputing

From the repository root: `tar -xzf {name}.tar.gz -C results/` puts these files back in
`results/{name}/` (all with one fixed modification time), then
`uv run snakemake --cores 2 --touch` marks them up to date; a later `uv run snakemake --cores 2`
has nothing to do.

## Software

{versions}
"""
