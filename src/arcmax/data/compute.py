"""Computing a shard: the sweep of its points over the angles and their refined optima.

The one place that calls the engine (:func:`_flights`) and the optimiser (:func:`_optima`) for
the pipeline; :func:`compute_shard` assembles their arrays into the shard's two Arrow tables
(columns :data:`arcmax.data.columns.SWEEP_SHARD_COLUMNS` and ``OPTIMA_SHARD_COLUMNS``, schema
metadata :func:`arcmax.data.shards.shard_metadata`) and :func:`write_shard` writes them.
Imports neither pandas nor matplotlib: the sweep job stays lean.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING

from arcmax.data.columns import OPTIMA_SHARD_COLUMNS, PARAMETER_COLUMNS, SWEEP_SHARD_COLUMNS
from arcmax.data.shards import POINTS_PER_ROW_GROUP, shard_metadata, write_shard_table
from arcmax.study import OPTIMUM_OBJECTIVES, GridPoint, point_key

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np
    import pyarrow as pa

#: Most (point, angle) pairs per engine call: bounds the memory of one call (the engine holds
#: O(pairs x panel order) floats).
PAIRS_PER_CALL = 65_536


def _flights(
    model: str, points: Sequence[GridPoint], g: float, theta: np.ndarray
) -> dict[str, np.ndarray]:
    """The flight quantities of every (point, angle) pair of one model, SI units.

    The one place that calls the engine for sweeps: all pairs go to
    :func:`arcmax.engine.dimensionless_flights` at once (in calls of at most
    :data:`PAIRS_PER_CALL`), in units ``v0 = g = 1``, then are scaled by ``v0^2/g`` (lengths),
    ``v0/g`` (times) and ``v0`` (speeds).  Each pair carries its point's exponent ``p``.
    Returns arrays of shape ``(points, angles)``.
    """
    import numpy as np

    from arcmax.core.flight import Flight
    from arcmax.engine import dimensionless_flights
    from arcmax.params import make_medium

    media = [make_medium(**pt.engine_kwargs(g)) for pt in points]
    size, nang = len(media), theta.size
    beta = np.repeat(np.array([m.beta for m in media]), nang)
    p = np.repeat(np.array([m.p for m in media]), nang)
    angles = np.tile(theta, size)
    flight = Flight.empty(beta.size)
    for start in range(0, beta.size, PAIRS_PER_CALL):
        part = slice(start, start + PAIRS_PER_CALL)
        flight.put(part, dimensionless_flights(model, p[part], beta[part], angles[part]))
    length = np.array([m.length_scale for m in media])[:, None]
    time = np.array([m.time_scale for m in media])[:, None]
    speed = np.array([m.v0 for m in media])[:, None]

    def grid(values: np.ndarray) -> np.ndarray:
        return values.reshape(size, nang)

    return {
        "arc_length": grid(flight.arc_length) * length,
        "flight_time": grid(flight.flight_time) * time,
        "range": grid(flight.range) * length,
        "max_height": grid(flight.max_height) * length,
        "impact_speed": grid(flight.impact_speed) * speed,
        "impact_angle_deg": np.degrees(grid(flight.impact_angle)),
    }


def _optima(
    model: str,
    points: Sequence[GridPoint],
    g: float,
    theta: np.ndarray,
    sweep: Mapping[str, np.ndarray],
) -> dict[str, np.ndarray]:
    """The refined optima of points of one model: the one place that calls the optimiser.

    :func:`arcmax.api.optima` for each objective of :data:`OPTIMUM_OBJECTIVES`, bracketed on
    the shard's own sweep (``theta`` in radians; ``sweep`` as :func:`_flights` returns it).
    Columns :data:`OPTIMA_SHARD_COLUMNS` without the parameters.
    """
    import numpy as np

    from arcmax.api import optima

    kwargs = {
        "n": np.array([pt.n for pt in points]),
        "v0": np.array([pt.v0 for pt in points]),
        "g": g,
        "p": np.array([pt.p for pt in points]) if model == "power" else None,
        "theta_rad": theta,
    }
    best = optima(model, objective="arc_length", values=sweep["arc_length"], **kwargs)
    names = [c for c in OPTIMA_SHARD_COLUMNS if c not in PARAMETER_COLUMNS]
    out = {name: np.asarray(best[name], dtype=np.float64) for name in names if name in best}
    if "range" in OPTIMUM_OBJECTIVES:
        far = optima(model, objective="range", values=sweep["range"], **kwargs)
        out["range_theta_max_deg"] = np.asarray(far["theta_max_deg"], dtype=np.float64)
        out["range_theta_max_uncertainty_deg"] = np.asarray(
            far["theta_max_uncertainty_deg"], dtype=np.float64
        )
        out["range_max"] = np.asarray(far["range"], dtype=np.float64)
    return out


def _arrow_table(columns: Mapping[str, np.ndarray], metadata: Mapping[str, str]) -> pa.Table:
    """A table of float64 columns from NumPy buffers (no pandas import), with metadata: the
    schema's ``metadata``, and each column's unit and description from the column table."""
    import numpy as np
    import pyarrow as pa

    from arcmax.data.columns import field_metadata
    from arcmax.io import with_field_metadata

    arrays = {
        name: pa.Array.from_buffers(
            pa.float64(),
            len(values),
            [None, pa.py_buffer(np.ascontiguousarray(values, dtype=np.float64))],
        )
        for name, values in columns.items()
    }
    table = with_field_metadata(pa.table(arrays), field_metadata(metadata["arcmax.table"], arrays))
    return table.replace_schema_metadata({k.encode(): v.encode() for k, v in metadata.items()})


def compute_shard(
    model: str,
    shard: str,
    points: Sequence[GridPoint],
    g: float,
    angles_deg: Sequence[float],
    progress: Callable[[int, int], None] | None = None,
    betas: Sequence[float] | None = None,
) -> tuple[pa.Table, pa.Table]:
    """Sweep and optimise a shard's points; return the sweep and optima tables.

    The points (one model per shard, any mix of ``p``) go in blocks of bounded memory to the
    engine (:func:`_flights`, one call per block), then all at once to :func:`_optima` (one
    optimiser call per objective).  Rows are in the order of ``points`` (sorted by n, v0, p),
    then angle.  ``progress(done, total)`` is called after each sweep block but the last
    (points swept) and once the optima are done.  ``betas``, one per point, is the ``beta``
    column where the grid was given in beta (the configured values, of which each point's
    ``n`` was derived and rounded); without it the column is ``n v0^p / g``.
    """
    import numpy as np

    points = list(points)
    if any(pt.model != model for pt in points):
        raise ValueError(f"shard {model}/{shard}: every point must have model {model!r}")
    degrees = np.asarray(angles_deg, dtype=np.float64)
    radians = np.radians(degrees)
    count, nang = len(points), degrees.size
    n = np.array([pt.n for pt in points])
    v0 = np.array([pt.v0 for pt in points])
    p = np.array([pt.p for pt in points])
    if betas is None:
        beta = np.array([pt.beta(g) for pt in points])
    elif len(betas) == count:
        beta = np.array(betas, dtype=np.float64)
    else:
        raise ValueError(f"shard {model}/{shard}: {len(betas)} betas for {count} points")
    sweep = {name: np.empty(count * nang) for name in SWEEP_SHARD_COLUMNS}
    best = {name: np.empty(count) for name in OPTIMA_SHARD_COLUMNS}
    for name, values in (("n", n), ("v0", v0), ("p", p), ("beta", beta)):
        sweep[name] = np.repeat(values, nang)
        best[name] = values
    sweep["g"] = np.full(count * nang, g)
    best["g"] = np.full(count, g)
    sweep["theta_rad"] = np.tile(radians, count)
    sweep["theta_deg"] = np.tile(degrees, count)  # exactly the configured angles
    done = 0
    chunk = max(1, PAIRS_PER_CALL // max(1, nang))  # points per block: bounded memory
    for start in range(0, count, chunk):
        idx = np.arange(start, min(start + chunk, count))
        block = [points[i] for i in idx]
        flights = _flights(model, block, g, radians)
        rows = (idx[:, None] * nang + np.arange(nang)).reshape(-1)
        for name, values in flights.items():
            sweep[name][rows] = values.reshape(-1)
        done += idx.size
        if progress is not None and done < count:
            progress(done, count)
    grids = {name: sweep[name].reshape(count, nang) for name in ("arc_length", "range")}
    best.update(_optima(model, points, g, radians, grids))
    if progress is not None:
        progress(count, count)
    sweep_meta = shard_metadata("sweeps", model, shard, points, g, angles_deg)
    optima_meta = shard_metadata("optima", model, shard, points, g, angles_deg)
    return _arrow_table(sweep, sweep_meta), _arrow_table(best, optima_meta)


def write_shard(
    model: str,
    shard: str,
    points: Sequence[GridPoint],
    g: float,
    angles_deg: Sequence[float],
    sweep_path: str | os.PathLike[str],
    optima_path: str | os.PathLike[str],
    progress: Callable[[int, int], None] | None = None,
    betas: Sequence[float] | None = None,
) -> None:
    """Compute and write one shard's sweep and optima files (``betas``: :func:`compute_shard`)."""
    sweep, optima = compute_shard(model, shard, points, g, angles_deg, progress, betas)
    write_shard_table(sweep, sweep_path, POINTS_PER_ROW_GROUP * len(angles_deg))
    write_shard_table(optima, optima_path, max(1, len(points)))


