"""Brackets of the slope's root for the optimiser (:mod:`arcmax.core.optimize`): the half of
the grid bracket where the slope changes sign (:func:`_grid_bracket`), and a tight bracket
round the stationary point of the quartic through the five grid values round the best
(:func:`_vertex_estimate`), which leaves Brent's method fewer steps."""

from __future__ import annotations

import numpy as np

from arcmax.core.objectives import RIGHT_ANGLE, Objective, slope


def _grid_bracket(
    objective: Objective, idx: np.ndarray, grid: np.ndarray, k: np.ndarray, fraction: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The half of ``[grid[k-1], grid[k+1]]`` where the slope changes sign, and its slopes."""
    at = grid[k]
    s_at = slope(objective, idx, at, fraction)
    rising = s_at > 0
    lo = np.where(rising, at, np.where(k > 0, grid[np.maximum(k - 1, 0)], 0.5 * at))
    hi = np.where(rising, grid[np.minimum(k + 1, len(grid) - 1)], at)
    # The far end's slope; at the vertical dL/dtheta vanishes by symmetry, so step back from
    # it (towards lo, halving the distance) to where the slope is negative.
    far = np.where(rising, hi, lo)
    s_far = np.empty(idx.size)
    top = rising & (hi >= RIGHT_ANGLE)
    rest = ~top
    if rest.any():
        s_far[rest] = slope(objective, idx[rest], far[rest], fraction)
    searching = np.flatnonzero(top)
    for j in range(1, 60):
        if searching.size == 0:
            break
        trial = lo[searching] + (RIGHT_ANGLE - lo[searching]) * (1.0 - 0.5**j)
        hi[searching] = trial
        s_far[searching] = slope(objective, idx[searching], trial, fraction)
        searching = searching[s_far[searching] >= 0]
    return lo, hi, np.where(rising, s_at, s_far), np.where(rising, s_far, s_at)


#: The tight bracket's half-width is this many times the estimate's error (the distance
#: between the quartic and the cubic interpolants' stationary points) ...
_ESTIMATE_SAFETY = 8.0
#: ... and at least this, relative to the angle: above the slope's noise (~1e-11 rad).
_ESTIMATE_FLOOR = 1e-9


def _vertex_estimate(
    grid: np.ndarray, table: np.ndarray, k: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """A guess of each maximiser from the grid values around ``grid[k]``, and its margin.

    The stationary point of the quartic through the five values ``k-2 .. k+2`` (Newton's
    method on the interpolant's derivative from the parabola's vertex), and a half-width
    ``delta``: :data:`_ESTIMATE_SAFETY` times its distance from the cubic's through the four
    values nearest it, at least :data:`_ESTIMATE_FLOOR` times the angle.  The guess only
    places a bracket, which the caller checks by the slope's sign: no accuracy rests on
    it.  NaN where the five values are not all finite or ``[guess - delta, guess + delta]``
    leaves ``(grid[k-1], grid[k+1])`` or reaches the vertical.
    """
    est = np.full(k.size, np.nan)
    delta = np.full(k.size, np.nan)
    inner = np.flatnonzero((k >= 2) & (k <= grid.size - 3))
    if inner.size == 0:
        return est, delta
    kk = inner[:, None]
    cols = k[inner, None] + np.arange(-2, 3)
    x0 = grid[k[inner]]
    scale = 0.5 * (grid[k[inner] + 1] - grid[k[inner] - 1])
    x = (grid[cols] - x0[:, None]) / scale[:, None]
    y = table[kk, cols]
    fine = np.isfinite(y).all(axis=1)
    x, y = x[fine], y[fine] - y[fine, 2:3]
    inner, x0, scale = inner[fine], x0[fine], scale[fine]

    def stationary(xs: np.ndarray, ys: np.ndarray, start: np.ndarray) -> np.ndarray:
        """Newton on the derivative of the interpolant through ``(xs, ys)`` (rows)."""
        deg = xs.shape[1]
        c = np.linalg.solve(xs[:, :, None] ** np.arange(deg), ys[:, :, None])[:, :, 0]
        u = start.copy()
        m = np.arange(1, deg)
        with np.errstate(all="ignore"):
            for _ in range(8):
                d1 = (c[:, 1:] * m * u[:, None] ** (m - 1)).sum(axis=1)
                d2 = (c[:, 2:] * m[1:] * (m[1:] - 1) * u[:, None] ** (m[1:] - 2)).sum(axis=1)
                u = u - d1 / d2
        return u

    # The parabola through k-1, k, k+1 starts Newton's method.
    xm, ym = x[:, 1:4], y[:, 1:4]
    with np.errstate(all="ignore"):
        a2 = (
            (ym[:, 2] - ym[:, 1]) / (xm[:, 2] - xm[:, 1])
            - (ym[:, 1] - ym[:, 0]) / (xm[:, 1] - xm[:, 0])
        ) / (xm[:, 2] - xm[:, 0])
        a1 = (ym[:, 2] - ym[:, 0]) / (xm[:, 2] - xm[:, 0]) - a2 * (xm[:, 2] + xm[:, 0])
        start = np.clip(-a1 / (2.0 * a2), -1.0, 1.0)
    start = np.where(np.isfinite(start), start, 0.0)
    u4 = stationary(x, y, start)
    right = u4 > 0.0  # the cubic through the four values nearest the guess
    x3 = np.where(right[:, None], x[:, 1:], x[:, :4])
    y3 = np.where(right[:, None], y[:, 1:], y[:, :4])
    u3 = stationary(x3, y3, u4)
    guess = x0 + scale * u4
    half = np.maximum(_ESTIMATE_SAFETY * scale * np.abs(u4 - u3), _ESTIMATE_FLOOR * x0)
    lo_ok = guess - half > grid[k[inner] - 1]
    hi_ok = (guess + half < grid[k[inner] + 1]) & (guess + half < RIGHT_ANGLE)
    use = np.isfinite(guess) & np.isfinite(half) & lo_ok & hi_ok
    est[inner[use]] = guess[use]
    delta[inner[use]] = half[use]
    return est, delta
