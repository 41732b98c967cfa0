"""A deterministic ``.tar.gz`` container with a manifest of its members' SHA-256 digests.

:func:`build_archive` packs files under one top folder (``<top>/``), in sorted order, with
fixed modification times, owners and modes and a gzip header without a time or name, so the
same files give the same bytes.  It adds ``manifest.json`` (the SHA-256 and size of every
other member) and writes the archive under a temporary name that is renamed onto the final
one only when complete.  What goes into a study's archive is :mod:`arcmax.data.archive`;
checking one is :mod:`arcmax.data.verify`.
"""

from __future__ import annotations

import gzip
import hashlib
import io
import json
import os
import tarfile
from collections.abc import Mapping
from pathlib import Path, PurePosixPath
from typing import BinaryIO

from arcmax.io import atomic_output, unique_keys

#: Name of the manifest inside the top folder of an archive.
MANIFEST = "manifest.json"
#: Modification time of every member (the epoch): the archive records no build time.
MEMBER_MTIME = 0
#: Modes of members: read-only data, as archived results should be.
FILE_MODE = 0o644
DIR_MODE = 0o755
#: Bytes read at a time from a member: memory stays bounded by it whatever the size.
CHUNK = 1 << 20
#: The manifest's format tag; its digests are SHA-256.
MANIFEST_FORMAT = "arcmax-archive-manifest/1"


#: A member's contents: the bytes themselves, or a file to stream them from.
Source = bytes | str | os.PathLike[str]


def file_digest(source: Source) -> tuple[str, int]:
    """SHA-256 (hex) and size in bytes of a member, streamed in 1 MiB chunks from a file."""
    if isinstance(source, bytes):
        return hashlib.sha256(source).hexdigest(), len(source)
    digest = hashlib.sha256()
    size = 0
    with open(source, "rb") as stream:
        while chunk := stream.read(CHUNK):
            digest.update(chunk)
            size += len(chunk)
    return digest.hexdigest(), size


def manifest_for(
    files: Mapping[str, Source], digests: Mapping[str, tuple[str, int]] | None = None
) -> dict[str, object]:
    """The manifest of ``files`` (archive path inside the top folder -> bytes or a file).

    ``digests`` (name -> :func:`file_digest`) saves hashing a file twice.
    """
    known = digests or {}
    listed = {}
    for name, source in sorted(files.items()):
        sha, size = known[name] if name in known else file_digest(source)
        listed[name] = {"sha256": sha, "size": size}
    return {"format": MANIFEST_FORMAT, "algorithm": "sha256", "files": listed}


def _info(name: str, size: int | None) -> tarfile.TarInfo:
    info = tarfile.TarInfo(name)
    info.mtime = MEMBER_MTIME
    info.uid = info.gid = 0
    info.uname = info.gname = ""
    if size is None:
        info.type = tarfile.DIRTYPE
        info.mode = DIR_MODE
    else:
        info.size = size
        info.mode = FILE_MODE
    return info


def _write_archive(
    out: BinaryIO,
    top: str,
    files: Mapping[str, Source],
    digests: Mapping[str, tuple[str, int]] | None = None,
) -> None:
    """Write the deterministic ``.tar.gz`` of ``files`` under ``top`` to the stream ``out``.

    Files given by path are streamed, never held whole: memory stays bounded by one chunk
    whatever the study's size.
    """
    if MANIFEST in files:
        raise ValueError(f"{MANIFEST} is written by the archive itself; do not pass it")
    for name in files:
        _check_relative(name)
    known = {
        name: digests[name] if digests and name in digests else file_digest(src)
        for name, src in files.items()
    }
    members: dict[str, Source] = dict(files)
    members[MANIFEST] = (
        json.dumps(manifest_for(files, known), indent=2, sort_keys=True) + "\n"
    ).encode()
    known[MANIFEST] = file_digest(members[MANIFEST])
    folders = {top}
    for name in members:
        parent = PurePosixPath(top, name).parent
        while str(parent) not in folders and str(parent) != ".":
            folders.add(str(parent))
            parent = parent.parent
    entries: list[tuple[str, str | None]] = [(folder, None) for folder in folders]
    entries += [(f"{top}/{name}", name) for name in members]
    with gzip.GzipFile(filename="", mode="wb", fileobj=out, mtime=0, compresslevel=9) as gz:
        with tarfile.open(fileobj=gz, mode="w", format=tarfile.PAX_FORMAT) as tar:
            for path, name in sorted(entries, key=lambda e: e[0]):
                if name is None:
                    tar.addfile(_info(path, None))
                    continue
                source = members[name]
                size = known[name][1]
                if isinstance(source, bytes):
                    tar.addfile(_info(path, size), io.BytesIO(source))
                else:
                    with open(source, "rb") as stream:
                        tar.addfile(_info(path, size), stream)


