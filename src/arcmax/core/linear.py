"""Linear drag, ``F/m = -beta v``: closed forms (``v0 = g = 1``).

With ``c, s = cos theta, sin theta`` and ``w = exp(-beta t)``,

.. math::

    x = c\\,(1-w)/\\beta,\\qquad y = (s + 1/\\beta)(1-w)/\\beta - t/\\beta .

Flight time: ``u = beta T`` solves ``(1 + beta s)(1 - e^{-u}) = u``, whose non-trivial root is
``u = a + W_0(-a e^{-a})`` with ``a = 1 + beta s`` (Lambert W).  ``W_0`` loses digits near its
branch point (``beta s -> 0``), so the Lambert value is only the first guess: Newton steps on
the equivalent ``u q(u) = beta s / (1 + beta s)``, ``q(u) = (u - 1 + e^{-u})/u^2`` evaluated
by its series for small ``u``, polish it to rounding for ``beta s < 1``; for ``beta s >= 1``,
where that form amplifies rounding by ``u^2``, Newton steps on ``u + a expm1(-u) = 0``.

Range ``c T (1 - e^{-u})/u``; apex ``H = s^2 (x - log1p x)/x^2`` with ``x = beta s``; impact
velocity ``(c - beta R, s - T)`` (both exact identities of the linear law).

Arc length: with the slope ``S = tan phi`` as variable, the horizontal velocity is
``1/m(S)``, ``m = a/c - beta S``, and

.. math::

    L = \\int_{S_f}^{S_0}\\frac{\\sqrt{1+S^2}}{m^2}\\,dS
      = \\frac{1 - v_f}{\\beta} + \\frac{\\operatorname{asinh}S_0 - \\operatorname{asinh}S_f}
        {\\beta^2} - \\frac{A}{\\beta^2\\rho}
        \\ln\\frac{\\beta c + A s + \\rho}{\\beta u_f + A v_{y,f} + \\rho v_f},

with ``A = (1 + beta s)/c``, ``rho = sqrt(A^2 + beta^2)``, ``u_f, v_{y,f}, v_f`` the
horizontal, vertical and total speed at landing (elementary; evaluated in the
cancellation-free form of :func:`_arc_length`).  The last two
terms are each of order ``1/beta^2`` while ``L = O(1)``, so the closed form loses about
``log10(1/beta^2)`` digits and is used only where ``beta`` and the angle are large enough:
:func:`closed_form_ok`.  Elsewhere the engine uses the hodograph quadrature with ``p = 1``.

Accuracy where used: relative error below 1e-12 up to ``beta = 1e6`` (checked against the
DOP853 reference, mpmath and the hodograph quadrature in the tests).
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight

#: Where the closed-form arc length is used: beta >= BETA_MIN and theta >= THETA_MIN.  It
#: keeps 1e-12 from beta = 0.1 on, but its rounding noise between nearby angles grows as
#: 1/beta^2 and must stay inside the optimiser's bound on it
#: (:data:`arcmax.core.optimize.OBJECTIVES`, 128 ulps).  Used from 0.1 on, it put optima
#: just above 0.1 up to 1.45 times their reported uncertainty off (against 30-digit mpmath,
#: ``tests/test_uncertainty.py``); against the hodograph quadrature, up to 0.44 times at
#: 0.2-0.3 and 0.22 times from 0.3 on (1,500 drag numbers from 0.1 to 3).
BETA_MIN = 0.3
THETA_MIN = np.radians(1.0)
#: Newton polish steps for the flight time; quadratic from the Lambert W guess.
NEWTON_STEPS = 6

# 1/(k+2)! for the series of p2(x) = (e^x - 1 - x)/x^2 = sum x^k/(k+2)!, |x| < 0.5.
_P2_COEFFS = 1.0 / np.cumprod(np.arange(2.0, 22.0))


def _p2(x: np.ndarray) -> np.ndarray:
    """``(e^x - 1 - x)/x^2`` without cancellation."""
    small = np.abs(x) < 0.5
    xs = np.where(small, x, 0.0)
    series = np.polynomial.polynomial.polyval(xs, _P2_COEFFS)
    xl = np.where(small, 1.0, x)
    direct = (np.expm1(xl) - xl) / (xl * xl)
    return np.where(small, series, direct)


def _q_slope(u: np.ndarray) -> np.ndarray:
    """``d(u q(u))/du = (1 - (1 + u) e^{-u})/u^2``, by ``e^{-u} p2(u)`` for small ``u``."""
    small = u < 0.5
    us = np.where(small, u, 0.0)
    ul = np.where(small, 1.0, u)
    direct = (-np.expm1(-ul) - ul * np.exp(-ul)) / (ul * ul)
    return np.where(small, np.exp(-us) * _p2(us), direct)


def _h2(x: np.ndarray) -> np.ndarray:
    """``(x - log1p x)/x^2`` for ``x >= 0``, by its series below 0.1."""
    small = x < 0.1
    xs = np.where(small, x, 0.0)
    k = np.arange(2, 22)
    series = np.polynomial.polynomial.polyval(xs, (-1.0) ** k / k)
    xl = np.where(small, 1.0, x)
    return np.where(small, series, (xl - np.log1p(xl)) / (xl * xl))


#: Halley steps of :func:`_lambert_w0`; cubic convergence from its starting values.
HALLEY_STEPS = 4


def _lambert_w0(z: np.ndarray) -> np.ndarray:
    """The principal branch ``W_0(z)`` of Lambert's W, ``w e^w = z``, for ``-1/e <= z <= 0``.

    Started from the branch-point series ``-1 + p - p^2/3 + 11 p^3/72``,
    ``p = sqrt(2 (1 + e z))``, below ``z = -1/4`` and from ``z - z^2 + 3 z^3/2`` above, then
    :data:`HALLEY_STEPS` Halley steps.  Against 40-digit mpmath at the same ``z`` the
    relative error is within ``0.7 eps / |1 + W|``, the conditioning of ``W_0`` next to its
    branch point (``tests/test_accuracy.py``): at most 5e-16 from ``z = -1/e + 0.01`` on,
    1.2e-14 for ``z = -a e^{-a}`` with ``a`` from 1.01 to 1e6, 4e-9 within 1e-16 of the
    branch point (as ``scipy.special.lambertw``); 0 where ``z`` underflows to 0 (``a`` above
    about 745).  Only the first guess of
    :func:`flight_time`, which Newton's method polishes; written here so that the engine
    needs no ``scipy.special``, which costs each pipeline job 0.2-0.3 s to import.
    """
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        p = np.sqrt(np.maximum(2.0 * (1.0 + np.e * z), 0.0))
        branch = -1.0 + p * (1.0 + p * (-1.0 / 3.0 + p * (11.0 / 72.0)))
        w = np.where(z < -0.25, branch, z * (1.0 - z * (1.0 - 1.5 * z)))
        for _ in range(HALLEY_STEPS):
            ew = np.exp(w)
            f = w * ew - z
            w1 = w + 1.0
            step = f / (ew * w1 - (w + 2.0) * f / (2.0 * w1))
            w = np.where(w1 > 0.0, w - step, w)
    return w


def flight_time(s: np.ndarray, beta: float) -> np.ndarray:
    """Dimensionless flight time under linear drag (``v0 = g = 1``).

    Parameters
    ----------
    s : numpy.ndarray
        ``sin theta`` of the launch angles.
    beta : float
        Drag number ``n v0 / g > 0``.

    Returns
    -------
    numpy.ndarray
        ``T`` in units of ``v0/g``: ``u = beta T`` solves ``u q(u) = beta s / (1 + beta s)``,
        started from Lambert W (:func:`_lambert_w0`) and polished by Newton to a relative
        error of a few ulps.
    """
    a = 1.0 + beta * s
    target = beta * s / a
    guess = a + _lambert_w0(-a * np.exp(-a))
    # Near the branch point, the two-term series of u q(u) = r is the better guess.
    series = 1.5 * (1.0 - np.sqrt(np.maximum(1.0 - 8.0 * target / 3.0, 0.0)))
    u = np.where(beta * s < 1e-2, series, guess)
    # Two equivalent equations, each well conditioned where the other is not: u q(u) = r
    # near the branch point (beta s -> 0, where 1 - a e^{-u} -> 0), and
    # F(u) = u + a expm1(-u) = 0 for beta s >= 1, where r -> 1 with slope 1/u^2 and the
    # first form would amplify rounding by u^2 (5e-11 relative at beta s = 5e5).
    small = beta * s < 1.0
    for _ in range(NEWTON_STEPS):
        resid = u * _p2(-u) - target
        slope = _q_slope(u)
        u_q = u - resid / slope
        with np.errstate(divide="ignore", invalid="ignore"):  # unused where small
            u_f = u - (u + a * np.expm1(-u)) / (1.0 - a * np.exp(-u))
        u = np.where(small, u_q, u_f)
    return u / beta


def closed_form_ok(theta: np.ndarray, beta: float) -> np.ndarray:
    """Mask of the angles where the closed-form arc length keeps its accuracy."""
    return (beta >= BETA_MIN) & (theta >= THETA_MIN) & (theta < np.pi / 2)


def linear_flight(theta: np.ndarray, beta: float) -> Flight:
    """Closed-form flight under linear drag (``beta > 0``; see :func:`closed_form_ok`).

    The flight time, range, apex and impact are accurate for all ``0 < theta <= pi/2``;
    the arc length only where :func:`closed_form_ok` holds (and at ``pi/2``, where
    ``L = 2H``).
    """
    s, c = np.sin(theta), np.cos(theta)
    vertical = theta >= np.pi / 2
    c = np.where(vertical, 0.0, c)
    t = flight_time(s, beta)
    u = beta * t
    x_range = c * t * (-np.expm1(-u) / u)
    height = s * s * _h2(beta * s)
    # Impact velocity: vy = s - T exactly, but that difference cancels once the fall has
    # reached the terminal speed 1/beta; vy = ((1 + beta s) e^{-u} - 1)/beta does not, there.
    decayed = (1.0 + beta * s) * np.exp(-u)
    vx = c * np.exp(-u)
    vy = np.where(decayed < 0.5, (decayed - 1.0) / beta, s - t)
    v_f = np.hypot(vx, vy)
    arc = np.where(vertical, 2.0 * height, _arc_length(s, c, beta, t, x_range, vx, vy, v_f))
    return Flight(
        arc_length=arc,
        flight_time=t,
        range=x_range,
        max_height=height,
        impact_speed=v_f,
        impact_angle=np.arctan2(-vy, vx),
    )


def _arc_length(s, c, beta, t, x_range, vx, vy, v_f) -> np.ndarray:
    """Elementary arc-length integral (see the module docstring) at the landing state."""
    cs = np.where(c > 0, c, 1.0)
    big_a = (1.0 + beta * s) / cs  # m(S) = A - beta S; 1/m is the horizontal velocity
    rho = np.hypot(big_a, beta)
    # 1 - v_f without cancellation: 1 - v_f^2 = (c - vx)(c + vx) + (s - vy)(s + vy),
    # with c - vx = beta R and s - vy = T (identities of the linear law).
    one_minus_vf = (beta * x_range * (cs + vx) + t * (2.0 * s - t)) / (1.0 + v_f)
    # [ln((beta + A S + rho sqrt(1 + S^2))/m)] between S_f and S_0, using
    # sqrt(1 + S_0^2) = m(S_0) = 1/c and sqrt(1 + S_f^2) = v_f/vx, m(S_f) = 1/vx.
    # At S_f, rho v_f + A vy (vy < 0) cancels for steep landings: use its conjugate form.
    bottom = beta * vx + (rho * rho * vx * vx + beta * beta * vy * vy) / (rho * v_f - big_a * vy)
    log_ratio = np.log((beta * cs + big_a * s + rho) / bottom)
    # asinh(-S_f) = log((|vy| + v_f)/vx), with log vx = log c - u (vx may underflow).
    asinh_span = np.arcsinh(s / cs) + np.log(v_f - vy) - (np.log(cs) - beta * t)
    return one_minus_vf / beta + asinh_span / beta**2 - big_a * log_ratio / (beta**2 * rho)
