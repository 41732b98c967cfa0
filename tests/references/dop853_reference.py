"""Time-domain reference solver: one ``scipy.integrate.solve_ivp`` per angle (DOP853).

This is the method a careful user would write, and it serves two purposes: it is the baseline of
the benchmark (``benchmarks/engine.py``) and an independent check of the fast engine in the
tests.  It is test code, not part of the package: users have :func:`arcmax.sweep`.  It
integrates, in physical units,

.. math::

    \\ddot{\\mathbf r} = -g\\,\\hat{\\mathbf y} - n\\,|\\mathbf v|^{p-1}\\mathbf v, \\qquad
    \\dot s = |\\mathbf v|,

from ``r(0) = 0``, ``v(0) = v0 (cos theta, sin theta)`` with DOP853, in two legs that meet at
the apex.  Near the vertical the speed ``|v| = (v_x^2 + v_y^2)^(1/2)`` (the integrand of ``s``)
bends sharply at the apex, where ``v_y`` changes sign, and in the vertical throw it has a kink
(``|v_y|``); a step that straddles the apex fits a polynomial across that bend, and its error
(up to 2e-9 relative in ``s`` at 90 degrees, quadratic drag) escapes the error control and
depends on where the steps fall.  So no step straddles it: a first pass finds the apex time
``t_a`` (the event ``v_y = 0``), the ascent is integrated again over exactly ``[0, t_a]``
(the last step is cut to end there), and the descent starts from that state and ends at the
landing event ``y = 0`` (falling).  Each leg's integrand is smooth on the leg.

Accuracy: set by ``rtol``/``atol`` (default 1e-12 / 1e-14 relative to the flight's scales:
``v0^2/g sin(theta)`` for lengths, ``sin^2`` for heights).  At 1e-13 / 1e-15, against the
vertical throw's closed forms and 40-digit mpmath: 1e-14 at 90 degrees and a few 1e-13 at
most angles; near the vertical under strong drag the long fall at terminal speed adds up to
1.3e-10 (quadratic, ``beta = 408``, 89.99999 degrees), where the mpmath references
(``mp_reference.py``) are the ones to compare with.  It is slow by design: a Python loop over
angles with a Python right-hand side.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from scipy.integrate import solve_ivp

from arcmax.params import LaunchProblem, check_angles, make_medium

COLUMNS = ("arc_length", "flight_time", "range", "max_height", "impact_speed", "impact_angle_deg")


def _solve_one(medium: LaunchProblem, theta: float, rtol: float, atol: float) -> tuple[float, ...]:
    n, g, p, v0 = medium.n, medium.g, medium.p, medium.v0
    L, T = medium.length_scale, medium.time_scale

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        vx, vy = y[2], y[3]
        speed = np.hypot(vx, vy)
        drag = n * speed ** (p - 1.0) if (n > 0.0 and speed > 0.0) else 0.0
        return [vx, vy, -drag * vx, -g - drag * vy, speed]

    def land(_t: float, y: np.ndarray) -> float:
        return y[1]

    land.terminal = True  # type: ignore[attr-defined]
    land.direction = -1.0  # type: ignore[attr-defined]

    def apex(_t: float, y: np.ndarray) -> float:
        return y[3]

    apex.terminal = True  # type: ignore[attr-defined]
    apex.direction = -1.0  # type: ignore[attr-defined]

    # Upper bound on the flight time: the vacuum's, plus a fall from the vacuum apex at the
    # terminal speed (g/n)^(1/p); drag only shortens the ascent and lowers the apex.
    t_max = 4.0 * T
    if n > 0.0:
        v_term = (g / n) ** (1.0 / p)
        t_max += 2.0 * (0.5 * v0**2 / g) / v_term
    y0 = [0.0, 0.0, v0 * np.cos(theta), v0 * np.sin(theta), 0.0]
    # Absolute tolerances follow the flight's own scales, so that a grazing shot (height
    # ~ sin^2 theta) is resolved as well as a steep one.
    s = max(np.sin(theta), 1e-300)
    scale = np.array([L * s, L * s * s, v0, v0 * s, L * s])
    options = {"method": "DOP853", "rtol": rtol, "atol": atol * scale}
    first = solve_ivp(rhs, (0.0, t_max), y0, events=apex, **options)
    if first.status != 1 or len(first.t_events[0]) == 0:  # pragma: no cover - defensive
        raise RuntimeError(f"reference solver found no apex at theta={theta!r}: {first.message}")
    t_apex = first.t_events[0][0]
    up = solve_ivp(rhs, (0.0, t_apex), y0, **options)
    top = up.y[:, -1]
    down = solve_ivp(rhs, (t_apex, t_apex + t_max), top, events=land, **options)
    if down.status != 1 or len(down.t_events[0]) == 0:  # pragma: no cover - defensive
        raise RuntimeError(f"reference solver did not land at theta={theta!r}: {down.message}")
    state = down.y_events[0][0]
    t_flight = down.t_events[0][0]
    h = top[1]
    vx, vy = state[2], state[3]
    return (
        state[4],
        t_flight,
        state[0],
        h,
        float(np.hypot(vx, vy)),
        float(np.degrees(np.arctan2(-vy, vx))),
    )


def reference_sweep(
    model: str,
    theta_rad: ArrayLike,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
    rtol: float = 1e-12,
    atol: float = 1e-14,
) -> dict[str, np.ndarray]:
    """Integrate one trajectory per angle with DOP853 and return the quantities.

    Parameters
    ----------
    model, n, v0, g, p
        As for :func:`arcmax.sweep`.
    theta_rad : array_like
        Launch angles in radians, ``0 < theta <= pi/2``.
    rtol, atol : float
        Tolerances of ``solve_ivp``; ``atol`` is relative to the scales ``v0^2/g`` (lengths)
        and ``v0`` (speeds).

    Returns
    -------
    dict of numpy.ndarray
        The keys of :data:`COLUMNS`, in physical units (m, s, m/s, degrees).
    """
    medium = make_medium(model, n=n, v0=v0, g=g, p=p)
    theta = check_angles(theta_rad)
    rows = np.array([_solve_one(medium, float(t), rtol, atol) for t in theta])
    return {name: rows[:, i] for i, name in enumerate(COLUMNS)}
