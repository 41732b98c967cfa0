"""The study's datasets: shard files of sweeps and optima, the maxima table, reading them back.

Layout (under ``results/<study>/``)::

    sweeps/model=<m>/shard-<k>.parquet   one row per (point, angle), sorted by (n, v0, p, theta)
    optima/model=<m>/shard-<k>.parquet   one row per point, same points as the sweep shard

Each model's points are hashed into shards (:func:`arcmax.study.shard_points`), so a study of
10 or 10^5 points is a handful to a few hundred files.  The folders are Hive-partitioned by
``model`` only; every other parameter is a float64 column in the file: ``n``, ``v0``, ``p``,
``g`` and ``beta``.  So ``pandas.read_parquet("results/<s>/sweeps")``,
``pyarrow.dataset.dataset(..., partitioning="hive")`` and DuckDB's
``read_parquet('results/<s>/sweeps/*/*.parquet', hive_partitioning = true)`` read a whole
study as one typed table.  Row groups hold :data:`POINTS_PER_ROW_GROUP` points with
statistics, so a filter on ``n`` or ``v0`` skips the others.

Each file's schema metadata (:func:`shard_metadata`, ``arcmax.*`` keys; no timestamps) records
the arcmax version, the table, model, shard, ``g``, the angle grid (count, first, last,
SHA-256), the points (count, SHA-256 and the list), the engine's method and accuracy.  Every
study-wide job reads shards through :func:`read_shard`, which checks that metadata and the
rows against what the shard must hold and raises :class:`ShardError` naming the file.
"""

from __future__ import annotations

import json
import os
import warnings
from collections.abc import Callable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from arcmax.api import SWEEP_COLUMNS
from arcmax.study import (
    OPTIMUM_OBJECTIVES,
    GridPoint,
    angles_digest,
    canonical_number,
    make_point,
    point_key,
    points_digest,
)

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np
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
    *(
        ("range_theta_max_deg", "range_theta_max_uncertainty_deg", "range_max")
        if "range" in OPTIMUM_OBJECTIVES
        else ()
    ),
    "grid_theta_max_deg",
    "grid_arc_length_max",
)

#: Parameter columns of every shard row, before the quantities (all float64; ``model`` is the
#: Hive partition ``model=<m>``).
PARAMETER_COLUMNS = ("n", "v0", "p", "g", "beta")

#: Columns of a sweep shard: the parameters, then :data:`arcmax.api.SWEEP_COLUMNS`.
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
    *(
        ("range_theta_max_deg", "range_theta_max_uncertainty_deg", "range_max")
        if "range" in OPTIMUM_OBJECTIVES
        else ()
    ),
)

#: Points per Parquet row group (x the number of angles rows): small enough that row-group
#: statistics on n and v0 prune a filtered read, large enough that a 10^5-point study's
#: metadata stays small.
POINTS_PER_ROW_GROUP = 16


class ShardError(ValueError):
    """A shard file that does not hold what it should; the message names the file."""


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


def shard_metadata(
    table: str,
    model: str,
    shard: str,
    points: Sequence[GridPoint],
    g: float,
    angles_deg: Sequence[float],
) -> dict[str, str]:
    """Schema metadata of a shard file (``table`` is ``"sweeps"`` or ``"optima"``); no times."""
    from arcmax import __version__

    method, accuracy = engine_method(model)
    return {
        "arcmax.version": __version__,
        "arcmax.table": table,
        "arcmax.model": model,
        "arcmax.shard": shard,
        "arcmax.g": canonical_number(g),
        "arcmax.angles_count": str(len(angles_deg)),
        "arcmax.angles_first": canonical_number(angles_deg[0]),
        "arcmax.angles_last": canonical_number(angles_deg[-1]),
        "arcmax.angles_sha256": angles_digest(angles_deg),
        "arcmax.points_count": str(len(points)),
        "arcmax.points_sha256": points_digest(points),
        "arcmax.points": json.dumps([point_key(pt) for pt in points]),
        "arcmax.objectives": ",".join(OPTIMUM_OBJECTIVES),
        "arcmax.method": method,
        "arcmax.stated_relative_accuracy": repr(accuracy),
    }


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
    """A table of float64 columns from NumPy buffers (no pandas import), with metadata."""
    import numpy as np
    import pyarrow as pa

    arrays = {
        name: pa.Array.from_buffers(
            pa.float64(),
            len(values),
            [None, pa.py_buffer(np.ascontiguousarray(values, dtype=np.float64))],
        )
        for name, values in columns.items()
    }
    table = pa.table(arrays)
    return table.replace_schema_metadata({k.encode(): v.encode() for k, v in metadata.items()})


