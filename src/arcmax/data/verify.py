"""Verification of an archive without extracting it: every problem, one line each.

:func:`verify_archive` streams an archive (:mod:`arcmax.data.container`) and lists unsafe
members (absolute paths, ``..``, links, devices), files missing from it, altered or
unexpected files, duplicate members, disagreements with the RO-Crate metadata
(``ro-crate-metadata.json``, :mod:`arcmax.data.crate`), data that disagree with the study's
config (:mod:`arcmax.data.consistency`), a study source that cannot run the study again
(:func:`arcmax.data.archive.missing_sources`), and damage to the compressed stream (naming
the member being read).
"""

from __future__ import annotations

import hashlib
import json
import os
import tarfile
import zlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import PurePosixPath
from typing import TYPE_CHECKING

from arcmax.data.archive import missing_sources
from arcmax.data.container import CHUNK, MANIFEST, read_manifest
from arcmax.data.crate import CRATE_METADATA

if TYPE_CHECKING:  # pragma: no cover
    from arcmax.data.consistency import StudyConsistency

#: Largest manifest or crate metadata that verify reads into memory (64 MiB): the manifest of
#: 10^5 files is about 15 MB.  A larger one is reported, not parsed.
MAX_METADATA_BYTES = 64 << 20
#: The members read whole (up to :data:`MAX_METADATA_BYTES`): the manifest and the crate.
_METADATA = (MANIFEST, CRATE_METADATA)


def verify_archive(path: str | os.PathLike[str]) -> list[str]:
    """Check an archive against its manifest and its RO-Crate without extracting it.

    Parameters
    ----------
    path : path
        A ``.tar.gz`` written by :func:`build_archive`.

    Returns
    -------
    list of str
        One human-readable problem per line; empty when the archive is intact.  Reported:
        unsafe members (absolute paths, ``..``, links, special files), members that appear
        more than once (a tampered copy beside the genuine one), a missing, oversized
        (more than :data:`MAX_METADATA_BYTES`) or unreadable manifest or manifest entry,
        files of the manifest missing from the archive, files whose size or SHA-256 differ
        (altered), files not in the manifest (unexpected), disagreements between the files
        and ``ro-crate-metadata.json`` (:func:`_check_crate`), a damaged compressed
        stream (with the member being read when it broke), a gzip container cut short,
        with a wrong CRC or length, or followed by more data (:func:`_check_gzip`), a top
        folder other than the study's name, and a manifest whose ``format`` or
        ``algorithm`` is not this one's or with a key twice.

    Notes
    -----
    Memory stays bounded: members are hashed in chunks of 1 MiB, and only the manifest and
    the crate metadata are kept, each up to :data:`MAX_METADATA_BYTES`.
    """
    scan = _scan(path)
    if scan is None:
        return [f"{path}: no such file"]
    problems = scan.problems
    if not problems:  # a member that broke has been reported; this would only repeat it
        problems += _check_gzip(path)
    problems += _check_duplicates(scan.names)
    if len(scan.tops) > 1:
        problems.append(f"archive has several top folders: {', '.join(sorted(scan.tops))}")
    if MANIFEST not in scan.metadata:
        problems.append(f"{MANIFEST}: missing; cannot check the files")
        return problems
    manifest_name, manifest_raw = scan.metadata[MANIFEST]
    if manifest_raw is None:
        return [
            *problems,
            f"{manifest_name}: larger than {MAX_METADATA_BYTES} bytes, not read; cannot check "
            "the files",
        ]
    listed, bad = read_manifest(manifest_name, manifest_raw)
    if listed is None:
        return problems + bad
    problems += bad
    top = PurePosixPath(manifest_name).parts[0]
    study = (scan.consistency.config or {}).get("study")
    if study is not None and top != str(study):
        problems.append(
            f"{top}/: the top folder is not the study's name {str(study)!r} (config.yaml): "
            f"restored, it would be read as study {top!r}"
        )
    seen, flagged = _check_listed(top, manifest_name, listed, scan.digests, problems)
    problems += _check_crate(top, scan.metadata.get(CRATE_METADATA), seen, flagged)
    problems += [f"{top}/{line}" for line in missing_sources(set(seen))]
    # A file the manifest already flags (altered) is not reported again for what follows
    # from it (an altered shard is also unreadable).
    problems += [
        f"{top}/{line}"
        for line in scan.consistency.problems()
        if line.split(": ", 1)[0] not in flagged
    ]
    return problems


