"""Study archives: one deterministic ``.tar.gz`` per study (an RO-Crate), and its verification.

:func:`build_archive` packs a study's files under one top folder (``<study>/``), in sorted
order, with fixed modification times, owners and modes and a gzip header without a time or
name, so the same files give the same bytes.  It adds ``manifest.json`` (the SHA-256 and size
of every other member) and writes the archive under a temporary name that is renamed onto the
final one only when complete.

:func:`verify_archive` streams an archive without extracting it and lists every problem: unsafe
members (absolute paths, ``..``, links, devices), files missing from it, altered or unexpected
files, duplicate members, disagreements with the RO-Crate metadata (``ro-crate-metadata.json``,
:mod:`arcmax.data.crate`), and damage to the compressed stream (naming the member being read).
"""

from __future__ import annotations

import gzip
import hashlib
import io
import json
import os
import tarfile
import zlib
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
_CHUNK = 1 << 20
#: The manifest's format tag; its digests are SHA-256.
MANIFEST_FORMAT = "arcmax-archive-manifest/1"
#: Largest manifest or crate metadata that verify reads into memory (64 MiB): the manifest of
#: 10^5 files is about 15 MB.  A larger one is reported, not parsed.
MAX_METADATA_BYTES = 64 << 20
#: The RO-Crate metadata file at the top folder (arcmax.data.crate.CRATE_METADATA).
CRATE_METADATA = "ro-crate-metadata.json"
_METADATA = (MANIFEST, CRATE_METADATA)


#: A member's contents: the bytes themselves, or a file to stream them from.
Source = bytes | str | os.PathLike[str]


def file_digest(source: Source) -> tuple[str, int]:
    """SHA-256 (hex) and size in bytes of a member, streamed in 1 MiB chunks from a file."""
    if isinstance(source, bytes):
        return hashlib.sha256(source).hexdigest(), len(source)
    digest = hashlib.sha256()
    size = 0
    with open(source, "rb") as stream:
        while chunk := stream.read(_CHUNK):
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
            while not inflate.eof and (chunk := raw.read(_CHUNK)):
                while chunk and not inflate.eof:
                    inflate.decompress(chunk, _CHUNK)  # output bounded, then discarded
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
    problems: list[str] = []
    digests: dict[str, tuple[str, int]] = {}
    metadata: dict[str, tuple[str, bytes | None]] = {}  # MANIFEST/CRATE -> (member, bytes)
    current = "(archive header)"
    tops: set[str] = set()
    consistency = _consistency()
    names: dict[str, int] = {}
    try:
        with tarfile.open(path, mode="r|gz") as tar:
            for member in tar:
                current = member.name
                reason = _unsafe(member)
                if reason:
                    problems.append(f"{member.name}: unsafe member rejected: {reason}")
                    continue
                names[member.name] = names.get(member.name, 0) + 1
                parts = PurePosixPath(member.name).parts
                if parts:
                    tops.add(parts[0])
                if member.isdir():
                    continue
                stream = tar.extractfile(member)
                assert stream is not None  # regular file
                digest = hashlib.sha256()
                size = 0
                kind = parts[1] if len(parts) == 2 and parts[1] in _METADATA else None
                buffer: bytearray | None = bytearray() if kind else None
                # Shards and the maxima, for the config check (each decoded): a shard is
                # bounded by the shard size, so keeping one whole is bounded memory too.
                wanted = consistency.wants("/".join(parts[1:]))
                whole: bytearray | None = bytearray() if wanted else None
                while chunk := stream.read(_CHUNK):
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
                    metadata[kind] = (member.name, None if buffer is None else bytes(buffer))
                digests[member.name] = (digest.hexdigest(), size)
                if whole is not None:
                    consistency.add("/".join(parts[1:]), bytes(whole))
            # Read the compressed stream to its end: that checks gzip's CRC, and finds data
            # past an early "end of archive" (a damaged header stops tarfile's listing quietly).
            trailing = False
            while chunk := tar.fileobj.read(_CHUNK):
                trailing = trailing or bool(chunk.strip(b"\0"))
            if trailing:
                problems.append(
                    f"{current}: the archive is damaged after this member (an unreadable "
                    "header ends the listing early); later members cannot be checked"
                )
    except FileNotFoundError:
        return [f"{path}: no such file"]
    except (tarfile.TarError, zlib.error, EOFError, OSError) as err:
        problems.append(
            f"{current}: the archive is damaged while reading this member "
            f"({type(err).__name__}: {err}); it and any later member cannot be checked"
        )
    if not problems:  # a member that broke has been reported; this would only repeat it
        problems += _check_gzip(path)
    problems += _check_duplicates(names)
    if len(tops) > 1:
        problems.append(f"archive has several top folders: {', '.join(sorted(tops))}")
    if MANIFEST not in metadata:
        problems.append(f"{MANIFEST}: missing; cannot check the files")
        return problems
    manifest_name, manifest_raw = metadata[MANIFEST]
    listed, bad = _read_manifest(manifest_name, manifest_raw)
    if listed is None:
        return problems + bad
    problems += bad
    top = PurePosixPath(manifest_name).parts[0]
    study = (consistency.config or {}).get("study")
    if study is not None and top != str(study):
        problems.append(
            f"{top}/: the top folder is not the study's name {str(study)!r} (config.yaml): "
            f"restored, it would be read as study {top!r}"
        )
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
    problems += _check_crate(top, metadata.get(CRATE_METADATA), seen, flagged)
    problems += [f"{top}/{line}" for line in missing_sources(set(seen))]
    # A file the manifest already flags (altered) is not reported again for what follows
    # from it (an altered shard is also unreadable).
    problems += [
        f"{top}/{line}" for line in consistency.problems() if line.split(": ", 1)[0] not in flagged
    ]
    return problems


