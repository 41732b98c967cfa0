"""Which grid points' sweeps a study keeps (the config key ``keep_sweeps``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TypeVar

T = TypeVar("T")


def kept_points(points: Sequence[T], every: int) -> list[T]:
    """The points whose sweeps a study with ``keep_sweeps = every`` keeps.

    Every point for ``every = 1``; for ``every > 1`` those at positions 0, ``every``,
    ``2 every``, ... of ``points`` (the grid's order: that of ``config.yaml``'s
    ``resolved.points`` and of ``maxima.parquet``); none for ``every = 0``.
    """
    if every == 1:
        return list(points)
    if every <= 0:
        return []
    return list(points[::every])
