"""The scalar optimum of arcmax 0.1 (``api.py`` before the batched optimiser), per point.

Kept as it was but for two mends that the batched optimiser also made: near the vertical the
difference step is at most a 16th of the distance to it (a quarter left linear drag's optimum
at beta = 12 5.8e-5 degrees off), and the root is corrected for the difference's truncation
error, measured by the same difference at twice the step, which the uncertainty includes.

The reference against which the batched optimiser (:mod:`arcmax.core.optimize`) is tested: a
0.5-degree bracket grid, Brent's method on a five-point difference of ``L`` per point, and the
near-vertical golden-section branch with its flat-width uncertainty.  ``reference_optimum``
returns ``(theta_rad, uncertainty_deg)`` in the same order of operations as the old code.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.roots import brent
from arcmax.engine import evaluate
from arcmax.params import LaunchProblem, make_medium

# Step of the five-point central difference for dL/dtheta, radians.  The truncation error is
# O(h^4 L^(5)) ~ 1e-13 and the rounding error O(eps L / h) ~ 1e-13 at this step, so the root
# of the derivative is found to ~1e-12 rad, far inside the promised 1e-5 degrees.
_DIFF_STEP = 1e-3
# Coarse grid that brackets the maximum before the root search, radians; it closes in on the
# vertical, where strong drag puts the maximum.  Near the vertical a second grid, in the
# distance from 90 degrees, takes over (_near_vertical_maximum).
_BRACKET_GRID = np.radians(
    np.concatenate([np.arange(0.5, 89.75, 0.5), [89.75, 89.9, 89.95, 89.99, 89.999, 90.0]])
)


_VERTICAL_GAPS_DEG = np.logspace(-3, -7, 33)
#: Relative resolution of L between nearby angles: rounding and quadrature noise (measured
#: ~2e-15 near the vertical), with a safety factor.
_L_RESOLUTION = 4e-15
#: Distances from the vertical below this are not resolved (the maximum is that flat there).
_VERTICAL_FLOOR_DEG = 1e-7


def _arc_length(medium: LaunchProblem, theta: np.ndarray) -> np.ndarray:
    return evaluate(medium, theta)["arc_length"]


def _diff_step(theta: float) -> float:
    """The difference step at ``theta``: :data:`_DIFF_STEP`, kept inside ``(0, pi/2)``."""
    return min(_DIFF_STEP, (np.pi / 2 - theta) / 16.0, 0.25 * theta)


def _arc_length_slope(medium: LaunchProblem, theta: float) -> float:
    """dL/dtheta by the five-point central difference (error O(h^4))."""
    h = _diff_step(theta)
    f = _arc_length(medium, theta + h * np.array([-2.0, -1.0, 1.0, 2.0]))
    return float((f[0] - 8.0 * f[1] + 8.0 * f[2] - f[3]) / (12.0 * h))


def _stationary_maximum(medium: LaunchProblem) -> tuple[float, float]:
    """The global maximum of ``L(theta)`` on ``(0, pi/2]`` and its uncertainty in degrees."""
    grid = _arc_length(medium, _BRACKET_GRID)
    k = int(np.argmax(grid))
    if k == len(_BRACKET_GRID) - 1:
        return _near_vertical_maximum(medium)
    theta = _interior_root(medium, k)
    # The truncation error C h^4 of the difference, from the same difference at 2h (the one
    # at h vanishes at the root): one Newton step removes it.  The uncertainty is a slope
    # error of the engine's noise in L (128 ulps, measured; arcmax 0.1 assumed 16) over the
    # step, plus that correction, over the curvature.
    h = _diff_step(theta)
    f = _arc_length(medium, theta + h * np.array([-4.0, -2.0, -1.0, 0.0, 1.0, 2.0, 4.0]))
    second = (f[2] - 2.0 * f[3] + f[4]) / h**2
    noise = 128.0 * np.finfo(float).eps * f[3] / h
    twice = (f[0] - 8.0 * f[1] + 8.0 * f[5] - f[6]) / (24.0 * h)
    if abs(twice) <= 0.75 * noise:  # within its own noise: no truncation to measure
        twice = 0.0
    if not second < 0:
        return theta, float("inf")
    shift = min(max(twice / (15.0 * second), -h), h)
    polished = min(max(theta + shift, 0.0), np.pi / 2)
    return polished, float(np.degrees((noise + abs(twice) / 15.0) / abs(second)))


def _interior_root(medium: LaunchProblem, k: int) -> float:
    """The root of dL/dtheta next to the coarse grid's best point ``k``."""
    at = _BRACKET_GRID[k]
    slope = _arc_length_slope(medium, at)
    if slope == 0.0:  # pragma: no cover - a grid point that is the root to rounding
        return float(at)
    if slope > 0:
        lo, hi = at, _BRACKET_GRID[k + 1]
    else:
        lo, hi = (_BRACKET_GRID[k - 1] if k > 0 else 0.5 * at), at
    if hi == np.pi / 2:
        # dL/dtheta vanishes at the vertical by symmetry: step back to where it is negative.
        for j in range(1, 60):
            hi = lo + (np.pi / 2 - lo) * (1.0 - 0.5**j)
            if _arc_length_slope(medium, hi) < 0:
                break
    return brent(lambda t: _arc_length_slope(medium, t), lo, hi, xtol=1e-14, rtol=1e-14)


