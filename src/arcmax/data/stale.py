"""Removing the files of a study folder that the current grid no longer makes."""

from __future__ import annotations

import os
from pathlib import Path

from arcmax.io import is_partial

#: Folders of ``results/<study>/`` that hold exactly the current grid's files after a run.
GRID_FOLDERS = ("sweeps", "optima", "figures")


def stale_outputs(root: str | os.PathLike[str], keep: set[str]) -> list[str]:
    """Every file under ``root``'s :data:`GRID_FOLDERS` that is not in ``keep``, sorted.

    Paths are ``root``-prefixed like ``keep``: shards of removed models or re-cut shards,
    files of the old one-folder-per-point layout, figures of removed media, leftovers of
    and any file put there by hand.  Listing only: nothing is deleted.  A file that
    :func:`arcmax.io.atomic_output` is writing (``.<name>.<random>.tmp``) is never listed:
    the cleanup rule runs beside other jobs, and Snakemake reads the workflow again for it,
    so a writer's temporary file may be there at that moment.
    """
    root = Path(root)
    wanted = {os.path.normpath(path) for path in keep}
    found = []
    for folder in GRID_FOLDERS:
        base = root / folder
        if base.is_dir():
            found += [
                path.as_posix()
                for path in base.rglob("*")
                if (path.is_file() or path.is_symlink())
                and os.path.normpath(path) not in wanted
                and not is_partial(path)
            ]
    return sorted(found)


def stale_key(stale: list[str]) -> str:
    """A short name for a list of stale files: ``none`` for none, else 16 hex digits of its
    SHA-256 (the workflow's ``remove_stale_outputs`` rule names its output by it)."""
    import hashlib

    if not stale:
        return "none"
    return hashlib.sha256("\n".join(stale).encode()).hexdigest()[:16]


def remove_stale_outputs(
    root: str | os.PathLike[str], keep: set[str], listed: list[str] | None = None
) -> list[str]:
    """Delete the :func:`stale_outputs` of ``root`` (only those in ``listed``, if given).

    Run by the workflow's ``remove_stale_outputs`` rule (``workflow/rules/stale.smk``), so the
    folders people read (``pandas.read_parquet("results/<s>/sweeps")``) hold exactly the
    current grid.  ``listed`` is what the workflow found when it read the study; a file is
    deleted only if it is still not an output of the grid.  The folders that the removals
    leave empty are removed too, up to the grid folder (no other folder: a job may have just
    made one to write into).  Returns the removed paths, sorted.
    """
    root = Path(root)
    stale = set(stale_outputs(root, keep))
    removed = sorted(stale if listed is None else stale & set(listed))
    bases = {(root / folder).resolve() for folder in GRID_FOLDERS}
    for path in removed:
        Path(path).unlink(missing_ok=True)
        parent = Path(path).parent
        while parent.resolve() not in bases and parent.resolve() != root.resolve():
            try:
                parent.rmdir()  # only if empty
            except OSError:
                break
            parent = parent.parent
    return removed