def _check_duplicates(names: Mapping[str, int]) -> list[str]:
    """A member stored more than once: tar keeps the last copy, so one may hide another."""
    return [
        f"{name}: appears {count} times in the archive; duplicate members are rejected"
        for name, count in sorted(names.items())
        if count > 1
    ]


def _read_manifest(
    name: str, raw: bytes | None
) -> tuple[dict[str, dict[str, object]] | None, list[str]]:
    """The manifest's ``files`` (name -> {sha256, size}) and its problems.

    Returns None for the files when the manifest as a whole is unusable; entries that are
    not ``{"sha256": <64 hex digits>, "size": <int >= 0>}`` are reported and left out.
    """
    if raw is None:
        return None, [
            f"{name}: larger than {MAX_METADATA_BYTES} bytes, not read; cannot check the files"
        ]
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
    from arcmax.data.crate import crate_files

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


def _consistency(config: Mapping[str, object] | None = None, version: str | None = None):
    """A :class:`arcmax.data.consistency.StudyConsistency`: the data must agree with the
    config, and every shard must decode."""
    from arcmax.data.consistency import StudyConsistency

    return StudyConsistency(config, version, read_data=True)


def _check_consistent(config: Mapping[str, object], members: Mapping[str, object]) -> None:
    """Refuse to archive data that disagree with the config (ValueError naming each file)."""
    from arcmax import __version__

    check = _consistency(config, __version__)
    for name, src in members.items():
        if check.wants(name):
            check.add(name, src)  # type: ignore[arg-type]
    problems = check.problems()
    if problems:
        raise ValueError(
            "the study's files disagree with its config; not archiving them:\n  "
            + "\n  ".join(problems)
            + "\nRerun the study (snakemake --cores 2 -R sweep_shard) before archiving."
        )


def software_versions() -> dict[str, str]:
    """Versions of Python and of the packages that made the results."""
    import platform
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": platform.python_version(), "platform": platform.platform(terse=True)}
    for name in (
        "arcmax",
        "numpy",
        "scipy",
        "pandas",
        "pyarrow",
        "matplotlib",
        "joblib",
        "snakemake",
    ):
        try:
            out[name] = version(name)
        except PackageNotFoundError:  # pragma: no cover - all are dependencies
            out[name] = "not installed"
    return out


#: What it takes to run a study again, besides the root Snakefile: these folders of the
#: project (every file, without bytecode and caches) and these files.
SOURCE_FOLDERS = ("workflow", "config", "profiles", "src/arcmax")
SOURCE_FILES = ("pyproject.toml", "uv.lock", "README.md")


#: What a study archive's ``source/`` must hold for ``uv run snakemake`` to run the study
#: again there: the entry Snakefile, the workflow with its rules and schemas, the default
#: config, the package and its project file and lock.  :func:`verify_archive` refuses a
#: study archive (one with ``config.yaml``) without them, and :func:`build_study_archive`
#: refuses to build one.
REQUIRED_SOURCES = (
    "Snakefile",
    "workflow/Snakefile",
    "workflow/rules/common.smk",
    "workflow/schemas/config.schema.yaml",
    "config/config.yaml",
    "src/arcmax/__init__.py",
    "src/arcmax/engine.py",
    "pyproject.toml",
    "uv.lock",
)


def missing_sources(names: set[str]) -> list[str]:
    """One line per file of :data:`REQUIRED_SOURCES` absent from a study archive's members
    ``names`` (paths inside the top folder); none for an archive without ``config.yaml``."""
    from arcmax.data.crate import SOURCE_DIR

    if "config.yaml" not in names:
        return []
    return [
        f"{SOURCE_DIR}/{name}: missing; the archive's {SOURCE_DIR}/ cannot run the study "
        "again without it"
        for name in REQUIRED_SOURCES
        if f"{SOURCE_DIR}/{name}" not in names
    ]