def _near_vertical_maximum(medium: LaunchProblem) -> tuple[float, float]:
    """The maximum when the coarse grid puts it at 90 degrees.

    ``L`` is even about the vertical, so 90 degrees is always stationary; under strong drag
    the maximum sits within a thousandth of a degree of it, or at it.  A grid in the
    distance from the vertical, down to :data:`_VERTICAL_FLOOR_DEG`, brackets it, and a
    golden-section search on ``L`` refines it (the slope is too small there for a difference
    quotient).  Returns the angle (``pi/2`` when no angle on that grid beats the vertical) and
    its uncertainty in degrees: the spread of the angles whose ``L`` is within the engine's
    resolution of the maximum, for there the maximum is flatter than double precision shows.
    """
    gaps = np.radians(np.concatenate([_VERTICAL_GAPS_DEG, [0.0]]))
    theta = np.pi / 2 - gaps
    arcs = _arc_length(medium, theta)
    j = int(np.argmax(arcs))
    if j == len(theta) - 1:
        best = np.pi / 2
    else:
        lo, hi = theta[max(j - 1, 0)], theta[j + 1]
        best = _golden_maximum(lambda t: float(_arc_length(medium, np.array([t]))[0]), lo, hi)
    return float(best), _flat_width_deg(medium, best)


def _flat_width_deg(medium: LaunchProblem, theta: float) -> float:
    """How far from ``theta`` the arc length stays within its resolution of ``L(theta)``.

    Angles that close cannot be told apart from the maximum in double precision: this is the
    uncertainty of a maximum found near the vertical.
    """
    offsets = np.radians(_VERTICAL_GAPS_DEG)
    around = np.concatenate([theta - offsets, np.minimum(theta + offsets, np.pi / 2)])
    arcs = _arc_length(medium, np.concatenate([[theta], around]))
    flat = np.abs(around - theta)[arcs[1:] >= arcs[0] * (1.0 - _L_RESOLUTION)]
    return float(np.degrees(max(flat.max(initial=0.0), np.radians(_VERTICAL_FLOOR_DEG))))


def _golden_maximum(f, lo: float, hi: float, xtol: float = 1e-13) -> float:
    """Golden-section search for the maximum of a unimodal ``f`` on ``[lo, hi]``."""
    ratio = (np.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = f(c), f(d)
    while b - a > xtol:
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - ratio * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + ratio * (b - a)
            fd = f(d)
    return 0.5 * (a + b)


def reference_optimum(model, *, n=0.0, v0=1.0, g=1.0, p=None) -> tuple[float, float]:
    """``(theta*, theta_max_uncertainty_deg)`` by the old per-point algorithm."""
    return _stationary_maximum(make_medium(model, n=n, v0=v0, g=g, p=p))
