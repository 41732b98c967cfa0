"""The maximising launch angle of many points at once (units ``v0 = g = 1``).

For points ``i = 0..N-1`` of one drag law, each with its own drag number ``beta_i``, find the
angle ``theta*_i`` in ``(0, pi/2]`` that maximises an objective ``F_i(theta)`` (the arc length
``L`` or the range ``R``), and how well it is determined.  The objective is a function
``objective(index, theta)`` of two 1-D arrays: the values ``F_index[k](theta[k])``.  Every stage
works on arrays over points; no stage loops over points in Python.

Method
------
1. **Bracket.**  ``F`` is evaluated on a grid of angles shared by all points: the built-in
   grid of the objective (:data:`OBJECTIVES`; in two passes, 44 or 45 values a point: every 8th
   angle, then the 20 around the best of those, which hold the whole grid's argmax because
   ``F`` is unimodal), or the caller's own sweep angles and values, joined with the
   objective's *end* angles (the grid's extreme and near-vertical points, evaluated here,
   but only for the points whose sweep maximum is at the edge of the sweep's angles:
   elsewhere unimodality puts every end below it).  Its argmax ``k`` brackets the maximum
   between the neighbours ``theta_(k-1), theta_(k+1)``: ``F`` is unimodal on ``(0, pi/2)``.
2. **Root.**  ``theta*`` is the root of the slope, by the five-point central difference

   .. math::

       F'(\\theta) \\approx \\frac{F(\\theta-2h) - 8F(\\theta-h)
                                + 8F(\\theta+h) - F(\\theta+2h)}{12h},
       \\qquad h = \\min(10^{-3}, (\\pi/2-\\theta)/16, f\\theta),

   with ``f = 1/4`` for the arc length and ``1e-3`` for the range (:data:`OBJECTIVES`), whose
   truncation error ``O(h^4 F^{(5)})`` and rounding error ``O(\\epsilon F/h)`` are both ~1e-13
   relative away from the vertical, so the root is found to ~1e-12 rad.  Near the vertical
   ``L`` is not analytic (it goes as ``delta^2 ln delta`` in ``delta = pi/2 - theta``) and
   the truncation error grows as ``(h/delta)^4``: step 3 measures and removes it.  Where
   the five grid values around ``theta_k`` are known, the stationary point of their quartic
   interpolant (off by ~1e-7
   relative on a 0.5-degree grid) is bracketed first, within a margin of 8 times its
   distance from the cubic's: if the slope changes sign there, that bracket is solved.
   Otherwise the slope at ``theta_k`` picks the half of the grid bracket with the sign
   change.  Either way :func:`arcmax.core.roots.brent_many` (Brent's
   method, every point advanced at once, ``xtol = rtol = 1e-14``) solves it.  Where the sign
   check of a caller-supplied bracket fails, that point is bracketed again on the built-in grid.
   Solving ``F' = 0`` rather than maximising ``F`` keeps the angle's full precision: the
   maximum is flat, and ``F`` alone pins it only to the square root of its own precision.
3. **Polish and uncertainty** of an interior root (seven more values).  The difference at
   twice the step measures the truncation error, ``D(2h) - D(h) = 15 C h^4``, and one
   Newton step removes it (Richardson's extrapolation, :func:`_polish`).  The uncertainty
   is a slope error of ``N eps F / h`` plus that whole correction, over the curvature,
   ``(N eps F / h + |D(2h)| / 15) / |F''|``, reported in degrees, with ``N`` a
   measured bound on the engine's noise in ``F`` between nearby angles
   (``ObjectiveSpec.noise_ulps``).  Arc length: ``N = 128``; against a 40-digit mpmath
   ``theta*`` at 27 resolved points of every model the error is at most 0.39 times the
   uncertainty (``N = 16`` would not bound it: the error reaches 3.1 times that
   uncertainty for quadratic drag at ``beta = 800``; the worst four are
   ``tests/test_uncertainty.py``).  Range: ``N = 16``; against the closed form of linear
   drag (Lambert W) at 60 drag numbers from 0.01 to 1000, the error is at most 0.16 times
   the uncertainty.  Near the vertical (linear drag at ``beta`` 4.5-24, against the root of
   ``dL/dtheta`` from its closed-form velocity) the errors are below 5e-7 degrees, inside
   the reported uncertainty.  Where the second difference is not negative (its noise, at a
   maximum flatter than double precision resolves, next to the vertical) the uncertainty is
   the flat width of step 4 instead, so it is always bounded.
4. **Near the vertical** (arc length only).  ``L`` is even about the vertical, so 90 degrees is
   always stationary; under strong drag the maximum lies within 1e-3 degrees of it, or at it.
   Where the bracket's argmax is 90 degrees, a grid in the distance from the vertical
   (:data:`VERTICAL_GAPS_DEG`, 1e-3 down to 1e-7 degrees) brackets the maximum and a
   golden-section search on ``L`` (``xtol = 1e-13`` rad; the slope is too small there for a
   difference quotient) refines it, all points at once; ``pi/2`` is returned when no angle of
   that grid beats the vertical.  The uncertainty is then the spread of the angles whose ``L``
   is within :data:`L_RESOLUTION` of the maximum (at least :data:`VERTICAL_FLOOR_DEG`): there
   the maximum is flatter than double precision resolves.

Accuracy: ``theta*`` within 1e-5 degrees (in practice ~1e-9) wherever the objective's values
are accurate to ~1e-13 relative, as the engine's are; the reported uncertainty exceeds 1e-5
degrees only where the arc length's maximum is flatter than double precision resolves (near
the vertical under strong drag).  The algorithm runs on arrays of points; the tests check that
it gives the same angles and uncertainties as the same steps run point by point
(``tests/references/optimum_reference.py``).  The range's maximum
flattens under very strong drag (the range tends to ``1/beta`` whatever the angle), and its
reported uncertainty grows with it: ~2e-9 degrees at ``beta = 1e3``, ~5e-7 at ``1e6``.

Cost per point: with the caller's sweep for bracketing, the end angles (7 for the arc length,
14 for the range; none where the sweep's maximum is inside its angles), 8 values for the
bracket's slopes, 4 per Brent step (about 8 steps from a grid bracket, 5 to 6 from the
quartic's) and 7 for the polish and the uncertainty; without it, 44 or 45 values of the built-in
grid (185 or 192 angles) on top.  A point whose maximum is near the vertical costs instead
34 values for the vertical grid, about 40 golden-section steps of one value and 2 to 68
values for the flat width.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from arcmax.core.roots import brent_many

#: ``objective(index, theta)``: the objective of points ``index`` at angles ``theta``.
Objective = Callable[[np.ndarray, np.ndarray], np.ndarray]

#: Largest step of the five-point central difference, radians: truncation error
#: O(h^4 F^(5)) ~ 1e-13 and rounding error O(eps F / h) ~ 1e-13 relative at this step.
DIFF_STEP = 1e-3
#: The difference step is at most this fraction of the distance from the vertical.  There
#: ``L`` is not analytic (it goes as ``delta^2 ln delta`` in ``delta = pi/2 - theta``): the
#: Taylor series about ``theta`` reaches only ``delta``, and the difference's truncation error
#: grows as ``(h / delta)^4``.  With a 16th and the truncation correction of
#: :func:`_polish`, linear drag's optimum at ``beta = 12`` is 5e-9 degrees from the closed
#: form (a quarter would leave 5.8e-5 degrees, far outside the uncertainty).  A smaller step costs
#: resolution where the noise term dominates, the last 1e-3 degrees before the vertical.
VERTICAL_STEP = 1.0 / 16.0
#: Tolerances of the root of the slope (absolute and relative, radians).
ROOT_XTOL = 1e-14
ROOT_RTOL = 1e-14
#: Tolerance of the golden-section search near the vertical, radians.
GOLDEN_XTOL = 1e-13
#: Distances from the vertical of the near-vertical grid, degrees (1e-3 down to 1e-7).
VERTICAL_GAPS_DEG = np.logspace(-3, -7, 33)
#: Relative resolution of L between nearby angles: rounding and quadrature noise (measured
#: ~2e-15 near the vertical), with a safety factor.
L_RESOLUTION = 4e-15
#: Distances from the vertical below this are not resolved (the maximum is that flat there).
VERTICAL_FLOOR_DEG = 1e-7
_EPS = np.finfo(float).eps
_GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0
_STENCIL = np.array([-2.0, -1.0, 1.0, 2.0])
_RIGHT_ANGLE = np.pi / 2

_LATTICE_DEG = np.arange(0.5, 89.75, 0.5)  # 0.5 to 89.5 degrees


@dataclass(frozen=True)
class ObjectiveSpec:
    """How to bracket the maximum of one objective.

    Attributes
    ----------
    grid : numpy.ndarray
        The built-in bracket grid, radians, increasing, ending at ``pi/2``.
    ends : numpy.ndarray
        Grid angles always evaluated here, also when the caller's sweep is used (the grid's
        lowest angles, its near-vertical angles and ``pi/2``).
    window : tuple of float
        Caller's sweep angles are used strictly inside this interval (radians); outside it
        the ends decide.
    even : bool
        Whether the objective is even about the vertical (then 90 degrees is stationary and the
        near-vertical branch applies).
    step_fraction : float
        The difference step is at most this fraction of ``theta`` (:func:`diff_step`).
    noise_ulps : float
        A bound on the engine's noise in the objective between nearby angles, in ulps: the
        slope error of the uncertainty is ``noise_ulps eps F / h`` (item 3 above).
    """

    grid: np.ndarray
    ends: np.ndarray
    window: tuple[float, float]
    even: bool
    step_fraction: float
    noise_ulps: float


def _spec(
    low_deg: list[float],
    high_deg: list[float],
    even: bool,
    step_fraction: float,
    noise_ulps: float,
) -> ObjectiveSpec:
    ends = np.radians(np.array([*low_deg, *high_deg]))
    ends[-1] = _RIGHT_ANGLE
    grid = np.union1d(np.radians(_LATTICE_DEG), ends)
    grid[-1] = _RIGHT_ANGLE
    return ObjectiveSpec(
        grid=grid,
        ends=ends,
        window=(float(ends[len(low_deg) - 1]), float(np.radians(high_deg[0]))),
        even=even,
        step_fraction=step_fraction,
        noise_ulps=noise_ulps,
    )


#: The objectives.  ``arc_length``: a grid of 0.5 to 89.5 degrees in steps of 0.5,
#: then 89.75, 89.9, 89.95, 89.99, 89.999 and 90), closing in on the vertical where strong drag
#: puts the maximum.  ``range``: the range vanishes at 90 degrees (it is odd about the
#: vertical) and its maximum moves towards 0 under strong drag (about 0.6 degrees for linear
#: drag at beta = 1000, 1.4e-3 degrees at 1e6), so the grid adds angles down to 1e-5 degrees.
#: There the range varies on the angular scale ``1/beta``, about a tenth of ``theta*``, and the
#: difference's truncation error grows as ``h^4 beta^3`` (2e-3 degrees for linear drag at
#: beta = 1000 with h = 1e-3): the range's step is at most ``1e-3 theta`` (error ~1e-11
#: degrees), the arc length's ``theta/4``.
OBJECTIVES: dict[str, ObjectiveSpec] = {
    "arc_length": _spec(
        [0.5],
        [89.75, 89.9, 89.95, 89.99, 89.999, 90.0],
        even=True,
        step_fraction=0.25,
        noise_ulps=128.0,
    ),
    "range": _spec(
        [1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 0.01, 0.03, 0.1, 0.2, 0.3, 0.4, 0.5],
        [90.0],
        even=False,
        step_fraction=1e-3,
        noise_ulps=16.0,
    ),
}


def diff_step(theta: np.ndarray, fraction: float = 0.25) -> np.ndarray:
    """The difference step ``min(DIFF_STEP, (pi/2 - theta) VERTICAL_STEP, fraction theta)``,
    radians."""
    return np.minimum(
        DIFF_STEP, np.minimum(VERTICAL_STEP * (_RIGHT_ANGLE - theta), fraction * theta)
    )


def slope(
    objective: Objective, index: np.ndarray, theta: np.ndarray, fraction: float = 0.25
) -> np.ndarray:
    """``F'(theta)`` of points ``index`` by the five-point central difference (error O(h^4)).

    The step is :func:`diff_step` with ``fraction``.
    """
    h = diff_step(theta, fraction)
    at = (theta[:, None] + h[:, None] * _STENCIL).ravel()
    f = objective(np.repeat(index, 4), at).reshape(-1, 4)
    return (f[:, 0] - 8.0 * f[:, 1] + 8.0 * f[:, 2] - f[:, 3]) / (12.0 * h)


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
        lo, hi = spec.window
        angles, first = np.unique(np.asarray(theta, dtype=float), return_index=True)
        keep = (angles > lo) & (angles < hi)
        grid = np.concatenate([angles[keep], spec.ends])
        order = np.argsort(grid, kind="stable")
        grid = grid[order]
        given = np.asarray(values, dtype=float)[:, first[keep]]
        # The ends lie outside the window, so a maximum of the sweep strictly inside its kept
        # angles has sweep angles on both sides and, F being unimodal, beats every end: the
        # ends are evaluated only for the points whose sweep maximum is at an edge.
        best = np.argmax(given, axis=1) if given.shape[1] else np.zeros(size, dtype=int)
        edge = everyone[(best == 0) | (best >= given.shape[1] - 1)]
        ends = np.full((size, spec.ends.size), -np.inf)
        if edge.size:
            ends[edge] = _table(objective, edge, spec.ends)
        table = np.concatenate([given, ends], axis=1)[:, order]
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


def _table(objective: Objective, index: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """The objective of every point of ``index`` on every angle of ``grid``, 2-D."""
    at = np.broadcast_to(grid, (index.size, grid.size))
    rows = np.broadcast_to(index[:, None], at.shape)
    return np.asarray(objective(rows.ravel(), at.ravel()), dtype=float).reshape(at.shape)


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
    sizes: near the vertical under strong drag, 89.999 against 90 degrees, a review found 14
    single-point optima of 324 near such ties moved, each within its uncertainty (up to 4.2e-5
    degrees, 0.56 of it).  44 values a point instead of 185 (arc length), 45 instead of 192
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
    top = rising & (hi >= _RIGHT_ANGLE)
    rest = ~top
    if rest.any():
        s_far[rest] = slope(objective, idx[rest], far[rest], fraction)
    searching = np.flatnonzero(top)
    for j in range(1, 60):
        if searching.size == 0:
            break
        trial = lo[searching] + (_RIGHT_ANGLE - lo[searching]) * (1.0 - 0.5**j)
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
    hi_ok = (guess + half < grid[k[inner] + 1]) & (guess + half < _RIGHT_ANGLE)
    use = np.isfinite(guess) & np.isfinite(half) & lo_ok & hi_ok
    est[inner[use]] = guess[use]
    delta[inner[use]] = half[use]
    return est, delta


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
    polished = np.clip(root + np.clip(shift, -h, h), 0.0, _RIGHT_ANGLE)
    return polished, uncertainty


def _pairs(objective: Objective, idx: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """The objective at a 2-D array of angles, row ``r`` for point ``idx[r]``."""
    rows = np.broadcast_to(idx[:, None], theta.shape)
    return np.asarray(objective(rows.ravel(), theta.ravel()), dtype=float).reshape(theta.shape)


def _near_vertical(objective: Objective, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The maximum of points whose bracket put it at 90 degrees, and its uncertainty.

    A grid in the distance from the vertical brackets it, and a golden-section search on
    ``F`` refines it, all points at once (module notes, step 4).
    """
    gaps = np.radians(np.concatenate([VERTICAL_GAPS_DEG, [0.0]]))
    theta = _RIGHT_ANGLE - gaps
    values = _table(objective, idx, theta)
    j = np.argmax(values, axis=1)
    best = np.full(idx.size, _RIGHT_ANGLE)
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


