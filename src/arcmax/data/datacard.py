"""The data card: the ``README.md`` of a study archive, its columns read from the column table."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from arcmax.data.columns import (
    OPTIMA_SHARD_COLUMNS,
    PARAMETER_COLUMNS,
    SWEEP_COLUMNS,
    column,
    fit_columns,
    maxima_columns,
)


def data_card(config: Mapping[str, Any], software: Mapping[str, str]) -> str:
    """The ``README.md`` of a study archive: contents, columns with units, how to read them.

    Parameters
    ----------
    config : mapping
        The resolved config (:func:`arcmax.study.resolved_config`).
    software : mapping
        Package versions (:func:`arcmax.data.archive.software_versions`).
    """
    from arcmax.params import MODELS

    name = config["study"]
    points = config["resolved"]["points"]
    models = [m for m in MODELS if any(pt["model"] == m for pt in points)]
    angles = config["resolved"]["angles_deg"]
    fit_degrees = list(config["fit"]["degrees"])
    degrees = ", ".join(map(str, fit_degrees))
    g = float(config["g"])

    def rows(table: str, names: Sequence[str], skip: Sequence[str] = ()) -> str:
        """The card's table of ``names`` (but ``skip``), from the column table."""
        lines = ["| column | unit | meaning |", "|---|---|---|"]
        for name in names:
            entry = column(name)
            if entry is None:
                raise KeyError(f"column {name!r} is not in arcmax.data.columns")
            if name not in skip:
                lines.append(f"| `{name}` | {entry.unit} | {entry.meaning(table)} |")
        return "\n".join(lines)

    parameters = ("model", *PARAMETER_COLUMNS)
    sweep_rows = rows("sweeps", SWEEP_COLUMNS)
    optima_rows = rows("optima", OPTIMA_SHARD_COLUMNS, skip=parameters)
    maxima_rows = rows("maxima", maxima_columns(fit_degrees))
    fit_rows = rows("fits", fit_columns(fit_degrees), skip=parameters)
    versions = "\n".join(f"- {k}: {v}" for k, v in software.items())
    header = f"""# arcmax study `{name}`

Launch angles that maximise the arc length of a projectile, in vacuum and in media with drag
`F/m = -n |v|^(p-1) v`, computed by arcmax {software.get("arcmax", "")} over a grid of
{len(points)} points (models: {", ".join(models)}; g = {g:g} m/s^2), each swept over
{len(angles)} launch angles from {angles[0]:g} to {angles[-1]:g} degrees.

"""
    columns = f"""\
## Columns of the sweeps (the partition column `model`, then `n, v0, p, g, beta` as in `maxima`)

{sweep_rows}

## Columns of the optima (`model`, then `n, v0, p, g, beta` as in `maxima`)

{optima_rows}

## Columns of `maxima`

{maxima_rows}

## Columns of `fits` (`model, n, v0, g, p, beta` as in `maxima`)

One row per (grid point, degree); `coef_k` is empty above the row's degree.

{fit_rows}

"""
    files = _files(name, degrees, int(config.get("keep_sweeps", 1)))
    return header + files + columns + _reading(name, versions)


def _kept_note(every: int) -> str:
    """What the sweeps hold for ``keep_sweeps = every`` (nothing to say for 1)."""
    if every == 1:
        return ""
    which = (
        "no point"
        if every == 0
        else f"one grid point in {every} (positions 0, {every}, {2 * every}, ... of `maxima`)"
    )
    return (
        f"The study kept the sweeps of {which} (config key `keep_sweeps`); the optima, fits "
        "and maxima are of every point.\n\n"
    )


def _files(name: str, degrees: str, every: int = 1) -> str:
    """The card's list of the archive's files (``every``: the study's ``keep_sweeps``)."""
    kept_note = _kept_note(every)
    return f"""## Files

{kept_note}- `sweeps/model=<m>/shard-<k>.parquet`: the sweeps, one row per (grid point, angle), in
  shard files Hive-partitioned by model; each model's points are hashed into a power of two
  of shards.  Rows are sorted by (n, v0, p, theta); `n`, `v0`, `p`, `g` and `beta` are float
  columns (vacuum has `n = 0`, `p = 0`).  The schema metadata (`arcmax.*` keys) records the
  arcmax version, the model, the shard's points, `g`, the angle grid, the engine's method
  and its stated relative accuracy.
- `optima/model=<m>/shard-<k>.parquet`: the engine's refined optimum of each point, one row
  per point, same shards.
- `fits/fits.parquet`, `fits/fits.csv`: polynomial fits (degrees {degrees}) of arc length
  against angle in radians, one row per (grid point, degree).
- `maxima.parquet`, `maxima.csv`: one row per grid point; `maxima.html`, the same table
  with units, for the report.
- `figures/*.png`, `figures/*.pdf`: the paper's Figures 2-9, theta* against beta (Fig. 10),
  the theta*(p, log beta) map (Fig. 11, in a study with at least 3 exponents and 3 drag
  numbers) and the arc-length optimum beside the range optimum (Fig. 12).
- `findings/`: the Findings (`findings.md`, `findings.rst`), their tables (CSV) and figures
  (PNG): weak-drag law, strong-drag asymptotics, range beside arc length, fit convergence,
  the theta*(p, beta) formula.
- `config.yaml`: the resolved config (defaults filled in, grid and angles expanded).
- `software.json`: the versions of the software that made the results.
- `source/`: what made them: the workflow (root `Snakefile`, `workflow/`), its configs and
  profile, the arcmax package (`src/arcmax/`, `pyproject.toml`), `uv.lock`, which pins every
  package, and the grid sheet when the config names one inside the project.
  `cd source && uv run snakemake --cores 2 --configfile ../config.yaml` runs the study
  again into `source/results/`, to the same bytes (the resolved points and angles in
  `config.yaml` are checked against what the config resolves to).
- `ro-crate-metadata.json`: the RO-Crate (Workflow Run Crate 0.5) describing every file, the
  workflow, the run and its parameters.
- `manifest.json`: SHA-256 and size of every other file.  Check with `arcmax verify
  {name}.tar.gz`.

"""


def _reading(name: str, versions: str) -> str:
    """How to read the data and restore them, and the software's versions."""
    return f"""## Reading the data

Every reader gets one table with `model` (from the folder) and float columns.

```python
import pandas as pd
sweeps = pd.read_parquet("sweeps")                 # the whole study, typed columns
linear = pd.read_parquet("sweeps", filters=[("model", "==", "linear"), ("n", "<", 1.0)])
maxima = pd.read_csv("maxima.csv")                 # or pd.read_parquet("maxima.parquet")

import pyarrow.dataset as ds
table = ds.dataset("sweeps", format="parquet", partitioning="hive").to_table(
    filter=ds.field("v0") == 1.0)
```

```sql
-- DuckDB
SELECT model, n, v0, p, max(arc_length) AS arc_length_max
FROM read_parquet('sweeps/*/*.parquet', hive_partitioning = true)
WHERE n BETWEEN 0.1 AND 10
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
