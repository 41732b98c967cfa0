"""Sampled trajectories ``x(t), y(t)`` for figures.

Vacuum and linear drag use their closed forms.  Other media integrate the equations of motion:
first with the classical Runge-Kutta method on steps that divide every sampling interval into
``m = 1, 2, 4, ...`` equal parts (:func:`_runge_kutta`), accepted once doubling ``m`` changes
no sample by more than :data:`RK_TOLERANCE` of the path's extent, the changes shrinking at
the method's fourth order (Richardson: the error of the finer run is then about a fifteenth of
the change, below that of the Radau run it replaces, ``rtol = 1e-10``), or by no more than
rounding (:data:`RK_ROUNDING`); a few milliseconds a path, and no SciPy.  Otherwise (stiff
paths, where the changes do not shrink so) with Radau (implicit, ``rtol=1e-10``, analytic
Jacobian) and its dense output.  An implicit method because the fall at terminal speed is
stiff: the speed relaxes at the rate ``p beta v_t^(p-1)`` (``v_t = beta^(-1/p)``, units
``v0 = g = 1``), which for ``p < 1`` under strong drag is millions of times the inverse flight
time, and an explicit method then takes that many steps.  Not a hot path: it serves plots.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from arcmax.core.linear import _p2
from arcmax.engine import evaluate
from arcmax.models import MODEL_TABLE
from arcmax.params import LaunchProblem, check_angles, make_medium

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd


def _closed_form(
    medium: LaunchProblem, theta: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    c, s, v0, g, n = np.cos(theta), np.sin(theta), medium.v0, medium.g, medium.n
    if not MODEL_TABLE[medium.model].has_drag or n == 0.0:
        return v0 * c * t, v0 * s * t - 0.5 * g * t**2
    # x = v0 c (1 - e^{-nt})/n,  y = (v0 s + g/n)(1 - e^{-nt})/n - g t/n
    #                              = v0 s (1 - e^{-nt})/n - g t^2 p2(-nt),
    # p2(x) = (e^x - 1 - x)/x^2 (the linear engine's, without cancellation).  The first form
    # of y cancels: (g/n)((1 - e^{-nt})/n - t) is a difference of two terms ~1/beta times y
    # (relative error ~eps/beta: 2e-4 at beta = 1e-12, and the path of n = 1e-18, v0 = 1e18,
    # g = 1e36 came out 1e20 m high).
    decay = -np.expm1(-n * t) / n
    return v0 * c * decay, v0 * s * decay - g * t**2 * _p2(-n * t)


#: Exponents of the models whose paths have closed forms (vacuum p = 0, linear p = 1); the
#: others, and model ``power`` whatever its p, are integrated.
CLOSED_FORM_EXPONENTS = (0.0, 1.0)

#: Most samples per path: far beyond any figure's resolution.
MAX_SAMPLES = 100_000
#: Most right-hand-side evaluations of one integrated path (a few thousand suffice for every
#: medium of the figures; beyond this the path is refused rather than computed for minutes).
MAX_RHS_EVALUATIONS = 200_000


#: Largest change of any sample, relative to the path's extent, when the Runge-Kutta steps
#: are halved, for the finer run to be accepted (its error is then about a fifteenth of it).
RK_TOLERANCE = 1e-11
#: A change this small (relative to the extent) is rounding: the two runs agree, and are
#: accepted without waiting for the fourth-order drop, which rounding hides.
RK_ROUNDING = 1e-13
#: Most Runge-Kutta steps per sampling interval before the path is left to Radau.
RK_MAX_SPLIT = 64
#: Most Runge-Kutta steps of one run (all sampling intervals): a path that would need a finer
#: run, or whose second run (two steps an interval) is already beyond it, goes to Radau, so
#: that a path of many samples never costs seconds of Python steps (the figures' 200 samples
#: stay far below it: at most 64 x 199 steps).
RK_MAX_STEPS = 100_000


def _integrated(
    medium: LaunchProblem, theta: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The path at times ``t``: Runge-Kutta where it converges as it should, else Radau."""
    if 2 * (len(t) - 1) > RK_MAX_STEPS:  # too many samples to check a halving cheaply
        return _radau(medium, theta, t)
    coarse = None
    change = math.inf
    split = 1
    while split <= RK_MAX_SPLIT and split * (len(t) - 1) <= RK_MAX_STEPS:
        try:
            fine = _runge_kutta(medium, theta, t, split)
        except (OverflowError, ZeroDivisionError):  # a speed's power beyond floats: stiff
            break
        if not all(np.isfinite(a).all() for a in fine):
            break
        if coarse is not None:
            extent = max(np.ptp(fine[0]), np.ptp(fine[1]))
            previous = change
            change = max(float(np.abs(f - c).max()) for f, c in zip(fine, coarse, strict=True))
            if change <= RK_ROUNDING * extent or (
                change <= RK_TOLERANCE * extent and change <= previous / 8.0 < math.inf
            ):
                return fine  # agreeing to rounding, or converging at fourth order and small
            if split >= 8 and not change <= previous / 8.0:
                break  # not converging as a fourth-order method does: stiff
        coarse = fine
        split *= 2
    return _radau(medium, theta, t)