def archive_bytes(top: str, files: Mapping[str, Source]) -> bytes:
    """The deterministic ``.tar.gz`` bytes of ``files`` under the folder ``top``.

    Parameters
    ----------
    top : str
        Name of the top folder (the study name).
    files : mapping of str to bytes or path
        Paths relative to ``top`` (POSIX, no ``..``) and their contents (or a file holding
        them).  ``manifest.json`` is added; it must not be among them.

    Returns
    -------
    bytes
        The same bytes :func:`build_archive` writes.
    """
    raw = io.BytesIO()
    _write_archive(raw, top, files)
    return raw.getvalue()


def _check_relative(name: str) -> None:
    path = PurePosixPath(name)
    if path.is_absolute() or ".." in path.parts or not name or "\\" in name:
        raise ValueError(f"archive member names must be plain relative paths, got {name!r}")


def build_archive(
    output: str | os.PathLike[str],
    top: str,
    files: Mapping[str, Source],
    digests: Mapping[str, tuple[str, int]] | None = None,
) -> Path:
    """Write a study archive atomically, streaming every file given by path.

    Parameters
    ----------
    output : path
        The ``.tar.gz`` to write; it appears only once complete.
    top : str
        Top folder inside the archive (the study name).
    files : mapping
        Archive path (relative to ``top``) -> a file to read, or the bytes themselves.
    digests : mapping, optional
        Known :func:`file_digest` of some files, so that they are not hashed twice.

    Returns
    -------
    pathlib.Path
        ``output``.

    Notes
    -----
    Memory is bounded by a chunk (1 MiB) and the compressor's window, not by the study: a
    10^5-point study's gigabytes of sweeps are streamed from disk into the archive.
    """
    with atomic_output(output) as tmp, open(tmp, "wb") as out:
        _write_archive(out, top, files, digests)
    return Path(output)


def read_manifest(name: str, raw: bytes) -> tuple[dict[str, dict[str, object]] | None, list[str]]:
    """The ``files`` (name -> {sha256, size}) of the manifest ``name`` and its problems.

    Returns None for the files when the manifest as a whole is unusable; entries that are
    not ``{"sha256": <64 hex digits>, "size": <int >= 0>}`` are reported and left out.
    """
    try:
        manifest = json.loads(raw, object_pairs_hook=unique_keys)
        listed = manifest["files"]
        if not isinstance(listed, dict):
            raise TypeError("files is not a mapping")
        for key, want in (("format", MANIFEST_FORMAT), ("algorithm", "sha256")):
            if manifest.get(key) != want:
                raise ValueError(f"{key} is {manifest.get(key)!r}, not {want!r}")
    except (ValueError, KeyError, TypeError, RecursionError) as err:
        return None, [f"{name}: unreadable manifest ({type(err).__name__}: {err})"]
    good: dict[str, dict[str, object]] = {}
    problems = []
    for entry, value in listed.items():
        sha = value.get("sha256") if isinstance(value, dict) else None
        size = value.get("size") if isinstance(value, dict) else None
        if (
            isinstance(sha, str)
            and len(sha) == 64
            and all(c in "0123456789abcdef" for c in sha)
            and isinstance(size, int)
            and not isinstance(size, bool)
            and size >= 0
        ):
            good[entry] = {"sha256": sha, "size": size}
        else:
            problems.append(
                f"{name}: unreadable manifest entry {entry!r} (want an object with sha256, 64 "
                f"hex digits, and size, a whole number of bytes; got {str(value)[:60]!r})"
            )
    return good, problems
