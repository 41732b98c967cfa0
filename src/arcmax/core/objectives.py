"""The objectives the optimiser maximises, and their slope: the built-in bracket grid of each
(:data:`OBJECTIVES`), the five-point central difference of ``F'`` (:func:`slope`), and the
objective evaluated on tables of angles.

The slope is

.. math::

    F'(\\theta) \\approx \\frac{F(\\theta-2h) - 8F(\\theta-h)
                             + 8F(\\theta+h) - F(\\theta+2h)}{12h},
    \\qquad h = \\min(10^{-3}, (\\pi/2-\\theta)/16, f\\theta),

with truncation error ``O(h^4 F^{(5)})`` and rounding error ``O(eps F / h)``, both ~1e-13
relative away from the vertical (:mod:`arcmax.core.optimize` says how the root is found).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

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
#: The right angle, radians: the vertical, the largest launch angle.
RIGHT_ANGLE = np.pi / 2
_EPS = np.finfo(float).eps
_STENCIL = np.array([-2.0, -1.0, 1.0, 2.0])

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
        slope error of the uncertainty is ``noise_ulps eps F / h``
        (:mod:`arcmax.core.optimize`, step 3).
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
    ends[-1] = RIGHT_ANGLE
    grid = np.union1d(np.radians(_LATTICE_DEG), ends)
    grid[-1] = RIGHT_ANGLE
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
        DIFF_STEP, np.minimum(VERTICAL_STEP * (RIGHT_ANGLE - theta), fraction * theta)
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


def _table(objective: Objective, index: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """The objective of every point of ``index`` on every angle of ``grid``, 2-D."""
    at = np.broadcast_to(grid, (index.size, grid.size))
    rows = np.broadcast_to(index[:, None], at.shape)
    return np.asarray(objective(rows.ravel(), at.ravel()), dtype=float).reshape(at.shape)


def _pairs(objective: Objective, idx: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """The objective at a 2-D array of angles, row ``r`` for point ``idx[r]``."""
    rows = np.broadcast_to(idx[:, None], theta.shape)
    return np.asarray(objective(rows.ravel(), theta.ravel()), dtype=float).reshape(theta.shape)
