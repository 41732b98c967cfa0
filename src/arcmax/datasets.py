"""Old home of the study's datasets, now the package :mod:`arcmax.data`.

Kept only while the workflow's scripts and rules and :mod:`arcmax.plots` import these names
from here; each resolves on first use (so the sweep job still imports no pandas).  New code
imports them from their modules in :mod:`arcmax.data`.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

#: Name -> the module of :mod:`arcmax.data` that defines it.
_MOVED = {
    "StudyConsistency": "arcmax.data.consistency",  # workflow/rules/common.smk
    "UNITS": "arcmax.data.columns",  # arcmax.plots.column_unit
    "iter_shards": "arcmax.data.shards",  # workflow/scripts/{collect_maxima,fit_polynomials}.py
    "maxima_table": "arcmax.data.tables",  # workflow/scripts/collect_maxima.py
    "read_points": "arcmax.data.shards",  # workflow/scripts/plot_arc_lengths.py
    "remove_stale_outputs": "arcmax.data.stale",  # workflow/rules/stale.smk
    "write_shard": "arcmax.data.compute",  # workflow/scripts/sweep_shard.py
}


def __getattr__(name: str) -> Any:
    if name in _MOVED:
        return getattr(import_module(_MOVED[name]), name)
    raise AttributeError(f"module 'arcmax.datasets' has no attribute {name!r}")