@dataclass
class _Scan:
    """What one pass over an archive's members found."""

    consistency: StudyConsistency
    problems: list[str] = field(default_factory=list)
    #: member -> (sha256, size)
    digests: dict[str, tuple[str, int]] = field(default_factory=dict)
    #: MANIFEST or CRATE_METADATA -> (member, its bytes, or None when too large)
    metadata: dict[str, tuple[str, bytes | None]] = field(default_factory=dict)
    tops: set[str] = field(default_factory=set)
    #: member -> how many times it appears
    names: dict[str, int] = field(default_factory=dict)


def _scan(path: str | os.PathLike[str]) -> _Scan | None:
    """Stream the archive once: hash every member, keep the metadata and the data the
    consistency check decodes, and report unsafe members and damage; None when no file."""
    from arcmax.data.consistency import StudyConsistency

    # The data must agree with the config, and every shard must decode.
    scan = _Scan(StudyConsistency(None, None, read_data=True))
    current = "(archive header)"
    try:
        with tarfile.open(path, mode="r|gz") as tar:
            for member in tar:
                current = member.name
                _scan_member(scan, tar, member)
            # Read the compressed stream to its end: that checks gzip's CRC, and finds data
            # past an early "end of archive" (a damaged header stops tarfile's listing quietly).
            trailing = False
            while chunk := tar.fileobj.read(CHUNK):
                trailing = trailing or bool(chunk.strip(b"\0"))
            if trailing:
                scan.problems.append(
                    f"{current}: the archive is damaged after this member (an unreadable "
                    "header ends the listing early); later members cannot be checked"
                )
    except FileNotFoundError:
        return None
    except (tarfile.TarError, zlib.error, EOFError, OSError) as err:
        scan.problems.append(
            f"{current}: the archive is damaged while reading this member "
            f"({type(err).__name__}: {err}); it and any later member cannot be checked"
        )
    return scan


def _scan_member(scan: _Scan, tar: tarfile.TarFile, member: tarfile.TarInfo) -> None:
    """Record one member: hashed in chunks, kept only when it is metadata or checked data."""
    reason = _unsafe(member)
    if reason:
        scan.problems.append(f"{member.name}: unsafe member rejected: {reason}")
        return
    scan.names[member.name] = scan.names.get(member.name, 0) + 1
    parts = PurePosixPath(member.name).parts
    if parts:
        scan.tops.add(parts[0])
    if member.isdir():
        return
    stream = tar.extractfile(member)
    assert stream is not None  # regular file
    digest = hashlib.sha256()
    size = 0
    kind = parts[1] if len(parts) == 2 and parts[1] in _METADATA else None
    buffer: bytearray | None = bytearray() if kind else None
    # Shards and the maxima, for the config check (each decoded): a shard is bounded by the
    # shard size, so keeping one whole is bounded memory too.
    wanted = scan.consistency.wants("/".join(parts[1:]))
    whole: bytearray | None = bytearray() if wanted else None
    while chunk := stream.read(CHUNK):
        digest.update(chunk)
        size += len(chunk)
        if buffer is not None:
            if len(buffer) + len(chunk) > MAX_METADATA_BYTES:
                buffer = None  # too large to parse: keep hashing, stop keeping
            else:
                buffer.extend(chunk)
        if whole is not None:
            whole.extend(chunk)
    if kind:
        scan.metadata[kind] = (member.name, None if buffer is None else bytes(buffer))
    scan.digests[member.name] = (digest.hexdigest(), size)
    if whole is not None:
        scan.consistency.add("/".join(parts[1:]), bytes(whole))


def _check_listed(
    top: str,
    manifest_name: str,
    listed: Mapping[str, Mapping[str, object]],
    digests: Mapping[str, tuple[str, int]],
    problems: list[str],
) -> tuple[dict[str, tuple[str, int]], set[str]]:
    """Compare the members with the manifest, appending to ``problems``.

    Returns the members inside the top folder (path inside it -> digest) and the paths
    reported as missing, unexpected or altered.
    """
    seen = {}
    for name, value in digests.items():
        if name == manifest_name:
            continue
        if name.startswith(f"{top}/"):
            seen[name[len(top) + 1 :]] = value
        else:
            problems.append(f"{name}: unexpected (outside the top folder {top}/)")
    flagged: set[str] = set()
    for name in sorted(set(listed) - set(seen)):
        problems.append(f"{top}/{name}: missing (listed in the manifest, not in the archive)")
        flagged.add(name)
    for name in sorted(set(seen) - set(listed)):
        problems.append(f"{top}/{name}: unexpected (in the archive, not in the manifest)")
        flagged.add(name)
    for name in sorted(set(seen) & set(listed)):
        sha, size = seen[name]
        want = listed[name]
        if size != want["size"] or sha != want["sha256"]:
            problems.append(
                f"{top}/{name}: altered (size {size}, sha256 {sha[:12]}..., manifest says size "
                f"{want['size']}, sha256 {want['sha256'][:12]}...)"
            )
            flagged.add(name)
    return seen, flagged


