"""Which study files made a results folder, so that no run deletes another study's results.

A study writes into ``results/<study>/``, and after every successful run its stale-output
cleanup (:mod:`arcmax.data.stale`) deletes the files that the current grid does not make.
That is right for a study whose own grid changed, and wrong for another study that happens to
carry the same name: it would overwrite and delete results it did not make.  So a folder
records its owner, the study files that made it, in ``logs/<study>/owner.json``
(:func:`owner_record`: beside the study's logs, so that the results folder holds only
results), and a run of other study files into that folder is refused before any job runs
unless it is told to overwrite.

The owner is the list of config files given with ``--configfile`` (``config/config.yaml``
for the default study), as paths relative to the working directory, normalised.  The same
study files with a changed grid are the same study: their own stale outputs are removed as
before.  A folder without a record (made by another tool, unpacked from an archive) belongs to
a run whose config its Parquet files agree with (:class:`~arcmax.data.consistency.
StudyConsistency`); a folder without Parquet files belongs to anyone.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Sequence
from pathlib import Path

#: The file name of a study folder's owner record (:func:`owner_record`).
OWNER_FILE = "owner.json"

#: The Snakemake option that lets a run replace another study's folder.
OVERWRITE_OPTION = "--config overwrite=true"


def owner_of(sources: Sequence[str | os.PathLike[str]]) -> list[str]:
    """The owner of a run's folder: its study files, relative to the working directory."""
    return [os.path.normpath(os.path.relpath(os.path.abspath(path))) for path in sources]


def owner_record(root: str | os.PathLike[str]) -> Path:
    """Where the owner of the study folder ``root`` = ``<dir>/results/<study>`` is recorded:
    ``<dir>/logs/<study>/owner.json``."""
    root = Path(root)
    return root.parent.parent / "logs" / root.name / OWNER_FILE


def read_owner(root: str | os.PathLike[str]) -> list[str] | None:
    """The study files recorded as ``root``'s owner (:func:`owner_record`), or None without a
    record.

    A record that cannot be read as a list of paths counts as a record of an unknown owner
    (an empty list), which no run matches.
    """
    path = owner_record(root)
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError):
        return []
    sources = record.get("sources") if isinstance(record, dict) else None
    if not isinstance(sources, list) or not all(isinstance(s, str) for s in sources):
        return []
    return sources


def has_data(root: str | os.PathLike[str]) -> bool:
    """Whether ``root`` holds any Parquet file (a shard, the maxima or the fits)."""
    root = Path(root)
    return root.is_dir() and next(root.rglob("*.parquet"), None) is not None


def ownership_conflict(
    root: str | os.PathLike[str],
    sources: Sequence[str],
    data_problems: Callable[[], list[str]],
) -> str | None:
    """Why this run may not write into ``root``, or None if it may.

    Parameters
    ----------
    root : path
        The study folder, ``results/<study>``.
    sources : sequence of str
        This run's owner (:func:`owner_of` of its study files).
    data_problems : callable
        Lists the disagreements between the folder's Parquet files and this run's config
        (called only for a folder with data and no record).

    Returns
    -------
    str or None
        One line naming the folder and its owner, without the advice on how to proceed.
    """
    if not has_data(root):
        return None  # whatever the record says: nothing there to lose
    recorded = read_owner(root)
    where = Path(root).as_posix()
    if recorded is not None:
        if recorded == list(sources):
            return None
        made_by = ", ".join(recorded) if recorded else "unknown study files"
        return f"{where} holds the results of {made_by}, not of {', '.join(sources)}"
    problems = data_problems()
    if not problems:
        return None
    more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
    return f"{where} holds results of another grid: {problems[0]}{more}"


def claim(root: str | os.PathLike[str], sources: Sequence[str]) -> None:
    """Record ``sources`` as the owner of ``root`` (:func:`owner_record`), atomically."""
    path = owner_record(root)
    path.parent.mkdir(parents=True, exist_ok=True)
    if read_owner(root) == list(sources):
        return
    text = json.dumps({"sources": list(sources)}, indent=1) + "\n"
    partial = path.with_name(f"{path.name}.{os.getpid()}.partial")
    partial.write_text(text, encoding="utf-8")
    os.replace(partial, path)


def study_of_target(path: str | os.PathLike[str]) -> str | None:
    """The study whose results ``path`` names: ``results/<study>/...`` or
    ``results/<study>.tar.gz`` (relative to the working directory); None for any other path.
    """
    parts = Path(os.path.normpath(os.path.relpath(os.path.abspath(path)))).parts
    if len(parts) < 2 or parts[0] != "results":
        return None
    if len(parts) == 2:
        return parts[1][: -len(".tar.gz")] if parts[1].endswith(".tar.gz") else None
    return parts[1]


#: Snakemake options whose values are paths of the run's set-up, never its targets: the
#: config and study files, the working directory, the Snakefile, the profiles.
_SETUP_OPTIONS = frozenset(
    {
        "--configfile",
        "--configfiles",
        "-d",
        "--directory",
        "-s",
        "--snakefile",
        "--profile",
        "--workflow-profile",
    }
)


def command_line_paths(argv: Sequence[str]) -> list[str]:
    """The paths of a Snakemake command line that it may write: targets and ``--report``.

    Snakemake hands the targets to the DAG and the report's path to its report plugin only
    after the workflow is read, so the main process's command line is where the workflow can
    see them.  Every word is taken, except option names and the values of the set-up options
    (:data:`_SETUP_OPTIONS`; ``--configfile`` takes every word up to the next option).
    """
    out = []
    skipping = False
    for arg in argv[1:]:
        if arg.startswith("-"):
            name, _, value = arg.partition("=")
            skipping = name in _SETUP_OPTIONS and not value
            if name == "--report" and value:
                out.append(value)
            continue
        if not skipping:
            out.append(arg)
    return out


def foreign_target(targets: Sequence[str], study: str) -> tuple[str, str] | None:
    """The first of ``targets`` under another study's results, with that study's name."""
    for target in targets:
        other = study_of_target(target)
        if other is not None and other != study:
            return target, other
    return None
