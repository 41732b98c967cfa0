"""Writing files atomically: a file appears under its final name only when complete.

Every writer here puts its bytes in a temporary file in the final file's folder (a hidden name,
``.<name>.<random>.tmp``, that no dataset reader picks up) and renames it onto the final name
only once complete.  An interrupted or failed write therefore never leaves a truncated file
under the final name, and the rename is atomic on POSIX file systems.

Final files get the mode an ordinary ``open()`` would give them: ``0666`` less the process's
umask (``0644`` under umask ``022``), not the ``0600`` of :func:`tempfile.mkstemp`, so that
colleagues can read results in a shared folder.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover - imported lazily: a sweep job must start lean
    import pandas as pd


#: Mode of a new file before the umask: what ``open(path, "w")`` asks the kernel for.
_NEW_FILE_MODE = 0o666


def current_umask() -> int:
    """The process's umask, read without changing it where the system allows.

    Linux reports it in ``/proc/self/status`` (``Umask:`` line, since kernel 4.7); elsewhere
    it is read by setting and restoring it, which is not thread-safe but brief.
    """
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: The suffix of :func:`atomic_path`'s temporary names, which also start with a dot.
PARTIAL_SUFFIX = ".tmp"


def is_partial(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is named as a file being written by :func:`atomic_output`
    (``.<final name>.<random>.tmp``): never a result, and never to be deleted by another
    job while its writer runs.  Parquet readers skip such hidden names too."""
    name = Path(path).name
    return name.startswith(".") and name.endswith(PARTIAL_SUFFIX)


def atomic_path(final: str | os.PathLike[str]) -> tuple[Path, Path]:
    """Return ``(final, temporary)``: a unique temporary name in the final file's folder.

    The temporary name keeps the final suffix in front of ``.tmp`` only as text, so writers
    that infer a format from the suffix must be told the format explicitly.
    """
    final = Path(final)
    for attempt in (1, 2):  # the folder may be removed, empty, between mkdir and mkstemp
        final.parent.mkdir(parents=True, exist_ok=True)
        try:
            fd, tmp = tempfile.mkstemp(
                prefix=f".{final.name}.", suffix=PARTIAL_SUFFIX, dir=final.parent
            )
            break
        except FileNotFoundError:
            if attempt == 2:
                raise
    try:
        # mkstemp creates 0600; give the file the mode open() would (0666 & ~umask).
        os.fchmod(fd, _NEW_FILE_MODE & ~current_umask())
    finally:
        os.close(fd)
    return final, Path(tmp)


@contextlib.contextmanager
def atomic_output(final: str | os.PathLike[str]) -> Iterator[Path]:
    """Context manager: yield a temporary path, rename it onto ``final`` on success.

    On any exception (including ``KeyboardInterrupt`` and the ``SystemExit`` that
    :func:`arcmax.job.exit_on_sigterm` raises) the temporary file is removed and ``final``
    is untouched.

    Examples
    --------
    >>> with atomic_output("out.bin") as tmp:  # doctest: +SKIP
    ...     tmp.write_bytes(b"data")
    """
    target, tmp = atomic_path(final)
    try:
        yield tmp
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


def write_table(
    frame: pd.DataFrame,
    path: str | os.PathLike[str],
    metadata: Mapping[str, str] | None = None,
    fields: Mapping[str, Mapping[str, str]] | None = None,
) -> Path:
    """Write ``frame`` to Parquet (``.parquet``) or CSV (``.csv``), atomically.

    Parquet files carry ``metadata`` (str -> str) in their schema and no timestamps, so the
    same table gives the same bytes.  CSV floats are written in their shortest round-trip form
    (``60.3``, not ``60.299999999999997``), so reading the CSV back gives the same floats.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table; its index is not written.
    path : path
        Destination; the suffix chooses the format.
    metadata : mapping of str to str, optional
        Added to the Parquet schema metadata (ignored for CSV).
    fields : mapping of str to mapping of str to str, optional
        Per column, the Parquet field metadata (e.g. ``unit`` and ``description``, from
        :func:`arcmax.data.columns.field_metadata`; ignored for CSV).

    Returns
    -------
    pathlib.Path
        The final path.
    """
    final = Path(path)
    if final.suffix not in (".parquet", ".csv"):
        raise ValueError(f"output must end in .parquet or .csv, got {str(path)!r}")
    with atomic_output(final) as tmp:
        if final.suffix == ".parquet":
            import pyarrow as pa

            table = pa.Table.from_pandas(frame, preserve_index=False)
            write_arrow(with_field_metadata(table, fields or {}), tmp, metadata)
        else:
            frame.to_csv(tmp, index=False, lineterminator="\n")
    return final


