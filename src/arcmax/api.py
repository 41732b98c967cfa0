"""The public API: :func:`sweep` and :func:`optimum`."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from arcmax.core.roots import brent
from arcmax.engine import evaluate
from arcmax.params import Medium, check_angles, make_medium

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

#: Columns of :func:`sweep`, in order.
SWEEP_COLUMNS = (
    "theta_rad",
    "theta_deg",
    "arc_length",
    "flight_time",
    "range",
    "max_height",
    "impact_speed",
    "impact_angle_deg",
)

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


def sweep(
    model: str,
    theta_rad: ArrayLike,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
) -> pd.DataFrame:
    """Arc length and the other flight quantities at each launch angle.

    The projectile starts at the origin with speed ``v0`` at angle ``theta`` and moves under
    ``dv/dt = -g y_hat - n |v|^(p-1) v`` until it returns to launch height.

    Parameters
    ----------
    model : {"vacuum", "linear", "quadratic", "power"}
        The drag law: none, ``p = 1``, ``p = 2`` or the exponent ``p``.
    theta_rad : array_like
        Launch angles, radians, ``0 < theta <= pi/2``.
    n : float, default 0
        Drag strength (>= 0; ignored for vacuum).
    v0 : float, default 1
        Launch speed, m/s (> 0).
    g : float, default 1
        Gravity, m/s^2 (> 0).
    p : float, optional
        Drag exponent for ``model="power"`` (> 0).

    Returns
    -------
    pandas.DataFrame
        One row per angle with :data:`SWEEP_COLUMNS`: angle (rad, deg), arc length (m), flight
        time (s), range (m), apex height (m), impact speed (m/s) and impact angle below the
        horizontal (deg).

    Notes
    -----
    Accuracy: relative error <= 1e-10 in arc length, flight time and range for every model,
    ``0 < theta <= 90`` degrees and ``0 <= n v0^p / g <= 1000``, as checked in the tests against
    closed forms, the paper and a DOP853 reference.

    Raises
    ------
    ValueError
        For an unknown model, a parameter out of range or an angle outside (0, pi/2].
    """
    import pandas as pd  # here, so that sweep_arrays and optimum stay free of pandas

    return pd.DataFrame(sweep_arrays(model, theta_rad, n=n, v0=v0, g=g, p=p))


def sweep_arrays(
    model: str,
    theta_rad: ArrayLike,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
) -> dict[str, np.ndarray]:
    """The columns of :func:`sweep` as a dict of NumPy arrays, in :data:`SWEEP_COLUMNS` order.

    Same arguments, checks, units and accuracy as :func:`sweep`; for callers that need no
    DataFrame (pipeline jobs writing Parquet with pyarrow).
    """
    medium = make_medium(model, n=n, v0=v0, g=g, p=p)
    theta = check_angles(theta_rad)
    out = {"theta_rad": theta, "theta_deg": np.degrees(theta), **evaluate(medium, theta)}
    return {name: out[name] for name in SWEEP_COLUMNS}


def _arc_length(medium: Medium, theta: np.ndarray) -> np.ndarray:
    return evaluate(medium, theta)["arc_length"]


def _diff_step(theta: float) -> float:
    """The difference step at ``theta``: :data:`_DIFF_STEP`, kept inside ``(0, pi/2)``."""
    return min(_DIFF_STEP, 0.25 * (np.pi / 2 - theta), 0.25 * theta)


def _arc_length_slope(medium: Medium, theta: float) -> float:
    """dL/dtheta by the five-point central difference (error O(h^4))."""
    h = _diff_step(theta)
    f = _arc_length(medium, theta + h * np.array([-2.0, -1.0, 1.0, 2.0]))
    return float((f[0] - 8.0 * f[1] + 8.0 * f[2] - f[3]) / (12.0 * h))


def _stationary_maximum(medium: Medium) -> tuple[float, float]:
    """The global maximum of ``L(theta)`` on ``(0, pi/2]`` and its uncertainty in degrees."""
    grid = _arc_length(medium, _BRACKET_GRID)
    k = int(np.argmax(grid))
    if k == len(_BRACKET_GRID) - 1:
        return _near_vertical_maximum(medium)
    theta = _interior_root(medium, k)
    # A slope error of a few ulps of L over the difference step, over the curvature.
    h = _diff_step(theta)
    f = _arc_length(medium, theta + h * np.array([-1.0, 0.0, 1.0]))
    curvature = abs(f[0] - 2.0 * f[1] + f[2]) / h**2
    noise = 16.0 * np.finfo(float).eps * f[1] / h
    return theta, float(np.degrees(noise / curvature)) if curvature > 0 else float("inf")


def _interior_root(medium: Medium, k: int) -> float:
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


def _near_vertical_maximum(medium: Medium) -> tuple[float, float]:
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


def _flat_width_deg(medium: Medium, theta: float) -> float:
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


def optimum(
    model: str,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
) -> dict[str, float | str]:
    """The launch angle that maximises the arc length, and the flight at that angle.

    ``theta*`` is the root of ``dL/dtheta = 0``, bracketed on a 0.5-degree grid and solved by
    Brent's method on a five-point central difference of the arc length.  Solving for the
    stationary point, not maximising ``L``, keeps the full precision of the angle: the maximum
    is flat, so ``L`` alone pins ``theta`` only to the square root of its own precision.

    Parameters
    ----------
    model, n, v0, g, p
        As for :func:`sweep`.

    Returns
    -------
    dict
        ``model``, ``n``, ``v0``, ``g``, ``p``, ``beta`` (= n v0^p / g), ``theta_max_deg``,
        ``theta_max_rad``, ``theta_max_uncertainty_deg`` (how far the true maximum may lie,
        see Notes), ``arc_length_max`` (m), ``flight_time`` (s), ``range`` (m),
        ``max_height`` (m), ``impact_speed`` (m/s) and ``impact_angle_deg``.

    Notes
    -----
    Accuracy: ``theta*`` within 1e-5 degrees (in practice ~1e-9) for ``0 <= beta <= 1000``,
    except where the maximum is flatter than double precision resolves: under strong drag it
    sits within 1e-3 degrees of the vertical and its height above ``L(90)`` falls below
    ~1e-14 relative (linear drag near ``beta = 30``).  ``theta_max_uncertainty_deg`` reports
    the resolvable bound in every case, and exceeds 1e-5 only there.
    Under strong drag the optimum approaches 90 degrees (after a slight dip below the vacuum
    value at weak drag for ``p <= 1``).  ``L(theta)`` is even about the vertical, so 90 degrees
    is always stationary; for linear drag beyond ``beta ~ 25`` (``p = 0.5``: ``beta ~ 3``) the
    maximum lies within 1e-3 degrees of it and, further on, within the reported resolution of
    it; exactly 90 is returned when no angle down to 1e-7 degrees below beats the vertical.
    """
    medium = make_medium(model, n=n, v0=v0, g=g, p=p)
    theta, uncertainty = _stationary_maximum(medium)
    at = evaluate(medium, np.array([theta]))
    return {
        "model": medium.model,
        "n": medium.n,
        "v0": medium.v0,
        "g": medium.g,
        "p": medium.p,
        "beta": medium.beta,
        "theta_max_deg": float(np.degrees(theta)),
        "theta_max_rad": float(theta),
        "theta_max_uncertainty_deg": uncertainty,
        "arc_length_max": float(at["arc_length"][0]),
        "flight_time": float(at["flight_time"][0]),
        "range": float(at["range"][0]),
        "max_height": float(at["max_height"][0]),
        "impact_speed": float(at["impact_speed"][0]),
        "impact_angle_deg": float(at["impact_angle_deg"][0]),
    }
