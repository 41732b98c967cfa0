r"""The strong-drag limit for ``p > 2``: the flight from infinite launch speed.

Units of the terminal speed: speeds in ``v_t = beta^(-1/p) v0``, lengths in ``v_t^2/g``, times
in ``v_t/g``, so that the drag is ``|v|^(p-1) v`` and the launch speed is ``V = beta^(1/p)``.
In the hodograph variable ``z = artanh(sin phi)`` (:mod:`arcmax.core.hodograph`) the
horizontal speed obeys ``u^-p = (V cos theta)^-p + p I(z)`` with ``I(z) = int_z^{z0}
cosh^p``; as ``beta -> infinity`` the first term vanishes and the flight tends to

.. math::

    v(z) = \cosh z\,\bigl(p\,I(z)\bigr)^{-1/p},\qquad I(z) = \int_z^{z_0}\cosh^p\zeta\,d\zeta,

the same hodograph with ``q`` replaced by ``p I``.  At the launch ``z0 = asinh(tan theta)``
the speed is infinite, ``v ~ (p cosh^p z0 (z0 - z))^(-1/p)``, and for ``p > 2`` every flight
integral converges there: ``ds = v^2 dz ~ (z0 - z)^(-2/p) dz``.  The launch at infinite
speed covers a finite path, the straight line along which the speed falls from infinity
to ``V`` being ``V^(2-p)/(p-2)`` long.  So

.. math::

    L_\beta(\theta)\,\beta^{2/p} = L_\infty(\theta) - \frac{\beta^{-(1-2/p)}}{p-2}
        + O(\beta^{-1})

(the ``beta^-(1-2/p)`` term does not depend on ``theta``), and the finite-``beta`` optimum
``L*`` approaches ``L_inf*`` as ``beta^-(1-2/p)``, its angle ``theta*`` as ``1/beta``.

Numerics.  The ascent ``[0, z0]`` by tanh-sinh quadrature (step :data:`TS_STEP`, ``|t| <=``
:data:`TS_REACH`), with the distance ``z0 - z`` to the launch formed without cancellation
and ``I`` at each node by a Gauss–Legendre rule of :data:`I_NODES` nodes on ``[z, z0]``.
The descent ``|z|`` from 0 on Gauss–Legendre panels of width :data:`PANEL` (``I = I(0) +
int_0^|z|``, nested Gauss rules) until the drop exceeds the apex height; the landing by
Brent's method on the drop in its panel.  ``theta_inf`` is the root of ``dL/dtheta`` by a
five-point central difference (:func:`limit_optimum`).

Accuracy: ``L_inf``, ``T_inf``, ``R_inf`` and ``H_inf`` to ~1e-14 relative for ``2.2 <= p <=
4`` and ``1 <= theta <= 89`` degrees (halving the tanh-sinh step and doubling every rule
changes them by less than 1e-14); ``theta_inf`` to better than 1e-8 degrees.  Checked in
``tests/test_limit.py`` against DOP853 started at a large finite speed with the straight
line added, and against the finite-``beta`` engine as ``beta`` grows.  Below ``p ~ 2.1`` the
launch singularity ``(z0 - z)^(-2/p)`` is too strong for the tanh-sinh reach in double
precision: :func:`limit_flight` refuses ``p <`` :data:`P_MIN`.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

# The slope's central difference takes the optimiser's step, 1e-3 rad: here its truncation
# is ~h^4 L^(5) ~ 1e-15 and its rounding ~1e-16 L / h ~ 1e-13 of the slope.
from arcmax.core.objectives import DIFF_STEP
from arcmax.core.quadrature import gauss_legendre

#: Smallest exponent served: the tanh-sinh tail beyond TS_REACH, ~exp(-690 (1 - 2/p)), is
#: then below 1e-27 of the integral.
P_MIN = 2.2
#: Tanh-sinh step and reach in ``t`` (nodes ``z0 (1 + tanh(pi/2 sinh t))/2``): at
#: ``|t| = 6`` the distance to the launch is ``~e^-630`` of ``z0`` (no underflow).
TS_STEP = 1.0 / 64.0
TS_REACH = 6.0
#: Gauss–Legendre nodes for ``I = int cosh^p`` on ``[z, z0]`` (length <= z0 <= 4.1 for theta
#: <= 89 deg; branch points at ``i pi/2``: Bernstein ``rho >= 1.6``, error < 1e-24).
I_NODES = 64
#: Descent panels: width and nodes (integrand singularities at ``Im z >= pi/p >= pi/4``:
#: ``rho >= 4.5``, error ``rho^-48 < 1e-31``).
PANEL = 0.5
PANEL_NODES = 24
#: Descent panels at most (the fall from the apex is ~H_inf + a few in ``|z|``).
MAX_PANELS = 400


def _cosh_p_integral(start: np.ndarray, width: np.ndarray, p: float, nodes: int) -> np.ndarray:
    """``|int cosh^p|`` over ``[start, start + width]`` (``width`` may be negative), elementwise.

    One Gauss–Legendre rule of ``nodes`` nodes; the width is given, not formed from two end
    points, so the integral keeps its relative precision however narrow the interval.
    """
    x, w = gauss_legendre(nodes)
    half = 0.5 * np.asarray(width, dtype=float)
    z = np.asarray(start, dtype=float)[..., None] + half[..., None] * (1.0 + x)
    return (np.cosh(z) ** p @ w) * np.abs(half)


def _ascent(z0: float, p: float) -> tuple[np.ndarray, float]:
    """Integrals of ``v^2, v, v^2 sech z, v^2 tanh z`` over ``[0, z0]`` and ``I(0)``."""
    t = np.arange(-TS_REACH, TS_REACH + TS_STEP / 2, TS_STEP)
    arg = 0.5 * np.pi * np.sinh(t)
    # z0 - z and z, each without cancellation: (1 - tanh a)/2 = 1/(1 + e^{2a}).
    gap = z0 / (1.0 + np.exp(2.0 * arg))
    z = z0 / (1.0 + np.exp(-2.0 * arg))
    weight = TS_STEP * 0.5 * np.pi * np.cosh(t) / np.cosh(arg) ** 2 * (0.5 * z0)
    # I(z) from the launch down by the gap: relative precision as the gap vanishes.
    inner = _cosh_p_integral(np.full_like(z, z0), -gap, p, I_NODES)
    v = np.cosh(z) * (p * inner) ** (-1.0 / p)
    v2 = v * v
    sums = np.array(
        [weight @ v2, weight @ v, weight @ (v2 / np.cosh(z)), weight @ (v2 * np.tanh(z))]
    )
    i0 = float(_cosh_p_integral(0.0, z0, p, I_NODES))
    return sums, i0


def _descent_panel(a: float, b: float, i_a: float, p: float) -> np.ndarray:
    """Integrals of ``v^2, v, v^2 sech, v^2 tanh`` over ``[a, b]`` (``|z|``), ``I(a) = i_a``."""
    x, w = gauss_legendre(PANEL_NODES)
    half = 0.5 * (b - a)
    z = 0.5 * (a + b) + half * x
    inner = i_a + _cosh_p_integral(np.full_like(z, a), z - a, p, PANEL_NODES)
    v = np.cosh(z) * (p * inner) ** (-1.0 / p)
    v2 = v * v
    return half * np.array([w @ v2, w @ v, w @ (v2 / np.cosh(z)), w @ (v2 * np.tanh(z))])


def _excess_drop(z: float, a: float, i_a: float, p: float, rest: float) -> float:
    """The drop over ``[a, z]`` less the height still to fall."""
    return float(_descent_panel(a, z, i_a, p)[3]) - rest


def limit_flight(theta: float, p: float) -> dict[str, float]:
    """The flight from infinite launch speed at angle ``theta`` (terminal-speed units).

    Parameters
    ----------
    theta : float
        Launch angle, radians, in ``(0, pi/2)`` (accuracy stated for 1 to 89 degrees).
    p : float
        Velocity exponent, ``P_MIN <= p <= 4``.

    Returns
    -------
    dict
        ``arc_length`` (``v_t^2/g``), ``flight_time`` (``v_t/g``), ``range``,
        ``max_height`` (``v_t^2/g``), ``impact_speed`` (``v_t``) and ``impact_angle``
        (radians below the horizontal): the limits of the finite-``beta`` flight in these
        units as ``beta -> infinity``, except the arc length, which converges as
        ``beta^-(1-2/p)`` (module notes).  Relative error ~1e-14.

    Raises
    ------
    ValueError
        If ``p`` or ``theta`` is outside the range served.
    """
    if not P_MIN <= p <= 4.0:
        raise ValueError(f"p = {p!r}: the limit flight is served for {P_MIN} <= p <= 4")
    if not 0.0 < theta < np.pi / 2:
        raise ValueError(f"theta = {theta!r} rad: must lie strictly between 0 and pi/2")
    z0 = float(np.arcsinh(np.tan(theta)))
    up, i0 = _ascent(z0, p)
    height = up[3]
    total = up[:3].copy()
    drop, i_a, a = 0.0, i0, 0.0
    for _ in range(MAX_PANELS):
        b = a + PANEL
        part = _descent_panel(a, b, i_a, p)
        if drop + part[3] >= height:
            z_f = brentq(
                _excess_drop,
                a,
                b,
                args=(a, i_a, p, height - drop),
                xtol=1e-15,
                rtol=4 * np.finfo(float).eps,
                maxiter=200,
            )
            total += _descent_panel(a, z_f, i_a, p)[:3]
            i_f = i_a + float(_cosh_p_integral(a, z_f - a, p, PANEL_NODES))
            return {
                "arc_length": float(total[0]),
                "flight_time": float(total[1]),
                "range": float(total[2]),
                "max_height": float(height),
                "impact_speed": float(np.cosh(z_f) * (p * i_f) ** (-1.0 / p)),
                "impact_angle": float(2.0 * np.arctan(np.tanh(0.5 * z_f))),
            }
        total += part[:3]
        drop += part[3]
        i_a += float(_cosh_p_integral(a, PANEL, p, PANEL_NODES))
        a = b
    raise RuntimeError("limit flight did not land")  # pragma: no cover


def limit_arc_length(theta: float, p: float) -> float:
    """``L_inf(theta)``, the arc length from infinite launch speed, in ``v_t^2/g``."""
    return limit_flight(theta, p)["arc_length"]


def limit_slope(theta: float, p: float, h: float = DIFF_STEP) -> float:
    """``dL_inf/dtheta`` by the five-point central difference (error ``O(h^4)``)."""
    f = [limit_arc_length(theta + k * h, p) for k in (-2.0, -1.0, 1.0, 2.0)]
    return (f[0] - 8.0 * f[1] + 8.0 * f[2] - f[3]) / (12.0 * h)


def limit_optimum(p: float) -> dict[str, float]:
    """``theta_inf(p)``, the angle that maximises ``L_inf``, and ``L_inf`` there.

    The root of :func:`limit_slope` on 30 to 88 degrees (Brent, ``xtol = 1e-13`` rad); its
    uncertainty is the change of the root when the difference step is halved (the
    truncation it measures), at least the root's tolerance.

    Returns
    -------
    dict
        ``p``, ``theta_inf_deg``, ``theta_inf_err_deg``, ``arc_length_inf`` (``v_t^2/g``).
    """
    lo, hi = np.radians(30.0), np.radians(88.0)
    root = brentq(limit_slope, lo, hi, args=(p,), xtol=1e-13, rtol=1e-14)
    fine = brentq(lambda t: limit_slope(t, p, DIFF_STEP / 2), root - 1e-6, root + 1e-6, xtol=1e-13)
    return {
        "p": float(p),
        "theta_inf_deg": float(np.degrees(fine)),
        "theta_inf_err_deg": float(max(np.degrees(abs(fine - root)), np.degrees(1e-13))),
        "arc_length_inf": limit_arc_length(fine, p),
    }


def limit_curve(p_values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``theta_inf`` (degrees) and ``L_inf`` (``v_t^2/g``) at each exponent of ``p_values``.

    For the figure of ``theta*`` against ``beta``: the asymptote that ``theta*(beta)`` reaches
    for ``p > 2``.  Every ``p`` must satisfy ``P_MIN <= p <= 4``; ~0.1 s each.
    """
    rows = [limit_optimum(float(p)) for p in np.atleast_1d(p_values)]
    return (
        np.array([r["theta_inf_deg"] for r in rows]),
        np.array([r["arc_length_inf"] for r in rows]),
    )


