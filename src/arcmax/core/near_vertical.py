"""The maximum of the arc length within 1e-3 degrees of the vertical (units ``v0 = g = 1``).

``L`` is even about the vertical, so 90 degrees is always stationary; under strong drag the
maximum lies within 1e-3 degrees of it, or at it.  Where the bracket's argmax is 90 degrees, a
grid in the distance from the vertical (:data:`VERTICAL_GAPS_DEG`, 1e-3 down to 1e-7 degrees)
brackets the maximum and a golden-section search on ``L`` (``xtol = 1e-13`` rad; the slope is
too small there for a difference quotient) refines it, all points at once; ``pi/2`` is
returned when no angle of that grid beats the vertical.  The uncertainty is then the spread of
the angles whose ``L`` is within :data:`L_RESOLUTION` of the maximum (at least
:data:`VERTICAL_FLOOR_DEG`): there the maximum is flatter than double precision resolves
(``docs/explanation/uncertainty.md``).
"""

from __future__ import annotations

import numpy as np

from arcmax.core.objectives import RIGHT_ANGLE, Objective, _pairs, _table

#: Tolerance of the golden-section search near the vertical, radians.
GOLDEN_XTOL = 1e-13
#: Distances from the vertical of the near-vertical grid, degrees (1e-3 down to 1e-7).
VERTICAL_GAPS_DEG = np.logspace(-3, -7, 33)
#: Relative resolution of L between nearby angles: rounding and quadrature noise (measured
#: ~2e-15 near the vertical), with a safety factor.
L_RESOLUTION = 4e-15
#: Distances from the vertical below this are not resolved (the maximum is that flat there).
VERTICAL_FLOOR_DEG = 1e-7
_GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def _near_vertical(objective: Objective, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The maximum of points whose bracket put it at 90 degrees, and its uncertainty.

    A grid in the distance from the vertical brackets it, and a golden-section search on
    ``F`` refines it, all points at once (module notes, step 4).
    """
    gaps = np.radians(np.concatenate([VERTICAL_GAPS_DEG, [0.0]]))
    theta = RIGHT_ANGLE - gaps
    values = _table(objective, idx, theta)
    j = np.argmax(values, axis=1)
    best = np.full(idx.size, RIGHT_ANGLE)
    width = np.empty(idx.size)
    inner = j < len(theta) - 1
    if inner.any():
        jj = j[inner]
        lo, hi = theta[np.maximum(jj - 1, 0)], theta[jj + 1]
        best[inner] = _golden_maximum(objective, idx[inner], lo, hi)
        width[inner] = _flat_width_deg(objective, idx[inner], best[inner])
    # At the vertical itself the angles below it are the grid's own, and those above clip to
    # it (distance 0): the flat width comes from the values in hand.
    top = ~inner
    if top.any():
        f = values[top]
        flat = np.where(f[:, :-1] >= f[:, -1:] * (1.0 - L_RESOLUTION), gaps[:-1], 0.0)
        width[top] = np.degrees(np.maximum(flat.max(axis=1), np.radians(VERTICAL_FLOOR_DEG)))
    return best, width


def _golden_maximum(
    objective: Objective, idx: np.ndarray, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """Golden-section search for the maximum of each unimodal ``F`` on ``[lo, hi]``."""
    a, b = lo.copy(), hi.copy()
    c, d = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
    both = objective(np.concatenate([idx, idx]), np.concatenate([c, d]))
    fc, fd = both[: idx.size].copy(), both[idx.size :].copy()
    active = np.flatnonzero(b - a > GOLDEN_XTOL)
    while active.size:
        left = fc[active] >= fd[active]
        lft, rgt = active[left], active[~left]
        b[lft], d[lft], fd[lft] = d[lft], c[lft], fc[lft]
        c[lft] = b[lft] - _GOLDEN * (b[lft] - a[lft])
        a[rgt], c[rgt], fc[rgt] = c[rgt], d[rgt], fd[rgt]
        d[rgt] = a[rgt] + _GOLDEN * (b[rgt] - a[rgt])
        new = objective(idx[active], np.where(left, c[active], d[active]))
        fc[lft], fd[rgt] = new[left], new[~left]
        active = active[b[active] - a[active] > GOLDEN_XTOL]
    return 0.5 * (a + b)


#: Distances from the vertical grid examined per step of the flat-width search.
_FLAT_CHUNK = 6


def _flat_width_deg(objective: Objective, idx: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """How far from ``theta`` the objective stays within its resolution of ``F(theta)``.

    Angles that close cannot be told apart from the maximum in double precision: this is the
    uncertainty of a maximum found near the vertical (at least :data:`VERTICAL_FLOOR_DEG`).
    The candidates are ``theta -+ d`` for the distances ``d`` of :data:`VERTICAL_GAPS_DEG`, an
    angle beyond the vertical counting as the vertical (distance ``pi/2 - theta``).  The
    largest flat distance is searched from the largest ``d`` down, :data:`_FLAT_CHUNK` at a
    time, stopping for a point at the first chunk with a flat candidate: the same maximum
    as examining them all, with fewer values.
    """
    offsets = np.radians(VERTICAL_GAPS_DEG)  # decreasing
    count = idx.size
    both = _pairs(objective, idx, np.stack([theta, np.full(count, RIGHT_ANGLE)], axis=1))
    level = both[:, 0] * (1.0 - L_RESOLUTION)
    to_top = RIGHT_ANGLE - theta
    # Candidates beyond the vertical all are the vertical, at distance pi/2 - theta.
    clipped = (theta[:, None] + offsets >= RIGHT_ANGLE).any(axis=1)
    width = np.where(clipped & (both[:, 1] >= level), to_top, 0.0)
    pending = np.arange(count)
    for start in range(0, offsets.size, _FLAT_CHUNK):
        if pending.size == 0:
            break
        d = offsets[start : start + _FLAT_CHUNK]
        t = theta[pending, None]
        up = t + d
        # Angles beyond the vertical are taken care of above: evaluate them below it instead.
        inside = up < RIGHT_ANGLE
        f = _pairs(
            objective, idx[pending], np.concatenate([t - d, np.where(inside, up, t - d)], 1)
        )
        ok = f >= level[pending, None]
        ok[:, d.size :] &= inside
        found = np.where(ok, np.concatenate([d, d])[None, :], 0.0).max(axis=1)
        width[pending] = np.maximum(width[pending], found)
        pending = pending[found == 0.0]
    return np.degrees(np.maximum(width, np.radians(VERTICAL_FLOOR_DEG)))
