"""The maximising launch angle of many points at once (units ``v0 = g = 1``).

For points ``i = 0..N-1`` of one drag law, each with its own drag number ``beta_i``, find the
angle ``theta*_i`` in ``(0, pi/2]`` that maximises an objective ``F_i(theta)`` (the arc length
``L`` or the range ``R``), and how well it is determined.  The objective is a function
``objective(index, theta)`` of two 1-D arrays: the values ``F_index[k](theta[k])``.  Every stage
works on arrays over points; no stage loops over points in Python.

1. **Bracket.**  ``F`` is unimodal on ``(0, pi/2)``: the argmax ``k`` of its values on a grid
   brackets the maximum between ``theta_(k-1)`` and ``theta_(k+1)``.  The grid is the
   objective's own (:data:`~arcmax.core.objectives.OBJECTIVES`, searched in two passes,
   :func:`_bracket_table`), or the caller's sweep joined with the objective's end angles
   (evaluated only where the sweep's maximum is at its edge).
2. **Root.**  ``theta*`` is the root of the slope ``F'`` (the five-point central difference
   of :func:`~arcmax.core.objectives.slope`, step ``h = min(1e-3, (pi/2 - theta)/16, f
   theta)``), by :func:`arcmax.core.roots.brent_many` (``xtol = rtol = 1e-14``), in a tight
   bracket round the stationary point of the quartic through the five grid values round
   ``theta_k`` when the slope changes sign there, else in the half of the grid bracket with
   the sign change (:mod:`arcmax.core.bracket`).  Solving ``F' = 0`` rather than maximising
   ``F`` keeps the angle's full precision: ``F`` alone pins it only to the square root of its
   own.
3. **Polish and uncertainty** (:func:`_polish`, seven more values).  ``D(2h) - D(h) = 15 C
   h^4`` measures the difference's truncation error and one Newton step removes it
   (Richardson).  The uncertainty is ``(N eps F / h + |D(2h)| / 15) / |F''|`` degrees, ``N``
   a measured bound on the engine's noise (``ObjectiveSpec.noise_ulps``: 128 for the arc
   length, whose error against 40-digit mpmath optima at 27 points of every model is at most
   0.39 of it; 16 for the range, at most 0.16 of it against linear drag's closed form).  Where
   ``F''`` is not resolved the uncertainty is the flat width of step 4.
4. **Near the vertical** (arc length only; :mod:`arcmax.core.near_vertical`): where the
   argmax is 90 degrees a golden-section search on ``L`` over a grid in the distance from
   the vertical (1e-3 to 1e-7 degrees) finds the maximum.

Accuracy: ``theta*`` within 1e-5 degrees (in practice ~1e-9) wherever the objective's values
are accurate to ~1e-13 relative, as the engine's are; the reported uncertainty exceeds 1e-5
degrees only where the arc length's maximum is flatter than double precision resolves (near
the vertical under strong drag), and for the range under very strong drag (~2e-9 degrees at
``beta = 1e3``, ~5e-7 at ``1e6``).  The tests check that the batched steps give the angles and
uncertainties of the same steps run point by point (``tests/references/optimum_reference.py``).
Cost per point with the caller's sweep: 8 values for the bracket's slopes, 4 per Brent step
(5 to 8 steps) and 7 for the polish; without it 44 or 45 grid values on top.  The derivation
and the checks: ``docs/explanation/numerics.md`` and ``docs/explanation/uncertainty.md``.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.bracket import _grid_bracket, _vertex_estimate
from arcmax.core.near_vertical import _flat_width_deg, _near_vertical
from arcmax.core.objectives import (
    _EPS,
    OBJECTIVES,
    RIGHT_ANGLE,
    Objective,
    ObjectiveSpec,
    _pairs,
    _table,
    diff_step,
    slope,
)
from arcmax.core.roots import brent_many

#: Tolerances of the root of the slope (absolute and relative, radians).
ROOT_XTOL = 1e-14
ROOT_RTOL = 1e-14


def maximise(
    objective: Objective,
    size: int,
    kind: str = "arc_length",
    *,
    theta: np.ndarray | None = None,
    values: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The maximiser of ``objective`` for ``size`` points, and its uncertainty in degrees.

    Parameters
    ----------
    objective : callable
        ``objective(index, theta)`` -> values of points ``index`` at angles ``theta``
        (radians, in ``(0, pi/2]``), 1-D arrays of one length; dimensionless.
    size : int
        Number of points.
    kind : {"arc_length", "range"}
        Which objective it is (:data:`OBJECTIVES`): its bracket grid and whether the
        near-vertical branch applies.
    theta : numpy.ndarray, optional
        Angles of a sweep already computed for every point (1-D, radians, in ``(0, pi/2]``).
    values : numpy.ndarray, optional
        The objective on those angles, shape ``(size, len(theta))``, in the same units as
        ``objective`` returns.  With ``theta``, these bracket the maximum in place of the
        built-in grid (see the module notes).

    Returns
    -------
    theta_star : numpy.ndarray
        Maximising angles, radians.
    uncertainty_deg : numpy.ndarray
        How far the true maximum may lie from ``theta_star``, degrees (module notes).
    """
    spec = OBJECTIVES[kind]
    everyone = np.arange(size)
    if theta is None:
        grid = spec.grid
        table = _bracket_table(objective, everyone, grid)
    else:
        grid, table = _sweep_table(objective, spec, theta, values)
    theta_star = np.empty(size)
    uncertainty = np.empty(size)
    k = np.argmax(table, axis=1)
    last = len(grid) - 1
    vertical = (k == last) if spec.even else np.zeros(size, dtype=bool)
    if not spec.even:
        k = np.minimum(k, last - 1)
    if vertical.any():
        idx = everyone[vertical]
        theta_star[idx], uncertainty[idx] = _near_vertical(objective, idx)
    idx = everyone[~vertical]
    if idx.size:
        root, ok = _interior_root(
            objective,
            idx,
            grid,
            k[idx],
            spec.step_fraction,
            strict=theta is None,
            table=table[idx],
        )
        if not ok.all():  # a caller's bracket without a sign change: bracket those afresh
            again = idx[~ok]
            sub = lambda i, t: objective(again[i], t)  # noqa: E731
            theta_star[again], uncertainty[again] = maximise(sub, again.size, kind)
            idx, root = idx[ok], root[ok]
        theta_star[idx], uncertainty[idx] = _polish(
            objective, idx, root, spec.step_fraction, spec.noise_ulps
        )
        # Where the second difference does not resolve the curvature (a maximum flatter than
        # double precision, next to the vertical) its uncertainty would be unbounded: the
        # spread of angles that double precision cannot tell from the maximum bounds it, as
        # for a maximum found by the near-vertical branch.
        flat = idx[~np.isfinite(uncertainty[idx])]
        if flat.size:
            uncertainty[flat] = _flat_width_deg(objective, flat, theta_star[flat])
    return theta_star, uncertainty


