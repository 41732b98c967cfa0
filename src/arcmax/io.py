"""Writing tables atomically: a file appears under its final name only when complete."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq


def atomic_path(final: str | os.PathLike[str]) -> tuple[Path, Path]:
    """Return ``(final, temporary)``: a unique temporary name in the final file's folder."""
    final = Path(final)
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{final.name}.", suffix=".tmp", dir=final.parent)
    os.close(fd)
    return final, Path(tmp)


def write_table(
    frame: pd.DataFrame,
    path: str | os.PathLike[str],
    metadata: Mapping[str, str] | None = None,
) -> Path:
    """Write ``frame`` to Parquet (``.parquet``) or CSV (``.csv``), atomically.

    The data go to a temporary file in the same folder, which is renamed onto ``path`` only
    once complete, so an interrupted write never leaves a truncated file under the final name.
    Parquet files carry ``metadata`` (str -> str) in their schema and no timestamps, so the
    same table gives the same bytes.
    """
    final, tmp = atomic_path(path)
    try:
        if final.suffix == ".parquet":
            table = pa.Table.from_pandas(frame, preserve_index=False)
            if metadata:
                merged = {**(table.schema.metadata or {})}
                merged.update({k.encode(): v.encode() for k, v in metadata.items()})
                table = table.replace_schema_metadata(merged)
            pq.write_table(table, tmp, compression="zstd")
        elif final.suffix == ".csv":
            frame.to_csv(tmp, index=False, float_format="%.17g", lineterminator="\n")
        else:
            raise ValueError(f"output must end in .parquet or .csv, got {str(path)!r}")
        os.replace(tmp, final)
    finally:
        tmp.unlink(missing_ok=True)
    return final