def with_field_metadata(table: Any, fields: Mapping[str, Mapping[str, str]]) -> Any:
    """``table`` (a :class:`pyarrow.Table`) with the metadata of ``fields`` on its columns.

    Columns not in ``fields`` keep theirs; the schema metadata is kept.  pandas, pyarrow and
    DuckDB read the columns as before; ``pyarrow.parquet.read_schema(path).field(name)``
    shows the metadata.
    """
    import pyarrow as pa

    if not fields:
        return table
    schema = table.schema
    new = [
        f.with_metadata({k.encode(): v.encode() for k, v in fields[f.name].items()})
        if f.name in fields
        else f
        for f in schema
    ]
    return pa.Table.from_arrays(table.columns, schema=pa.schema(new, metadata=schema.metadata))


def write_arrow(table: Any, path: Path, metadata: Mapping[str, str] | None = None) -> None:
    """Write a :class:`pyarrow.Table` to Parquet at ``path`` (not atomic on its own).

    Compression is zstd; ``metadata`` is merged into the schema metadata.
    """
    import pyarrow.parquet as pq

    if metadata:
        merged = {**(table.schema.metadata or {})}
        merged.update({k.encode(): v.encode() for k, v in metadata.items()})
        table = table.replace_schema_metadata(merged)
    pq.write_table(table, path, compression="zstd")


def write_parquet(
    table: Any, path: str | os.PathLike[str], metadata: Mapping[str, str] | None = None
) -> Path:
    """Write a :class:`pyarrow.Table` to Parquet atomically; see :func:`write_table`."""
    with atomic_output(path) as tmp:
        write_arrow(table, tmp, metadata)
    return Path(path)


def write_text(text: str, path: str | os.PathLike[str]) -> Path:
    """Write UTF-8 text with ``\\n`` line ends, atomically."""
    with atomic_output(path) as tmp:
        tmp.write_bytes(text.encode("utf-8"))
    return Path(path)


class KeyTwiceError(ValueError):
    """A JSON object that gives a key twice (:func:`unique_keys`)."""


def unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """``object_pairs_hook`` for :func:`json.loads` that refuses a key given twice in one
    object, where json would keep the last one silently; raises :class:`KeyTwiceError`."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise KeyTwiceError(f"key {key!r} given twice in one object")
        out[key] = value
    return out


def json_safe(data: Any) -> Any:
    """``data`` with every non-finite float (NaN, +-Infinity) replaced by ``None``.

    JSON (RFC 8259) has no NaN or Infinity; :mod:`json` would write the JavaScript literals
    ``NaN`` and ``Infinity``, which strict parsers (``jq``, browsers, Rust's serde) reject.
    arcmax writes ``null`` instead: in an optimum, ``"theta_max_uncertainty_deg": null`` means
    the spread of indistinguishable angles is unbounded (the arc length's curvature at the
    maximum is not resolved in double precision).  NumPy scalars become Python numbers.
    """
    import math

    if isinstance(data, Mapping):
        return {k: json_safe(v) for k, v in data.items()}
    if isinstance(data, list | tuple):
        return [json_safe(v) for v in data]
    if isinstance(data, bool) or data is None or isinstance(data, str):
        return data
    if hasattr(data, "item") and callable(data.item):  # NumPy scalar
        data = data.item()
    if isinstance(data, float) and not math.isfinite(data):
        return None
    return data


def dumps_json(data: Any, indent: int | None = 2) -> str:
    """Strict JSON text of ``data``: sorted keys, shortest round-trip floats, ``null`` for
    NaN and infinities (see :func:`json_safe`)."""
    return json.dumps(json_safe(data), indent=indent, sort_keys=True, allow_nan=False)


def write_json(data: Any, path: str | os.PathLike[str]) -> Path:
    """Write ``data`` as strict JSON (see :func:`dumps_json`), atomically."""
    return write_text(dumps_json(data) + "\n", path)
