"""Drag along the velocity, ``F/m = -beta |v|^(p-1) v``: the hodograph method (``v0 = g = 1``).

Write the velocity's direction ``phi`` through ``z = artanh(sin phi)`` (so ``dz = dphi/cos phi``,
``cosh z = sec phi``).  Along the path ``z`` falls monotonically from ``z0 = artanh(sin theta)``
at launch through 0 at the apex.  The horizontal velocity ``u`` obeys
``d(u^-p)/dz = -p beta cosh^p z``, so with ``c = cos theta``

.. math::

    u(z)^{-p} = c^{-p}\\,q(z),\\qquad
    q(z) = 1 + p\\beta\\int_z^{z_0} (c\\cosh\\zeta)^p\\,d\\zeta,\\qquad
    v(z) = c\\cosh z\\; q(z)^{-1/p},

which is closed-form for ``p = 1`` and ``p = 2`` and a quadrature of an entire function
otherwise.  Every flight quantity is then a one-dimensional quadrature in ``z``:

.. math::

    ds = v^2\\,|dz|,\\quad dt = v\\,|dz|,\\quad dx = v^2\\operatorname{sech}z\\,|dz|,\\quad
    dy = -v^2\\tanh z\\,|dz| ,

and the landing ``z_f < 0`` is the root of ``H = \\int_{z_f}^0 v^2 |\\tanh z|\\,dz`` where
``H`` is the apex height.

Numerics (derivation: the documentation's numerics page).  Composite Gauss–Legendre panels
(:mod:`arcmax.core.panels`), marched panel by panel with the elements (angle, drag number,
exponent) in arrays: the elements with ``p`` exactly 1 or 2 in a group each (no ``pow``), all
others in one march, in blocks of :data:`BLOCK` elements.  The ascent runs from ``z0`` down
to 0 on panels that grow geometrically from width ``1/(p beta)`` (``q`` has a branch point
that far beyond ``z0``); the descent from 0 until the drop in height exceeds ``H``, whose
root in the last panel :mod:`arcmax.core.landing` finds.  Far down a long fall (``|z| >=
19``) the speed is known in closed form and :mod:`arcmax.core.terminal_tail` sums the rest.

Accuracy: relative error below 1e-12 for ``0 < beta <= 1e6``, ``0.25 <= p <= 4`` and
``0 < theta < pi/2`` (checked against the DOP853 reference and two mpmath references in the
tests, ``tests/test_engine_speedpath.py`` over the whole domain; measured 1e-13 or better).
``theta = pi/2`` is handled by :mod:`arcmax.core.vertical`.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight
from arcmax.core.landing import _land
from arcmax.core.panels import MAX_WIDTH, _max_width, _Panels
from arcmax.core.terminal_tail import KAPPA_TAIL, TAIL_Z, _tail

#: Elements marched together, at most: a panel's fixed cost (some 30 numpy calls, ~30 us) is
#: then under a tenth of its arithmetic (~120 ns an element), and its node arrays,
#: ``(order, BLOCK)``, stay in the last-level cache.
BLOCK = 2048
#: Hard cap on panels per leg: guards against a parameter regime outside the promise.
MAX_PANELS = 20000


def _ascent(
    med: _Panels, c: np.ndarray, p: np.ndarray, pb: np.ndarray, z0: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """March from ``z0`` down to 0; returns the four integrals ``(4, k)`` and ``q(0)``.

    The running elements' arrays stay contiguous: they are compacted when some reach the
    apex, not gathered and scattered on every panel.
    """
    k = len(z0)
    idx, top, width = np.arange(k), z0, np.minimum(_max_width(p), 1.0 / pb)
    part, q = np.zeros((4, k)), np.ones(k)
    acc, q_apex = np.empty((4, k)), np.empty(k)
    for _ in range(MAX_PANELS):
        a = np.maximum(top - width, 0.0)
        sums, _, _ = med.panel(c, p, pb, a, top, q, from_top=True)
        part += sums[:4]
        q = sums[4]
        apex = a == 0.0
        if apex.all() and len(idx) == k:
            return part, q
        if apex.any():
            acc[:, idx[apex]], q_apex[idx[apex]] = part[:, apex], q[apex]
            if apex.all():
                return acc, q_apex
            more = ~apex
            idx, c, p, pb, a, width, part, q = _keep(more, idx, c, p, pb, a, width, part, q)
        top, width = a, np.minimum(2.0 * width, _max_width(p))
    raise RuntimeError("ascent did not reach the apex: parameters outside the method's range")


def _keep(mask: np.ndarray, *arrays: np.ndarray) -> list[np.ndarray]:
    """The columns (last axis) of ``arrays`` where ``mask`` holds."""
    return [x[..., mask] for x in arrays]


def hodograph_flight(theta: np.ndarray, beta: float | np.ndarray, p: float | np.ndarray) -> Flight:
    """Flight quantities for drag ``beta |v|^(p-1) v`` (``beta > 0``, ``0 < theta < pi/2``).

    Parameters
    ----------
    theta : numpy.ndarray
        Launch angles, radians, strictly between 0 and ``pi/2``.
    beta : float or numpy.ndarray
        Drag number ``n v0^p / g > 0``: one for all angles, or one per angle (same shape as
        ``theta``).
    p : float or numpy.ndarray
        Velocity exponent ``> 0`` (the promise covers 0.25 to 4): one for all angles, or one
        per angle.

    Returns
    -------
    Flight
        Dimensionless quantities (``v0 = g = 1``); see the module docstring for the method
        and its accuracy.

    Notes
    -----
    Elements with ``p`` exactly 1 or 2 are marched in a group per exponent with the closed
    form of ``q``; all other elements, whatever their ``beta`` and ``p``, in one march with
    the Gauss rule for ``q``.  Each element's arithmetic is the same as in a call of its own,
    to the bit: the sums over a panel's nodes run in one order whatever the batch (see
    :meth:`_Panels.integrate`).
    """
    theta = np.asarray(theta, dtype=float)
    beta = np.broadcast_to(np.asarray(beta, dtype=float), theta.shape)
    p = np.broadcast_to(np.asarray(p, dtype=float), theta.shape)
    out = Flight.empty(len(theta))
    general = np.ones(len(theta), dtype=bool)
    for closed in (1.0, 2.0):
        group = p == closed
        general &= ~group
        if group.any():
            out.put(group, _blocks(_Panels(closed), theta[group], beta[group], p[group]))
    if general.any():
        out.put(general, _blocks(_Panels(None), theta[general], beta[general], p[general]))
    return out


def _blocks(med: _Panels, theta: np.ndarray, beta: np.ndarray, p: np.ndarray) -> Flight:
    """:func:`_march` on consecutive blocks of :data:`BLOCK` elements."""
    if len(theta) <= BLOCK:
        return _march(med, theta, beta, p)
    out = Flight.empty(len(theta))
    for lo in range(0, len(theta), BLOCK):
        part = slice(lo, lo + BLOCK)
        out.put(part, _march(med, theta[part], beta[part], p[part]))
    return out


def _march(med: _Panels, theta: np.ndarray, beta: np.ndarray, p: np.ndarray) -> Flight:
    """The ascent, descent and landing of every element at once (``p`` per element).

    The descent keeps the running elements' state in contiguous arrays, compacted when some
    land in a panel or reach the terminal tail; the landings found in every panel are
    solved together at the end (:func:`arcmax.core.landing._land`), from copies of their
    panels' node values.
    """
    pb = p * beta
    c = np.cos(theta)
    z0 = np.arcsinh(np.tan(theta))
    k = len(theta)

    up, q = _ascent(med, c, p, pb, z0)
    out = Flight.empty(k)
    cap = _max_width(p)
    # The running elements: index, parameters, apex height, q, terminal speed, widest
    # panels (before and beyond TAIL_Z), the next panel's width (the first mirrors the
    # scale of the ascent near the apex) and start, the drop, arc length, time and range.
    run = [np.arange(k), c, p, pb, up[3], q, beta ** (-1.0 / p), cap]
    run += [np.maximum(cap, MAX_WIDTH / p), np.minimum(cap, np.maximum(z0, 1e-300))]
    run += [np.zeros(k), np.zeros(k), up[:3].copy()]
    landing = []
    for _ in range(MAX_PANELS):
        idx, c, p, pb, height, q, v_t, cap, tail_width, width, a, drop, total = run
        b = a + width
        sums, v_b, dy = med.panel(c, p, pb, a, b, q, from_top=False)
        rest = height - drop
        drop = drop + sums[3]
        lands = drop >= height
        if lands.any():  # landed in [a, b]: the landing's arguments, for one call at the end
            landing.append(_keep(lands, idx, total, c, p, pb, a, b, q, rest, dy))
        total = total + sums[:3]
        kappa = med.power(v_t / v_b, p) - 1.0
        terminal = (b >= TAIL_Z) & (np.abs(kappa) <= KAPPA_TAIL) & ~lands
        if terminal.any():
            at = _keep(terminal, height - drop, b, v_t, kappa, p)
            part, v_f, z_f = _tail(*at)
            _finish(out, idx[terminal], total[:, terminal] + part, v_f, z_f)
        grow = np.minimum(2.0 * width, np.where(b >= TAIL_Z, tail_width, cap))
        run = [idx, c, p, pb, height, sums[4], v_t, cap, tail_width, grow, b, drop, total]
        more = ~(lands | terminal)
        if not more.any():
            break
        if not more.all():
            run = _keep(more, *run)
    else:
        raise RuntimeError("descent did not land: parameters outside the method's range")
    if landing:
        idx, total, *at = [np.concatenate(x, axis=-1) for x in zip(*landing, strict=True)]
        z_f, part, v_f = _land(med, *at)
        _finish(out, idx, total + part[:3], v_f, z_f)
    out.max_height[:] = up[3]
    return out


def gudermannian(z: np.ndarray) -> np.ndarray:
    """``gd(z) = atan(sinh z) = 2 atan(tanh(z/2))``: the direction angle for a given ``z``."""
    return 2.0 * np.arctan(np.tanh(0.5 * z))


def _finish(out: Flight, idx: np.ndarray, totals: np.ndarray, v_f, z_f) -> None:
    """Store landed angles: ``totals`` = arc length, time, range; impact speed and ``z``."""
    out.arc_length[idx] = totals[0]
    out.flight_time[idx] = totals[1]
    out.range[idx] = totals[2]
    out.impact_speed[idx] = v_f
    out.impact_angle[idx] = gudermannian(z_f)
