"""What a crate says of one file: its media type and, for a table, its columns with units
and meanings (from the column table, :mod:`arcmax.data.columns`); and, read back from a
parsed crate, the checksum and size of every file (:func:`crate_files`)."""

from __future__ import annotations

import io
import os
from collections.abc import Mapping
from pathlib import PurePosixPath
from typing import Any
from urllib.parse import unquote

#: Media types by file suffix (IANA names; Parquet's is registered as
#: application/vnd.apache.parquet).
MEDIA_TYPES = {
    ".parquet": "application/vnd.apache.parquet",
    ".csv": "text/csv",
    ".tsv": "text/tab-separated-values",
    ".json": "application/json",
    ".png": "image/png",
    ".pdf": "application/pdf",
    ".md": "text/markdown",
    ".html": "text/html",
    ".txt": "text/plain",
    ".rst": "text/x-rst",
    ".yaml": "application/yaml",
    ".yml": "application/yaml",
    ".lock": "application/toml",
    ".toml": "application/toml",
    ".py": "text/x-python",
    ".sh": "application/x-sh",
    ".smk": "text/x-snakemake",
    "": "text/x-snakemake",  # Snakefile
}


def media_type(name: str) -> str:
    """IANA media type of an archive member, by its suffix."""
    return MEDIA_TYPES.get(PurePosixPath(name).suffix.lower(), "application/octet-stream")


def column_description(table: str, column: str) -> tuple[str | None, str]:
    """Unit and description of ``column`` of a table kind (``sweeps``, ``maxima``, ``fits``).

    From the column table (:func:`arcmax.data.columns.describe`); the unit is None for a
    column it does not know, which the tests refuse.
    """
    from arcmax.data.columns import describe

    return describe(table, column)


def table_columns(name: str, data: bytes | str | os.PathLike[str]) -> list[str] | None:
    """Column names of a Parquet or CSV member (None for other files).

    ``data`` is the member's bytes or its file; only the Parquet footer or the CSV header
    line is read.
    """
    suffix = PurePosixPath(name).suffix.lower()
    if suffix == ".parquet":
        import pyarrow.parquet as pq

        source = io.BytesIO(data) if isinstance(data, bytes) else data
        return list(pq.read_schema(source).names)
    if suffix == ".csv":
        if isinstance(data, bytes):
            first = data.split(b"\n", 1)[0]
        else:
            with open(data, "rb") as stream:
                first = stream.readline()
        header = first.decode().strip()
        return header.split(",") if header else []
    return None


def crate_files(document: Mapping[str, Any]) -> dict[str, tuple[str | None, str | None]]:
    """File entities of a parsed crate: path -> (sha256, contentSize), for the archive.

    Ids are relative URI references (``sweeps/model%3Dlinear/...``); the paths are decoded.

    Raises
    ------
    ValueError
        When the document is not an RO-Crate metadata document (no ``@graph`` list).
    """
    graph = document.get("@graph") if isinstance(document, Mapping) else None
    if not isinstance(graph, list):
        raise ValueError("no @graph list")
    out: dict[str, tuple[str | None, str | None]] = {}
    for entity in graph:
        if not isinstance(entity, Mapping):
            raise ValueError("an @graph entry is not an object")
        types = entity.get("@type")
        types = types if isinstance(types, list) else [types]
        ident = entity.get("@id")
        if "File" in types and isinstance(ident, str) and "://" not in ident:
            sha, size = entity.get("sha256"), entity.get("contentSize")
            out[unquote(ident)] = (
                sha if isinstance(sha, str) else None,
                str(size) if isinstance(size, str | int) else None,
            )
    return out