def compute_shard(
    model: str,
    shard: str,
    points: Sequence[GridPoint],
    g: float,
    angles_deg: Sequence[float],
    progress: Callable[[int, int], None] | None = None,
) -> tuple[pa.Table, pa.Table]:
    """Sweep and optimise a shard's points; return the sweep and optima tables.

    The points (one model per shard, any mix of ``p``) go in blocks of bounded memory to the
    engine (:func:`_flights`, one call per block), then all at once to :func:`_optima` (one
    optimiser call per objective).  Rows are in the order of ``points`` (sorted by n, v0, p),
    then angle.  ``progress(done, total)`` is called after each sweep block but the last
    (points swept) and once the optima are done.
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
    beta = np.array([pt.beta(g) for pt in points])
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


def write_shard_table(table: pa.Table, path: str | os.PathLike[str], rows_per_group: int) -> Path:
    """Write a shard table atomically: zstd, statistics, row groups of ``rows_per_group``."""
    import pyarrow.parquet as pq

    from arcmax.io import atomic_output

    with atomic_output(path) as tmp:
        pq.write_table(
            table,
            tmp,
            compression="zstd",
            row_group_size=max(1, rows_per_group),
            write_statistics=True,
        )
    return Path(path)


def write_shard(
    model: str,
    shard: str,
    points: Sequence[GridPoint],
    g: float,
    angles_deg: Sequence[float],
    sweep_path: str | os.PathLike[str],
    optima_path: str | os.PathLike[str],
    progress: Callable[[int, int], None] | None = None,
) -> None:
    """Compute and write one shard's sweep and optima files."""
    sweep, optima = compute_shard(model, shard, points, g, angles_deg, progress)
    write_shard_table(sweep, sweep_path, POINTS_PER_ROW_GROUP * len(angles_deg))
    write_shard_table(optima, optima_path, max(1, len(points)))


def shard_meta(path: str | os.PathLike[str]) -> dict[str, str]:
    """The ``arcmax.*`` schema metadata of a shard file (prefix dropped), from its footer."""
    import pyarrow.parquet as pq

    try:
        schema = pq.read_schema(path)
    except (OSError, ValueError) as err:
        raise ShardError(f"{path}: not a readable Parquet shard ({err})") from None
    return {
        k.decode()[len("arcmax.") :]: v.decode()
        for k, v in (schema.metadata or {}).items()
        if k.startswith(b"arcmax.")
    }


def check_shard_meta(
    path: str | os.PathLike[str],
    meta: Mapping[str, str],
    *,
    table: str,
    expected: Mapping[str, Any],
    g: float,
    angles_sha256: str,
) -> None:
    """Raise :class:`ShardError` naming ``path`` if its metadata is not what it must be.

    ``expected`` is the shard's entry of :meth:`arcmax.study.Study.expected_shards`
    (model, shard, points, points_sha256); the arcmax version must be this one.
    """
    from arcmax import __version__

    want = {
        "table": table,
        "model": str(expected["model"]),
        "shard": str(expected["shard"]),
        "g": canonical_number(g),
        "angles_sha256": angles_sha256,
        "points_count": str(expected["points"]),
        "points_sha256": str(expected["points_sha256"]),
        "version": __version__,
    }
    wrong = [
        f"arcmax.{key} = {meta.get(key)!r}, expected {value!r}"
        for key, value in want.items()
        if meta.get(key) != value
    ]
    if wrong:
        raise ShardError(
            f"{path}: does not hold what this study needs there ({'; '.join(wrong)}). It is "
            "stale, restored from another config or copied from another shard: delete it, or "
            "rerun its job (snakemake -R sweep_shard), then run again"
        )