def _runge_kutta(
    medium: LaunchProblem, theta: float, t: np.ndarray, split: int
) -> tuple[np.ndarray, np.ndarray]:
    """Classical fourth-order Runge-Kutta, ``split`` equal steps per interval of ``t``."""
    n, g, q = medium.n, medium.g, medium.p - 1.0
    x = y = 0.0
    u, w = medium.v0 * math.cos(theta), medium.v0 * math.sin(theta)
    xs, ys = [0.0], [0.0]
    hypot = math.hypot
    for k in range(len(t) - 1):
        h = (float(t[k + 1]) - float(t[k])) / split
        for _ in range(split):
            s = hypot(u, w)
            d = n * s**q if s > 0.0 else 0.0
            a1, b1 = -d * u, -g - d * w
            u2, w2 = u + 0.5 * h * a1, w + 0.5 * h * b1
            s = hypot(u2, w2)
            d = n * s**q if s > 0.0 else 0.0
            a2, b2 = -d * u2, -g - d * w2
            u3, w3 = u + 0.5 * h * a2, w + 0.5 * h * b2
            s = hypot(u3, w3)
            d = n * s**q if s > 0.0 else 0.0
            a3, b3 = -d * u3, -g - d * w3
            u4, w4 = u + h * a3, w + h * b3
            s = hypot(u4, w4)
            d = n * s**q if s > 0.0 else 0.0
            a4, b4 = -d * u4, -g - d * w4
            x += h / 6.0 * (u + 2.0 * u2 + 2.0 * u3 + u4)
            y += h / 6.0 * (w + 2.0 * w2 + 2.0 * w3 + w4)
            u += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
            w += h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
        xs.append(x)
        ys.append(y)
    return np.array(xs), np.array(ys)


