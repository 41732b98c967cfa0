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
# vertical, where strong drag puts the maximum.
_BRACKET_GRID = np.radians(
    np.concatenate([np.arange(0.5, 89.75, 0.5), [89.75, 89.9, 89.95, 89.99, 89.999, 90.0]])
)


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


def _arc_length_slope(medium: Medium, theta: float) -> float:
    """dL/dtheta by the five-point central difference (error O(h^4))."""
    h = min(_DIFF_STEP, 0.25 * (np.pi / 2 - theta), 0.25 * theta)
    f = _arc_length(medium, theta + h * np.array([-2.0, -1.0, 1.0, 2.0]))
    return float((f[0] - 8.0 * f[1] + 8.0 * f[2] - f[3]) / (12.0 * h))


def _stationary_maximum(medium: Medium) -> float:
    """The global maximum of ``L(theta)`` on ``(0, pi/2]``, as a root of ``dL/dtheta``."""
    grid = _arc_length(medium, _BRACKET_GRID)
    k = int(np.argmax(grid))
    if k == len(_BRACKET_GRID) - 1:
        # L(theta) is even about the vertical, so pi/2 is always stationary; here it is the
        # maximum (strong drag: the optimum has crept all the way up).
        return float(np.pi / 2)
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
        ``theta_max_rad``, ``arc_length_max`` (m), ``flight_time`` (s), ``range`` (m),
        ``max_height`` (m), ``impact_speed`` (m/s) and ``impact_angle_deg``.

    Notes
    -----
    Accuracy: ``theta*`` within 1e-5 degrees (in practice ~1e-9) for ``0 <= beta <= 1000``.
    The optimum creeps towards 90 degrees as beta grows.  ``L(theta)`` is even about the
    vertical, so ``theta = 90`` is always a stationary point: a local minimum in vacuum, and
    above a critical drag (``beta ~ 400`` for linear drag, lower for ``p < 1``) the maximum
    itself, which is then returned exactly as 90 degrees.
    """
    medium = make_medium(model, n=n, v0=v0, g=g, p=p)
    theta = _stationary_maximum(medium)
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
        "arc_length_max": float(at["arc_length"][0]),
        "flight_time": float(at["flight_time"][0]),
        "range": float(at["range"][0]),
        "max_height": float(at["max_height"][0]),
        "impact_speed": float(at["impact_speed"][0]),
        "impact_angle_deg": float(at["impact_angle_deg"][0]),
    }