def read_shard(
    sweep_path: str | os.PathLike[str],
    optima_path: str | os.PathLike[str],
    *,
    expected: Mapping[str, Any],
    g: float,
    angles_deg: Sequence[float],
    angles_sha256: str | None = None,
) -> tuple[list[GridPoint], dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Read and check one shard: its points, sweep columns as (points, angles) arrays, optima.

    Checks both files' metadata (:func:`check_shard_meta`) and their rows: every row's n, v0,
    p and g are its point's, every point's angles are ``angles_deg``.  Raises
    :class:`ShardError` naming the file on any mismatch.
    """
    import numpy as np
    import pyarrow.parquet as pq

    digest = angles_sha256 or angles_digest(angles_deg)
    checks = {"expected": expected, "g": g, "angles_sha256": digest}
    meta = shard_meta(sweep_path)
    check_shard_meta(sweep_path, meta, table="sweeps", **checks)
    check_shard_meta(optima_path, shard_meta(optima_path), table="optima", **checks)
    model = str(expected["model"])
    keys = json.loads(meta["points"])
    points = []
    for key in keys:
        m, n, v0, p = key.split("/")
        points.append(make_point(m, float(n), float(v0), float(p)))
    count, nang = len(points), len(angles_deg)
    sweep_table = pq.read_table(sweep_path)
    optima_table = pq.read_table(optima_path)
    if sweep_table.num_rows != count * nang or optima_table.num_rows != count:
        raise ShardError(
            f"{sweep_path}: {sweep_table.num_rows} sweep rows and {optima_table.num_rows} optima"
            f" rows; expected {count} points x {nang} angles"
        )
    sweep = {
        name: sweep_table.column(name).to_numpy().reshape(count, nang)
        for name in sweep_table.column_names
    }
    best = {name: optima_table.column(name).to_numpy() for name in optima_table.column_names}
    want = {
        "n": np.array([pt.n for pt in points]),
        "v0": np.array([pt.v0 for pt in points]),
        "p": np.array([pt.p for pt in points]),
        "g": np.full(count, g),
    }
    for name, values in want.items():
        if not (np.array_equal(sweep[name], np.repeat(values[:, None], nang, axis=1))):
            raise ShardError(f"{sweep_path}: column {name} does not match the file's points")
        if not np.array_equal(best[name], values):
            raise ShardError(f"{optima_path}: column {name} does not match the file's points")
    if not np.array_equal(
        sweep["theta_deg"], np.broadcast_to(np.asarray(angles_deg), (count, nang))
    ):
        raise ShardError(f"{sweep_path}: column theta_deg is not the study's angle grid")
    if any(pt.model != model for pt in points):
        raise ShardError(f"{sweep_path}: holds points of another model than {model!r}")
    return points, sweep, best


def iter_shards(
    sweep_paths: Sequence[str],
    optima_paths: Sequence[str],
    expected: Mapping[str, Mapping[str, Any]],
    g: float,
    angles_deg: Sequence[float],
) -> Iterator[tuple[list[GridPoint], dict[str, np.ndarray], dict[str, np.ndarray]]]:
    """:func:`read_shard` over a study's shards, one at a time (bounded memory).

    ``expected`` maps each sweep path to its entry of
    :meth:`arcmax.study.Study.expected_shards`; every path must be there.
    """
    digest = angles_digest(angles_deg)
    for sweep_path, optima_path in zip(sweep_paths, optima_paths, strict=True):
        if str(sweep_path) not in expected:
            raise ShardError(f"{sweep_path}: not a shard of this study")
        yield read_shard(
            sweep_path,
            optima_path,
            expected=expected[str(sweep_path)],
            g=g,
            angles_deg=angles_deg,
            angles_sha256=digest,
        )


def sweep_frame(sweep: Mapping[str, np.ndarray], i: int) -> pd.DataFrame:
    """Point ``i`` of a shard read by :func:`read_shard` as a DataFrame of SWEEP_COLUMNS."""
    import pandas as pd

    return pd.DataFrame({name: sweep[name][i] for name in SWEEP_COLUMNS})


def optimum_dict(best: Mapping[str, np.ndarray], i: int) -> dict[str, float]:
    """Point ``i`` of a shard's optima as a dict of floats."""
    return {name: float(values[i]) for name, values in best.items()}


def read_points(
    wanted: Sequence[GridPoint],
    sweep_paths: Sequence[str],
    optima_paths: Sequence[str],
    expected: Mapping[str, Mapping[str, Any]],
    g: float,
    angles_deg: Sequence[float],
) -> tuple[list[pd.DataFrame], list[dict[str, float]]]:
    """The sweeps (DataFrames) and optima (dicts) of ``wanted`` points, from their shards.

    ``sweep_paths`` need only be the shards that hold them; each is read and checked once.
    """
    frames: dict[GridPoint, Any] = {}
    optima: dict[GridPoint, dict[str, float]] = {}
    targets = set(wanted)
    for points, sweep, best in iter_shards(sweep_paths, optima_paths, expected, g, angles_deg):
        for i, pt in enumerate(points):
            if pt in targets:
                frames[pt] = sweep_frame(sweep, i)
                optima[pt] = optimum_dict(best, i)
    missing = [pt.partition for pt in wanted if pt not in frames]
    if missing:
        raise ShardError(f"points not found in the given shards: {', '.join(missing)}")
    return [frames[pt] for pt in wanted], [optima[pt] for pt in wanted]


def read_sweeps(folder: str | os.PathLike[str]) -> pd.DataFrame:
    """All sweep shards of a study as one DataFrame, sorted by model, n, v0, p and angle."""
    import pandas as pd

    frame = pd.read_parquet(folder)
    frame["model"] = frame["model"].astype(str)
    return frame.sort_values(["model", "n", "v0", "p", "theta_rad"], ignore_index=True)


class StudyConsistency:
    """Check that a study's files agree with its config: the archive build and ``verify``.

    Feed it the resolved config (:meth:`set_config`, or ``config.yaml`` through :meth:`add`)
    and each shard file and ``maxima.parquet`` (:meth:`add`, by path relative to the study
    folder, with the file's path or bytes); :meth:`problems` then lists every disagreement,
    one line naming the file: a shard whose ``g``, angle grid, model or arcmax version is not
    the config's, points that no shard or several hold, points of no grid point, maxima rows
    on another ``g``.  Only file footers and five maxima columns are read: bounded memory.
    """

    def __init__(self, config: Mapping[str, Any] | None = None, version: str | None = None):
        self.config: Mapping[str, Any] | None = None
        self.version = version
        self.metas: dict[str, dict[str, str]] = {}
        self.maxima: dict[str, list[Any]] | None = None
        self.read_errors: list[str] = []
        if config is not None:
            self.set_config(config)

    def set_config(self, config: Mapping[str, Any]) -> None:
        """The resolved config (:func:`arcmax.study.resolved_config`)."""
        self.config = config

    @staticmethod
    def wants(name: str) -> bool:
        """Whether :meth:`add` needs the file at ``name`` (relative to the study folder)."""
        return name in ("config.yaml", "maxima.parquet") or (
            name.startswith(("sweeps/", "optima/")) and name.endswith(".parquet")
        )

    def add(self, name: str, source: str | os.PathLike[str] | bytes) -> None:
        """Take in one file: ``name`` relative to the study folder, ``source`` path or bytes."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        data = pa.BufferReader(source) if isinstance(source, bytes) else source
        try:
            if name == "config.yaml":
                import yaml

                raw = source if isinstance(source, bytes) else Path(source).read_bytes()
                loaded = yaml.safe_load(raw)
                if not isinstance(loaded, Mapping):
                    raise ValueError("not a mapping")
                self.set_config(loaded)
            elif name == "maxima.parquet":
                table = pq.read_table(data, columns=["model", "n", "v0", "p", "g"])
                self.maxima = {c: table.column(c).to_pylist() for c in table.column_names}
            else:
                schema = pq.read_schema(data)
                self.metas[name] = {
                    k.decode()[len("arcmax.") :]: v.decode()
                    for k, v in (schema.metadata or {}).items()
                    if k.startswith(b"arcmax.")
                }
        except Exception as err:  # any unreadable file is a reported problem
            self.read_errors.append(f"{name}: unreadable ({type(err).__name__}: {err})")

    def problems(self) -> list[str]:
        """Every disagreement between the files and the config, one line each."""
        out = list(self.read_errors)
        config = self.config
        if config is None:
            if not self.metas and self.maxima is None:
                return out  # no study data: nothing to check against a config
            return [*out, "config.yaml: missing; cannot check the data against the config"]
        try:
            g = canonical_number(float(config["g"]))
            resolved = config["resolved"]
            angles = angles_digest(float(a) for a in resolved["angles_deg"])
            grid = {
                point_key(make_point(pt["model"], pt["n"], pt["v0"], pt["p"]))
                for pt in resolved["points"]
            }
        except (KeyError, TypeError, ValueError) as err:
            return [*out, f"config.yaml: not a resolved arcmax config ({err})"]
        holders: dict[str, dict[str, list[str]]] = {"sweeps": {}, "optima": {}}
        versions = set()
        for name, meta in sorted(self.metas.items()):
            table = name.split("/", 1)[0]
            model = name.split("/")[1].removeprefix("model=") if name.count("/") >= 2 else "?"
            wrong = []
            if meta.get("g") != g:
                wrong.append(f"g = {meta.get('g')} but the config has g = {g}")
            if meta.get("angles_sha256") != angles:
                wrong.append(
                    f"angle grid {meta.get('angles_first')}..{meta.get('angles_last')} "
                    f"({meta.get('angles_count')} angles) is not the config's "
                    f"{resolved['angles_deg'][0]}..{resolved['angles_deg'][-1]} "
                    f"({len(resolved['angles_deg'])} angles)"
                )
            if meta.get("table") != table or meta.get("model") != model:
                wrong.append(f"holds table {meta.get('table')!r} of model {meta.get('model')!r}")
            if self.version is not None and meta.get("version") != self.version:
                wrong.append(f"made by arcmax {meta.get('version')}, not {self.version}")
            versions.add(meta.get("version"))
            try:
                keys = json.loads(meta.get("points", "null"))
                if not isinstance(keys, list):
                    raise TypeError("no point list")
            except (ValueError, TypeError) as err:
                wrong.append(f"no readable point list ({err})")
                keys = []
            for key in keys:
                holders[table].setdefault(str(key), []).append(name)
                if str(key) not in grid:
                    wrong.append(f"holds {key}, which is not a point of the config's grid")
                elif not str(key).startswith(f"{model}/"):
                    wrong.append(f"holds {key} of another model")
            if wrong:
                out.append(f"{name}: " + "; ".join(dict.fromkeys(wrong)))
        if self.version is None and len(versions) > 1:
            out.append(
                f"shards were made by several arcmax versions: {sorted(map(str, versions))}"
            )
        for table, held in holders.items():
            missing = sorted(grid - set(held))
            if missing:
                out.append(
                    f"{table}/: no shard holds {len(missing)} point(s) of the config's grid, "
                    f"e.g. {missing[0]}"
                )
            twice = sorted(k for k, names in held.items() if len(names) > 1)
            if twice:
                out.append(
                    f"{table}/: {twice[0]} is held by several shards: {', '.join(held[twice[0]])}"
                )
        if self.maxima is not None:
            rows = self.maxima
            keys = [
                point_key(make_point(m, n, v0, p))
                for m, n, v0, p in zip(
                    rows["model"], rows["n"], rows["v0"], rows["p"], strict=True
                )
            ]
            if set(keys) != grid or len(keys) != len(grid):
                out.append(
                    f"maxima.parquet: its {len(keys)} rows are not the config's "
                    f"{len(grid)} grid points"
                )
            other_g = sorted({canonical_number(x) for x in rows["g"]} - {g})
            if other_g:
                out.append(f"maxima.parquet: rows with g = {other_g[0]}, the config has g = {g}")
        return out


#: Folders of ``results/<study>/`` that hold exactly the current grid's files after a run.
GRID_FOLDERS = ("sweeps", "optima", "figures")


def remove_stale_outputs(root: str | os.PathLike[str], keep: set[str]) -> list[str]:
    """Delete every file under ``root``'s :data:`GRID_FOLDERS` that is not in ``keep``.

    Called after every successful run (``onsuccess`` in ``workflow/rules/stale.smk``), so the
    folders people read (``pandas.read_parquet("results/<s>/sweeps")``) hold exactly the
    current grid: shards of removed models or re-cut shards, files of the old one-folder-per-
    point layout, figures of removed media, and leftovers of interrupted writes.  Empty folders
    are removed too.  Returns the removed paths, sorted (``root``-prefixed like ``keep``).
    """
    root = Path(root)
    wanted = {os.path.normpath(path) for path in keep}
    removed = []
    for folder in GRID_FOLDERS:
        base = root / folder
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*")):
            if (path.is_file() or path.is_symlink()) and os.path.normpath(path) not in wanted:
                path.unlink()
                removed.append(path.as_posix())
        for path in sorted(base.rglob("*"), key=lambda q: len(q.parts), reverse=True):
            if path.is_dir() and not any(path.iterdir()):
                path.rmdir()
    return removed


def maxima_rows(
    points: Sequence[GridPoint],
    sweep: Mapping[str, np.ndarray],
    best: Mapping[str, np.ndarray],
    degrees: Sequence[int],
) -> dict[str, list[Any]]:
    """The maxima columns of one shard (see :func:`maxima_table`)."""
    import numpy as np

    from arcmax.fit import fit_polynomials

    arc = sweep["arc_length"]
    k = np.argmax(arc, axis=1)
    rows = np.arange(len(points))
    out: dict[str, list[Any]] = {
        "model": [pt.model for pt in points],
        **{name: best[name].tolist() for name in ("n", "v0", "g", "p", "beta")},
        **{
            name: best[name].tolist()
            for name in MAXIMA_COLUMNS
            if name in best and name not in PARAMETER_COLUMNS
        },
        "grid_theta_max_deg": sweep["theta_deg"][rows, k].tolist(),
        "grid_arc_length_max": arc[rows, k].tolist(),
    }
    for degree in degrees:
        fit = fit_polynomials(sweep["theta_rad"][0], arc, degree)
        out[f"fit_d{degree}_theta_max_deg"] = fit.theta_max_deg.tolist()
    return out


def maxima_table(
    shards: Iterator[tuple[list[GridPoint], dict[str, np.ndarray], dict[str, np.ndarray]]],
    degrees: Sequence[int],
) -> pd.DataFrame:
    """One row per grid point: refined optimum, grid maximum (the paper's method), fit maxima.

    The fit maxima come from :func:`arcmax.fit.fit_polynomials`, the function behind
    ``fits.parquet``, so the two agree to the bit; computing them here rather than reading
    ``fits.parquet`` lets the maxima job run alongside the fit job.

    Parameters
    ----------
    shards : iterator
        :func:`iter_shards`: each shard's points, sweep arrays and optima, one at a time.
    degrees : sequence of int
        The fitted degrees, for the ``fit_d<d>_theta_max_deg`` columns.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`MAXIMA_COLUMNS` then ``fit_d<d>_theta_max_deg`` for each degree, sorted
        by model (in :data:`arcmax.params.MODELS` order), n, v0, p.
    """
    import pandas as pd

    from arcmax.params import MODELS

    columns = [*MAXIMA_COLUMNS, *(f"fit_d{d}_theta_max_deg" for d in degrees)]
    parts = [
        pd.DataFrame(maxima_rows(points, sweep, best, degrees), columns=columns)
        for points, sweep, best in shards
    ]
    table = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=columns)
    table["_order"] = table["model"].map(MODELS.index)
    table = table.sort_values(["_order", "n", "v0", "p"], ignore_index=True, kind="stable")
    table = table.drop(columns="_order")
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

- `sweeps/model=<m>/shard-<k>.parquet`: the sweeps, one row per (grid point, angle), in
  shard files Hive-partitioned by model; each model's points are hashed into a power of two
  of shards.  Rows are sorted by (n, v0, p, theta); `n`, `v0`, `p`, `g` and `beta` are float
  columns (vacuum has `n = 0`, `p = 0`).  The schema metadata (`arcmax.*` keys) records the
  arcmax version, the model, the shard's points, `g`, the angle grid, the engine's method
  and its stated relative accuracy.
- `optima/model=<m>/shard-<k>.parquet`: the engine's refined optimum of each point, one row
  per point, same shards.
- `fits/fits.parquet`, `fits/fits.csv`: polynomial fits (degrees {degrees}) of arc length
  against angle in radians, one row per (grid point, degree).
- `maxima.parquet`, `maxima.csv`: one row per grid point.
- `figures/*.png`, `figures/*.pdf`: the paper's Figures 2-9 and theta* against beta.
- `config.yaml`: the resolved config (defaults filled in, grid and angles expanded).
- `software.json`, `uv.lock`: the software that made the results.
- `manifest.json`: SHA-256 and size of every other file.  Check with `arcmax verify
  {name}.tar.gz`.

## Columns of the sweeps (the partition column `model`, then `n, v0, p, g, beta` as in `maxima`)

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