def _unsafe(member: tarfile.TarInfo) -> str | None:
    """Why a member must not be trusted, or None."""
    path = PurePosixPath(member.name)
    if (
        member.name.startswith(("/", "\\"))
        or path.is_absolute()
        or (len(member.name) > 1 and member.name[1] == ":")
    ):
        return "absolute path"
    if ".." in path.parts:
        return "path with '..'"
    if member.issym() or member.islnk():
        target = PurePosixPath(member.linkname)
        if target.is_absolute() or ".." in PurePosixPath(path.parent, target).parts:
            return f"link pointing outside the archive ({member.linkname!r})"
        return f"link ({member.linkname!r}); archives hold regular files only"
    if not (member.isfile() or member.isdir()):
        return "special file (device, FIFO or other); archives hold regular files only"
    return None


def _check_gzip(path: str | os.PathLike[str]) -> list[str]:
    """The compressed file itself: one gzip member, whole, with its CRC and length right.

    ``tarfile`` stops reading at the tar's end-of-archive blocks and checks neither gzip's
    trailer (CRC-32 and length) nor what follows it, so a truncated file, a wrong CRC, data
    after the end, or a second gzip member would pass the member checks, and then ``tar``
    refuses the file or reads more than the manifest lists.  This decompresses the file once
    more, in chunks (bounded memory), with zlib checking the trailer.
    """
    inflate = zlib.decompressobj(wbits=16 + zlib.MAX_WBITS)  # gzip, trailer checked
    try:
        with open(path, "rb") as raw:
            while not inflate.eof and (chunk := raw.read(CHUNK)):
                while chunk and not inflate.eof:
                    inflate.decompress(chunk, CHUNK)  # output bounded, then discarded
                    chunk = inflate.unconsumed_tail
            after = inflate.unused_data + raw.read(1) if inflate.eof else b""
    except zlib.error as err:
        return [f"{path}: the compressed stream is damaged ({err}): tar would refuse it"]
    if not inflate.eof:
        return [f"{path}: the compressed stream ends early (truncated): tar would refuse it"]
    if after:
        return [
            f"{path}: data after the end of the compressed stream (another gzip member or "
            "appended bytes), which the manifest does not cover"
        ]
    return []


def _check_duplicates(names: Mapping[str, int]) -> list[str]:
    """A member stored more than once: tar keeps the last copy, so one may hide another."""
    return [
        f"{name}: appears {count} times in the archive; duplicate members are rejected"
        for name, count in sorted(names.items())
        if count > 1
    ]


def _check_crate(
    top: str,
    crate: tuple[str, bytes | None] | None,
    seen: Mapping[str, tuple[str, int]],
    flagged: set[str],
) -> list[str]:
    """Check the archive's files against the ``File`` entities of ``ro-crate-metadata.json``.

    Every file except the crate metadata and the manifest must be described in the crate with
    the same ``sha256`` and ``contentSize``, and the crate must describe no other local file.
    Files the manifest check already reported (``flagged``) are not reported twice.
    """
    from arcmax.data.file_entities import crate_files

    if crate is None:
        return [f"{top}/{CRATE_METADATA}: missing; the archive is not an RO-Crate"]
    name, raw = crate
    if raw is None:
        return [f"{name}: larger than {MAX_METADATA_BYTES} bytes, not read"]
    try:
        described = crate_files(json.loads(raw))
    except (ValueError, RecursionError) as err:
        return [f"{name}: unreadable RO-Crate metadata ({err})"]
    problems = []
    files = {n: v for n, v in seen.items() if n not in (MANIFEST, CRATE_METADATA)}
    for entry in sorted(set(described) - set(files) - flagged):
        problems.append(f"{top}/{entry}: missing (described in {CRATE_METADATA})")
    for entry in sorted(set(files) - set(described) - flagged):
        problems.append(f"{top}/{entry}: not described in {CRATE_METADATA}")
    for entry in sorted((set(files) & set(described)) - flagged):
        sha, size = files[entry]
        want_sha, want_size = described[entry]
        if want_sha != sha or want_size != str(size):
            problems.append(
                f"{top}/{entry}: differs from {CRATE_METADATA} (size {size}, sha256 "
                f"{sha[:12]}..., the crate says contentSize {want_size}, sha256 "
                f"{str(want_sha)[:12]}...)"
            )
    return problems
