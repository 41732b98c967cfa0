"""A study's archive: its results, config, software and workflow source as one RO-Crate.

:func:`build_study_archive` gathers the members (the results under ``results/<study>/``, the
resolved ``config.yaml``, ``software.json``, the data card ``README.md``, and under
``source/`` what it takes to run the study again, :func:`source_files`), refuses data that
disagree with the config and a source that could not run the study, adds the crate's
``ro-crate-metadata.json`` (:mod:`arcmax.data.crate`) and writes the deterministic container
(:mod:`arcmax.data.container`).  :mod:`arcmax.data.verify` checks the result.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path, PurePosixPath

from arcmax.data.build_time import source_date_epoch
from arcmax.data.container import Source, build_archive, file_digest
from arcmax.data.crate import CRATE_METADATA, SOURCE_DIR, crate_metadata


def _check_consistent(config: Mapping[str, object], members: Mapping[str, object]) -> None:
    """Refuse to archive data that disagree with the config (ValueError naming each file)."""
    from arcmax import __version__
    from arcmax.data.consistency import StudyConsistency

    # The data must agree with the config, and every shard must decode.
    check = StudyConsistency(config, __version__, read_data=True)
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
#: config, the package and its project file and lock.  The verifier
#: (:func:`arcmax.data.verify.verify_archive`) refuses a study archive (one with
#: ``config.yaml``) without them, and :func:`build_study_archive` refuses to build one.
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
    _add_sources(members, sources or [], source_root, config.get("grid_sheet"))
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


def _add_sources(
    members: dict[str, Source],
    sources: list[str],
    source_root: str | os.PathLike[str],
    sheet: object,
) -> None:
    """Add the workflow's source under ``source/``; refuse one that cannot run the study
    again, and warn when the grid ``sheet`` is not at the path the config gives."""
    for path in sorted(sources):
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
    if sheet and f"{SOURCE_DIR}/{PurePosixPath(str(sheet))}" not in members:
        import sys

        print(
            f"arcmax: warning: the grid sheet {sheet} is not archived under {SOURCE_DIR}/ at "
            "the path the config gives (it is outside the project, or the path is absolute): "
            f"a rerun from the archive's {SOURCE_DIR}/ needs it at that path",
            file=sys.stderr,
        )