#: Distances from the vertical grid examined per round of the flat-width search.
_FLAT_CHUNK = 6


def _flat_width_deg(objective: Objective, idx: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """How far from ``theta`` the objective stays within its resolution of ``F(theta)``.

    Angles that close cannot be told apart from the maximum in double precision: this is the
    uncertainty of a maximum found near the vertical (at least :data:`VERTICAL_FLOOR_DEG`).
    The candidates are ``theta -+ d`` for the distances ``d`` of :data:`VERTICAL_GAPS_DEG`, an
    angle beyond the vertical counting as the vertical (distance ``pi/2 - theta``).  The
    largest flat distance is searched from the largest ``d`` down, :data:`_FLAT_CHUNK` at a
    time, stopping for a point at the first round with a flat candidate: the same maximum
    as examining them all, with fewer values.
    """
    offsets = np.radians(VERTICAL_GAPS_DEG)  # decreasing
    count = idx.size
    both = _pairs(objective, idx, np.stack([theta, np.full(count, _RIGHT_ANGLE)], axis=1))
    level = both[:, 0] * (1.0 - L_RESOLUTION)
    to_top = _RIGHT_ANGLE - theta
    # Candidates beyond the vertical all are the vertical, at distance pi/2 - theta.
    clipped = (theta[:, None] + offsets >= _RIGHT_ANGLE).any(axis=1)
    width = np.where(clipped & (both[:, 1] >= level), to_top, 0.0)
    pending = np.arange(count)
    for start in range(0, offsets.size, _FLAT_CHUNK):
        if pending.size == 0:
            break
        d = offsets[start : start + _FLAT_CHUNK]
        t = theta[pending, None]
        up = t + d
        # Angles beyond the vertical are taken care of above: evaluate them below it instead.
        inside = up < _RIGHT_ANGLE
        f = _pairs(
            objective, idx[pending], np.concatenate([t - d, np.where(inside, up, t - d)], 1)
        )
        ok = f >= level[pending, None]
        ok[:, d.size :] &= inside
        found = np.where(ok, np.concatenate([d, d])[None, :], 0.0).max(axis=1)
        width[pending] = np.maximum(width[pending], found)
        pending = pending[found == 0.0]
    return np.degrees(np.maximum(width, np.radians(VERTICAL_FLOOR_DEG)))