def source_files(
    base: str | os.PathLike[str], grid_sheet: str | os.PathLike[str] | None = None
) -> list[Path]:
    """The project's files that an archive holds under ``source/``, so that
    ``cd <study>/source && uv run snakemake --cores 2 --configfile ../config.yaml`` runs the
    archived study again: the root ``Snakefile`` first, then :data:`SOURCE_FOLDERS` (sorted)
    and :data:`SOURCE_FILES` (``README.md`` is the package's readme, which its build needs).
    Those the project does not have are left out.  The study's ``grid_sheet``, when it is a
    file inside ``base`` (a relative path is relative to ``base``, the working directory),
    is added at its place, so that the rerun finds it where the config says; a sheet outside
    the project is not (the rerun then needs it at the same path).
    """
    base = Path(base)
    skip = {"__pycache__", ".pytest_cache", ".ruff_cache"}
    files = [
        path
        for folder in SOURCE_FOLDERS
        for path in sorted(Path(base, folder).rglob("*"))
        if path.is_file() and not skip & set(path.parts) and path.suffix != ".pyc"
    ]
    extra = [Path(base, name) for name in SOURCE_FILES]
    out = [Path(base, "Snakefile"), *files, *(path for path in extra if path.is_file())]
    if grid_sheet is not None:
        sheet = Path(os.path.abspath(Path(base, grid_sheet)))  # links not followed
        inside = sheet.is_relative_to(os.path.abspath(base))
        if inside and sheet.is_file() and sheet not in {Path(os.path.abspath(p)) for p in out}:
            out.append(Path(base, grid_sheet))
    return out


def build_study_archive(
    output: str | os.PathLike[str],
    root: str | os.PathLike[str],
    files: list[str],
    config: Mapping[str, object],
    sources: list[str] | None = None,
    source_root: str | os.PathLike[str] = ".",
    environ: Mapping[str, str] | None = None,
) -> Path:
    """Archive a study as a Workflow Run RO-Crate: results, config, software, workflow source.

    Parameters
    ----------
    output : path
        ``results/<study>.tar.gz``.
    root : path
        ``results/<study>``; the members are the files' paths relative to it, under the top
        folder ``<study>/``, so that ``tar -xzf <study>.tar.gz -C results/`` restores them.
    files : list of path
        Result files under ``root``.
    config : mapping
        The resolved config (:func:`arcmax.study.resolved_config`).
    sources : list of path, optional
        What it takes to run the study again (the root ``Snakefile``, ``workflow/``,
        ``config/``, ``profiles/``, ``src/arcmax/``, ``pyproject.toml``, ``uv.lock``), stored
        under ``source/`` by their path relative to ``source_root``; ValueError when one of
        :data:`REQUIRED_SOURCES` is not among them.
    source_root : path
        The folder of the root ``Snakefile``.
    environ : mapping, optional
        Where ``SOURCE_DATE_EPOCH`` is read (default ``os.environ``; see :mod:`arcmax.data.crate`).

    Notes
    -----
    Besides ``manifest.json`` the archive holds ``ro-crate-metadata.json``
    (:func:`arcmax.data.crate.crate_metadata`), so its top folder is an RO-Crate.
    """
    import yaml

    from arcmax.data.crate import CRATE_METADATA, SOURCE_DIR, crate_metadata, source_date_epoch
    from arcmax.data.datacard import data_card

    root = Path(root)
    members: dict[str, Source] = {}
    results = []
    for path in files:
        name = Path(path).relative_to(root).as_posix()
        members[name] = Path(path)
        results.append(name)
    _check_consistent(config, members)
    software = software_versions()
    members["config.yaml"] = yaml.safe_dump(dict(config), sort_keys=False).encode()
    members["software.json"] = (json.dumps(software, indent=2, sort_keys=True) + "\n").encode()
    members["README.md"] = data_card(config, software).encode()
    for path in sorted(sources or []):
        # By the path as listed, not its target: a link is stored under its own name.
        rel = Path(os.path.relpath(os.path.abspath(path), os.path.abspath(source_root)))
        if rel.parts[:1] == ("..",):
            raise ValueError(f"{path}: a source file outside {source_root}")
        rel = rel.as_posix()
        members[f"{SOURCE_DIR}/{rel}"] = Path(path).read_bytes()
    incomplete = missing_sources(set(members))
    if incomplete:
        raise ValueError(
            f"the workflow's source under {source_root} is incomplete; not archiving:\n  "
            + "\n  ".join(incomplete)
        )
    sheet = config.get("grid_sheet")
    if sheet and f"{SOURCE_DIR}/{PurePosixPath(str(sheet))}" not in members:
        import sys

        print(
            f"arcmax: warning: the grid sheet {sheet} is not archived under {SOURCE_DIR}/ at "
            "the path the config gives (it is outside the project, or the path is absolute): "
            f"a rerun from the archive's {SOURCE_DIR}/ needs it at that path",
            file=sys.stderr,
        )
    digests = {name: file_digest(source) for name, source in members.items()}
    members[CRATE_METADATA] = crate_metadata(
        str(config["study"]),
        members,
        config,
        software,
        results,
        source_date_epoch(environ),
        digests,
    )
    return build_archive(output, str(config["study"]), members, digests)
