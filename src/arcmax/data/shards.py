"""Shard files of sweeps and optima: their metadata, writing them, reading and checking them.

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
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from arcmax.data.columns import SWEEP_COLUMNS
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


#: Points per Parquet row group (x the number of angles rows): small enough that row-group
#: statistics on n and v0 prune a filtered read, large enough that a 10^5-point study's
#: metadata stays small.
POINTS_PER_ROW_GROUP = 16


class ShardError(ValueError):
    """A shard file that does not hold what it should; the message names the file."""


def engine_method(model: str) -> tuple[str, float]:
    """How the engine computes ``model`` (its label in the models table,
    :data:`arcmax.models.MODEL_METHODS`) and its stated relative accuracy
    (:data:`arcmax.engine.ACCURACY`), as recorded in result metadata; read at run time."""
    from arcmax.engine import ACCURACY
    from arcmax.models import MODEL_METHODS

    return MODEL_METHODS[model], float(ACCURACY)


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


#: The sweep columns every read checks against the shard's points and the angle grid.
CHECKED_COLUMNS = ("n", "v0", "p", "g", "theta_deg")


def read_shard(
    sweep_path: str | os.PathLike[str],
    optima_path: str | os.PathLike[str],
    *,
    expected: Mapping[str, Any],
    g: float,
    angles_deg: Sequence[float],
    angles_sha256: str | None = None,
    columns: Sequence[str] | None = None,
) -> tuple[list[GridPoint], dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Read and check one shard: its points, sweep columns as (points, angles) arrays, optima.

    Checks both files' metadata (:func:`check_shard_meta`) and their rows: every row's n, v0,
    p and g are its point's, every point's angles are ``angles_deg``.  Raises
    :class:`ShardError` naming the file on any mismatch.  ``columns`` reads only those sweep
    columns (and the checked ones, :data:`CHECKED_COLUMNS`); Parquet decodes nothing else,
    a third of the time of the whole table for the maxima and fit jobs.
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
    wanted = None if columns is None else sorted({*columns, *CHECKED_COLUMNS})
    sweep_table = pq.read_table(sweep_path, columns=wanted)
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
    columns: Sequence[str] | None = None,
) -> Iterator[tuple[list[GridPoint], dict[str, np.ndarray], dict[str, np.ndarray]]]:
    """:func:`read_shard` over a study's shards, one at a time (bounded memory), reading the
    sweep ``columns`` only (all when ``None``).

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
            columns=columns,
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
