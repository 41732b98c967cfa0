"""Removing the files of a study folder that the current grid no longer makes."""

from __future__ import annotations

import os
from pathlib import Path

#: Folders of ``results/<study>/`` that hold exactly the current grid's files after a run.
GRID_FOLDERS = ("sweeps", "optima", "figures")


def remove_stale_outputs(root: str | os.PathLike[str], keep: set[str]) -> list[str]:
    """Delete every file under ``root``'s :data:`GRID_FOLDERS` that is not in ``keep``.

    Called after every successful run (``onsuccess`` in ``workflow/rules/stale.smk``), so the
    folders people read (``pandas.read_parquet("results/<s>/sweeps")``) hold exactly the
    current grid: shards of removed models or re-cut shards, files of the old one-folder-per-
    point layout, figures of removed media, and leftovers of interrupted writes.  Empty folders
    are removed too.  Returns the removed paths, sorted (``root``-prefixed like ``keep``).
    """
    root = Path(root)
    wanted = {os.path.normpath(path) for path in keep}
    removed = []
    for folder in GRID_FOLDERS:
        base = root / folder
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*")):
            if (path.is_file() or path.is_symlink()) and os.path.normpath(path) not in wanted:
                path.unlink()
                removed.append(path.as_posix())
        for path in sorted(base.rglob("*"), key=lambda q: len(q.parts), reverse=True):
            if path.is_dir() and not any(path.iterdir()):
                path.rmdir()
    return removed