def limit_approach(p: float) -> dict[str, float]:
    r"""How the finite-``beta`` optimum approaches the limit: the first-order coefficients.

    The flight at finite ``beta`` is the limit flight less its first stretch, the straight
    line ``s = beta^-(1-2/p)/(p-2)`` on which the speed falls from infinity to ``V``, and
    less the last stretch of its fall, the height ``s sin(theta)`` that the line climbed,
    fallen at the impact angle ``phi_f``:

    .. math::

        L_\beta(\theta)\,\beta^{2/p} = L_\infty(\theta) - s\,g(\theta) + o(s),\qquad
        g(\theta) = 1 + \frac{\sin\theta}{\sin\varphi_f(\theta)} .

    Hence ``theta*(beta) = theta_inf + s g'(theta_inf)/L_inf''(theta_inf)`` and ``L* beta^(2/p)
    = L_inf* - s g(theta_inf)``, to first order in ``s``.  ``g'`` and ``L_inf''`` by
    central differences (step 1e-3 rad; relative error ~1e-6, ample for a coefficient).

    Returns
    -------
    dict
        :func:`limit_optimum`'s entries, and ``g``, ``theta_coeff_deg`` (``theta*(beta) -
        theta_inf ~ theta_coeff_deg beta^-(1-2/p)``, degrees) and ``length_coeff``
        (``L* beta^(2/p) - L_inf* ~ length_coeff beta^-(1-2/p)``).
    """
    out = limit_optimum(p)
    theta = np.radians(out["theta_inf_deg"])
    h = DIFF_STEP

    def g(t: float) -> float:
        return 1.0 + np.sin(t) / np.sin(limit_flight(t, p)["impact_angle"])

    slope_g = (g(theta + h) - g(theta - h)) / (2.0 * h)
    curv = (
        limit_arc_length(theta + h, p)
        - 2.0 * limit_arc_length(theta, p)
        + limit_arc_length(theta - h, p)
    ) / h**2
    out["g"] = float(g(theta))
    out["theta_coeff_deg"] = float(np.degrees(slope_g / curv) / (p - 2.0))
    out["length_coeff"] = float(-g(theta) / (p - 2.0))
    return out
