"""Independent reference for optima under strong drag: DOP853 with the variational equation.

Test code, sharing nothing with the engine.  In units ``v0 = g = 1`` (``n = beta``) it
integrates, with ``scipy.integrate.solve_ivp`` (DOP853, ``rtol`` 1e-12, ``atol`` 1e-20),

.. math::

    \\dot{\\mathbf r} = \\mathbf v, \\quad
    \\dot{\\mathbf v} = -\\hat{\\mathbf y} - \\beta |\\mathbf v|^{p-1} \\mathbf v, \\quad
    \\dot s = |\\mathbf v|,

together with the derivatives of ``r``, ``v`` and ``s`` with respect to the launch angle
(the variational equation, from ``d/dtheta`` of the initial velocity), to the landing event
``y = 0``.  The slope of the arc length is then ``dL/dtheta = ds/dtheta + |v| dT/dtheta`` with
``dT/dtheta = -(dy/dtheta)/v_y`` at landing, and ``theta*`` is its root (Brent, to 1e-13 rad).
Unlike a difference of ``L``, the slope does not lose digits where ``L`` is flat, so the
root is resolved to about 1e-9 deg; this works for drag numbers far beyond the engine's
``beta <= 1e6`` (the optimum of ``p > 2`` approaches its limit as ``beta^-(1 - 2/p)``, and
the tests extrapolate from ``beta`` up to 1e14).  About 0.3 s an angle at ``beta = 1e12``.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq


def _rhs(_t, s, p, beta):
    _x, _y, vx, vy, _dx, _dy, dvx, dvy, _s, _ds = s
    speed = math.hypot(vx, vy)
    k = beta * speed ** (p - 1.0)
    v_dot_dv = vx * dvx + vy * dvy
    c = (p - 1.0) * v_dot_dv / (speed * speed)  # d|v|^(p-1) / |v|^(p-1), per unit d
    return [
        vx,
        vy,
        -k * vx,
        -k * vy - 1.0,
        dvx,
        dvy,
        -k * (dvx + c * vx),
        -k * (dvy + c * vy),
        speed,
        v_dot_dv / speed,
    ]


def _landing(_t, s, _p, _beta):
    return s[1]


_landing.terminal = True
_landing.direction = -1


def arc_length_slope(theta: float, p: float, beta: float) -> float:
    """``dL/dtheta`` (length per radian, ``v0 = g = 1``) at launch angle ``theta`` (radians)."""
    s0 = [0.0, 0.0, math.cos(theta), math.sin(theta), 0.0, 0.0, -math.sin(theta)]
    s0 += [math.cos(theta), 0.0, 0.0]
    sol = solve_ivp(
        _rhs,
        (0.0, 1e7),
        s0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-20,
        events=_landing,
        args=(p, beta),
    )
    _x, _y, vx, vy, _dx, dy, _dvx, _dvy, _s, ds = sol.y_events[0][0]
    return ds + math.hypot(vx, vy) * (-dy / vy)


def theta_max_deg(p: float, beta: float, lo_deg: float, hi_deg: float) -> float:
    """``theta*`` in degrees: the root of the slope between ``lo_deg`` and ``hi_deg``, which
    must bracket it (the slope positive below, negative above)."""
    f = lambda th: arc_length_slope(th, p, beta)  # noqa: E731
    root = brentq(f, math.radians(lo_deg), math.radians(hi_deg), xtol=1e-13, rtol=1e-15)
    return math.degrees(root)


def aitken(values: np.ndarray) -> float:
    """The limit of a sequence converging geometrically (the last three of ``values``)."""
    a, b, c = (float(v) for v in values[-3:])
    return c - (c - b) ** 2 / ((c - b) - (b - a))