def _radau(medium: LaunchProblem, theta: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The path at times ``t`` by Radau and its dense output (stiff paths)."""
    from scipy.integrate import solve_ivp  # here: SciPy costs a job ~0.5 s to import

    n, g, p, v0 = medium.n, medium.g, medium.p, medium.v0
    calls = [0]

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        calls[0] += 1
        if calls[0] > MAX_RHS_EVALUATIONS:
            raise _TooStiff
        speed = np.hypot(y[2], y[3])
        drag = n * speed ** (p - 1.0) if speed > 0.0 else 0.0
        return [y[2], y[3], -drag * y[2], -g - drag * y[3]]

    def jac(_t: float, y: np.ndarray) -> np.ndarray:
        # d(-n s^(p-1) v_i)/dv_j = -n s^(p-1) (delta_ij + (p-1) v_i v_j / s^2)
        u, w = y[2], y[3]
        out = np.zeros((4, 4))
        out[0, 2] = out[1, 3] = 1.0
        speed = np.hypot(u, w)
        if speed > 0.0:
            drag, q = n * speed ** (p - 1.0), (p - 1.0) / (speed * speed)
            out[2:, 2:] = -drag * (np.eye(2) + q * np.outer([u, w], [u, w]))
        return out

    try:
        sol = solve_ivp(
            rhs,
            (0.0, float(t[-1])),
            [0.0, 0.0, v0 * np.cos(theta), v0 * np.sin(theta)],
            method="Radau",
            jac=jac,
            rtol=1e-10,
            atol=1e-12 * np.array([medium.length_scale] * 2 + [v0] * 2),
            dense_output=True,
        )
    except _TooStiff:
        raise RuntimeError(
            f"the path of {medium.model} drag (n={medium.n!r}, p={medium.p:g}, "
            f"beta={medium.beta:.4g}) at {np.degrees(theta):.6g} deg needs more than "
            f"{MAX_RHS_EVALUATIONS} integration steps (flight time {float(t[-1]):.3g} s): not "
            "sampled"
        ) from None
    xy = sol.sol(t)
    return xy[0], xy[1]


class _TooStiff(Exception):
    """Raised inside the integrator when the step budget is spent."""


def trajectory(
    model: str,
    theta_rad: ArrayLike,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
    samples: int = 200,
) -> pd.DataFrame:
    """Sample the path ``x(t), y(t)`` from launch to landing at each angle.

    Parameters
    ----------
    model, n, v0, g, p
        As for :func:`arcmax.sweep`.
    theta_rad : array_like
        Launch angles, radians, ``0 < theta <= pi/2``.
    samples : int, default 200
        Points per trajectory, evenly spaced in time from 0 to the flight time.

    Returns
    -------
    pandas.DataFrame
        Long format: ``theta_rad``, ``theta_deg``, ``t`` (s), ``x`` (m), ``y`` (m).

    Raises
    ------
    ValueError
        For bad arguments (as :func:`arcmax.sweep`), or ``samples`` outside
        ``[2, MAX_SAMPLES]``.
    RuntimeError
        When a path needs more than :data:`MAX_RHS_EVALUATIONS` integration steps (extreme
        drag with ``p < 1``, e.g. ``beta = 1e6`` at ``p = 0.25``).
    """
    import pandas as pd

    theta, t, x, y = sample_paths(model, theta_rad, n=n, v0=v0, g=g, p=p, samples=samples)
    angles = theta.repeat(t.shape[1])
    return pd.DataFrame(
        {
            "theta_rad": angles,
            "theta_deg": np.degrees(angles),
            "t": t.ravel(),
            "x": x.ravel(),
            "y": y.ravel(),
        }
    )


def sample_paths(
    model: str,
    theta_rad: ArrayLike,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
    samples: int = 200,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The paths of :func:`trajectory` as arrays, without a table (and without pandas).

    Returns
    -------
    theta : numpy.ndarray
        The launch angles, radians, shape ``(k,)``.
    t, x, y : numpy.ndarray
        Times (s) and positions (m), shape ``(k, samples)``: row ``i`` is the path at
        ``theta[i]``.

    Raises
    ------
    ValueError, RuntimeError
        As :func:`trajectory`.
    """
    medium = make_medium(model, n=n, v0=v0, g=g, p=p)
    theta = check_angles(theta_rad)
    if (
        isinstance(samples, bool)
        or not isinstance(samples, int)
        or not 2 <= samples <= MAX_SAMPLES
    ):
        raise ValueError(f"samples must be an integer in [2, {MAX_SAMPLES}], got {samples!r}")
    flight = evaluate(medium, theta)["flight_time"]
    closed = MODEL_TABLE[medium.model].exponent in CLOSED_FORM_EXPONENTS
    t = np.empty((theta.size, samples))
    x, y = np.empty_like(t), np.empty_like(t)
    for i, (th, tf) in enumerate(zip(theta, flight, strict=True)):
        t[i] = np.linspace(0.0, tf, samples)
        x[i], y[i] = (_closed_form if closed else _integrated)(medium, float(th), t[i])
        y[i, -1] = 0.0  # the landing point, exactly
    return theta, t, x, y