def _sweep_table(
    objective: Objective, spec: ObjectiveSpec, theta: np.ndarray, values: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The bracket grid and table of a caller's sweep: its angles inside the objective's
    window joined with the end angles, the ends evaluated where they can hold the maximum."""
    lo, hi = spec.window
    angles, first = np.unique(np.asarray(theta, dtype=float), return_index=True)
    keep = (angles > lo) & (angles < hi)
    grid = np.concatenate([angles[keep], spec.ends])
    order = np.argsort(grid, kind="stable")
    grid = grid[order]
    given = np.asarray(values, dtype=float)[:, first[keep]]
    size = given.shape[0]
    # The ends lie outside the window, so a maximum of the sweep strictly inside its kept
    # angles has sweep angles on both sides and, F being unimodal, beats every end: the
    # ends are evaluated only for the points whose sweep maximum is at an edge.
    best = np.argmax(given, axis=1) if given.shape[1] else np.zeros(size, dtype=int)
    edge = np.arange(size)[(best == 0) | (best >= given.shape[1] - 1)]
    ends = np.full((size, spec.ends.size), -np.inf)
    if edge.size:
        ends[edge] = _table(objective, edge, spec.ends)
    return grid, np.concatenate([given, ends], axis=1)[:, order]


#: The built-in grid is searched in two passes (:func:`_bracket_table`): every this-many-th
#: of its angles first (4 degrees apart on its 0.5-degree lattice), ...
_COARSE_STRIDE = 8
#: ... then, for each point, this many grid angles around the best of those.
_WINDOW = 2 * _COARSE_STRIDE + 4


def _bracket_table(objective: Objective, index: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """The objective of each point of ``index`` on the angles of ``grid`` that can hold its
    maximum, ``-inf`` on the others; 2-D, as :func:`_table` but for fewer values.

    ``F`` is unimodal, so the argmax of its values on the whole grid lies strictly between the
    two neighbours of the best of every :data:`_COARSE_STRIDE`-th grid angle (and the last, 90
    degrees).  The second pass evaluates the :data:`_WINDOW` grid angles from two before the
    lower neighbour on, up to the one after the upper neighbour: they hold that argmax,
    strictly between the neighbours, and the two angles on each side of it that
    :func:`_vertex_estimate` takes, and the neighbours themselves, should the second pass's
    values (which may differ in their last bits from the first's) put the argmax there (a
    missing value round it then only sends the point to the grid bracket of
    :func:`_grid_bracket`).  The argmax, and so the bracket, is the whole grid's
    (``tests/test_optimum_batched.py`` checks every cell of both grids), except where two grid
    values tie to their last bit, which the engine may round differently in batches of other
    sizes: near the vertical under strong drag, 89.999 against 90 degrees, 14 single-point
    optima of 324 near such ties move, each within its uncertainty (up to 4.2e-5 degrees,
    0.56 of it).  44 values a point instead of 185 (arc length), 45 instead of 192
    (range).
    """
    size = grid.size
    if size < 2 * _WINDOW:
        return _table(objective, index, grid)
    coarse = np.unique(np.r_[np.arange(0, size, _COARSE_STRIDE), size - 1])
    best = np.argmax(_table(objective, index, grid[coarse]), axis=1)
    start = np.clip(coarse[np.maximum(best - 1, 0)] - 2, 0, size - _WINDOW)
    cols = start[:, None] + np.arange(_WINDOW)
    table = np.full((index.size, size), -np.inf)
    table[np.arange(index.size)[:, None], cols] = _pairs(objective, index, grid[cols])
    return table


def _interior_root(
    objective: Objective,
    idx: np.ndarray,
    grid: np.ndarray,
    k: np.ndarray,
    fraction: float,
    *,
    strict: bool,
    table: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The roots of the slope next to each point's best grid angle ``grid[k]``.

    With the grid values ``table`` (rows for ``idx``), a point whose five values around
    ``grid[k]`` are known is first bracketed tightly around the stationary point of their
    quartic interpolant (:func:`_vertex_estimate`), which leaves Brent's method fewer
    steps; a point whose tight bracket does not change sign is bracketed on the grid.
    Returns the roots and a mask of the points whose bracket changed sign; with ``strict``
    a bracket without a sign change is an error (the built-in grid), otherwise the caller
    brackets those points again.
    """
    lo, hi = np.empty(idx.size), np.empty(idx.size)
    fa, fb = np.empty(idx.size), np.empty(idx.size)
    loose = np.ones(idx.size, dtype=bool)
    if table is not None:
        est, delta = _vertex_estimate(grid, table, k)
        tight = np.flatnonzero(np.isfinite(est))
        if tight.size:
            a, b = est[tight] - delta[tight], est[tight] + delta[tight]
            both = slope(objective, np.tile(idx[tight], 2), np.concatenate([a, b]), fraction)
            sa, sb = both[: tight.size], both[tight.size :]
            held = (sa > 0) & (sb < 0)
            t = tight[held]
            lo[t], hi[t], fa[t], fb[t] = a[held], b[held], sa[held], sb[held]
            loose[t] = False
    rest = np.flatnonzero(loose)
    if rest.size:
        lo[rest], hi[rest], fa[rest], fb[rest] = _grid_bracket(
            objective, idx[rest], grid, k[rest], fraction
        )
    ok = (fa == 0.0) | (fb == 0.0) | ((fa > 0) != (fb > 0))
    if strict and not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        raise RuntimeError(
            f"the slope does not change sign on [{lo[i]!r}, {hi[i]!r}] rad (point {idx[i]}): "
            "the objective is not unimodal there"
        )
    root = np.full(idx.size, np.nan)
    good = np.flatnonzero(ok)
    if good.size:
        root[good] = brent_many(
            lambda i, t: slope(objective, idx[good[i]], t, fraction),
            lo[good],
            hi[good],
            fa[good],
            fb[good],
            xtol=ROOT_XTOL,
            rtol=ROOT_RTOL,
        )
    return root, ok


def _polish(
    objective: Objective, idx: np.ndarray, root: np.ndarray, fraction: float, noise_ulps: float
) -> tuple[np.ndarray, np.ndarray]:
    """The roots corrected for the difference's truncation error, and their uncertainty.

    The five-point difference ``D(h) = F' + C h^4 + O(h^6)`` vanishes at ``root``, so there
    ``F' = -C h^4``, and the same difference at twice the step measures it:
    ``D(2h) - D(h) = 15 C h^4``.  One Newton step on ``F'`` moves the root by
    ``D(2h) / (15 F'')`` (Richardson's extrapolation: error ``O(h^6)``).  The uncertainty in
    degrees is ``(noise_ulps eps F / h + |D(2h)| / 15) / |F''|``: the engine's noise in the
    slope, plus the whole correction, kept as a bound on what it may have left.  Where
    ``|D(2h)|`` is within its own noise (3/4 of the slope's noise bound) there is no
    truncation to measure: the root stays and the uncertainty is the noise term.  Seven
    values a point (``root + h {-4, -2, -1, 0, 1, 2, 4}``).
    """
    h = diff_step(root, fraction)
    f = _pairs(
        objective,
        idx,
        root[:, None] + h[:, None] * np.array([-4.0, -2.0, -1.0, 0.0, 1.0, 2.0, 4.0]),
    )
    second = (f[:, 2] - 2.0 * f[:, 3] + f[:, 4]) / h**2
    noise = noise_ulps * _EPS * f[:, 3] / h
    twice = (f[:, 0] - 8.0 * f[:, 1] + 8.0 * f[:, 5] - f[:, 6]) / (24.0 * h)
    # D(2h) carries up to 3/4 of D(h)'s noise bound (its weights sum to 18/24, against
    # 18/12): only what stands above that is truncation.  Below it nothing is corrected and
    # the uncertainty is the noise term alone, so away from the vertical the roots and
    # uncertainties are those of the difference at h, independent of the last bits.
    measured = np.where(np.abs(twice) > 0.75 * noise, twice, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        shift = np.where(second < 0, measured / (15.0 * second), 0.0)
        uncertainty = np.where(
            second < 0, np.degrees((noise + np.abs(measured) / 15.0) / np.abs(second)), np.inf
        )
    # Never past the vertical, nor further than the difference's own reach (h).
    polished = np.clip(root + np.clip(shift, -h, h), 0.0, RIGHT_ANGLE)
    return polished, uncertainty