def write_kept_sweep(
    full_path: str | os.PathLike[str],
    kept_path: str | os.PathLike[str],
    kept: Sequence[GridPoint],
    g: float,
    angles_deg: Sequence[float],
) -> None:
    """Write the rows of the ``kept`` points of a full sweep shard as a shard of their own.

    The full shard holds its points' rows point after point, in the order of its
    ``arcmax.points`` metadata, ``len(angles_deg)`` rows each; the kept file holds the
    rows of ``kept`` (a subset, in that order) with the metadata of a shard of those points
    (:func:`arcmax.data.shards.shard_metadata`), so every reader, and the checks of
    ``arcmax verify``, take it as a shard like any other.
    """
    import json

    import numpy as np
    import pyarrow.parquet as pq

    table = pq.read_table(full_path)
    meta = {k.decode(): v.decode() for k, v in (table.schema.metadata or {}).items()}
    keys = json.loads(meta["arcmax.points"])
    position = {key: i for i, key in enumerate(keys)}
    wanted = [position[point_key(pt)] for pt in kept]
    count = len(angles_deg)
    rows = (np.asarray(wanted)[:, None] * count + np.arange(count)).ravel()
    model, shard = meta["arcmax.model"], meta["arcmax.shard"]
    out = table.take(rows).replace_schema_metadata(
        {**meta, **shard_metadata("sweeps", model, shard, kept, g, angles_deg)}
    )
    write_shard_table(out, kept_path, POINTS_PER_ROW_GROUP * count)
