"""The landing of the hodograph march (:mod:`arcmax.core.hodograph`): the root of the drop.

In the panel where the drop in height passes the apex height, the root of the interpolant's
height balance is the first guess, one fresh Gauss rule on ``[a, z]`` gives the integrals
there to relative precision however small ``z - a`` is, and a second-order Taylor step
carries them to the root (:func:`_land`).
"""

from __future__ import annotations

import numpy as np

from arcmax.core.panels import _Panels

#: Gauss rules for the landing root at most (one from the interpolant's guess, as a rule).
NEWTON_STEPS = 60
#: The landing's Taylor step is taken once ``|dz|`` times the integrands' rate of change is
#: at most this: the second-order series then leaves ``O(1e-18)`` relative.
LAND_REACH = 1e-6
#: Newton steps on the panel's interpolant for the landing's first guess (quadratic
#: convergence from the linear start between node values, ~1e-2 of the width, to 1e-9 of
#: it or better over the promised domain: one Gauss rule then lands, see :data:`LAND_REACH`).
GUESS_STEPS = 2


def _land(
    med: _Panels,
    c: np.ndarray,
    p: np.ndarray,
    pb: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    q_a: np.ndarray,
    remaining: np.ndarray,
    dy: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve ``int_a^z v^2 tanh = remaining`` for ``z`` in ``[a, b]``.

    The first guess is the root of the integral of the panel's interpolant of the drop
    integrand (``dy``, its values at the nodes), found by safeguarded Newton steps on that
    polynomial, to 1e-9 of the panel's width or better (:data:`GUESS_STEPS`,
    :func:`_interpolant_root`).  A fresh Gauss rule on ``[a, z]`` then gives the integrals
    and the speed at ``z`` to relative precision however small ``z - a`` is, and the
    Newton correction ``dz`` of the height equation, taken to second order.  Once ``dz`` is
    within :data:`LAND_REACH` of the integrands' own scale of variation (``|dz| (1 + beta
    v^p + 1/z) <= LAND_REACH``), the integrals and the speed are carried from ``z`` to
    ``z + dz`` by their Taylor series to second order, whose remainder ``O(LAND_REACH^3)``
    is below rounding; otherwise the step is taken (or the bracket bisected) and the rule
    applied again.  One rule suffices for a guess from the interpolant; more only where it
    is poor.  Returns ``z``, the integrals ``(5, k)`` over ``[a, z]`` and the speed at ``z``.
    """
    half = 0.5 * (b - a)
    x = _interpolant_root(med, dy, remaining / half)
    z = a + half * (1.0 + x)
    lo, hi = a.copy(), b.copy()
    z_out = z.copy()
    sums_out = np.empty((5, len(a)))
    v_out = np.empty(len(a))
    todo = np.arange(len(a))
    for _ in range(NEWTON_STEPS):
        zt, pt = z[todo], p[todo]
        sums, v, _ = med.panel(c[todo], pt, pb[todo], a[todo], zt, q_a[todo], from_top=False)
        resid = sums[3] - remaining[todo]
        lo[todo] = np.where(resid < 0, zt, lo[todo])
        hi[todo] = np.where(resid > 0, zt, hi[todo])
        t = np.tanh(zt)
        sech2 = 1.0 - t * t
        drag = (pb[todo] / pt) * med.power(v, pt)  # beta v^p
        rate = t - drag  # d log v / dz
        v2 = v * v
        g4 = v2 * t
        d4 = v2 * (2.0 * rate * t + sech2)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            dz = np.where(g4 > 0, -resid / g4, np.inf)
            dz = dz - 0.5 * d4 * dz * dz / g4
            reach = np.abs(dz) * (1.0 + drag + 1.0 / zt)
        done = (reach <= LAND_REACH) | (resid == 0.0)
        dz = np.where(resid == 0.0, 0.0, dz)
        fin = todo[done]
        if fin.size:
            d, r, s2, tt = dz[done], rate[done], sech2[done], t[done]
            vv, w2 = v[done], v2[done]
            sech = np.sqrt(s2)
            half_d2 = 0.5 * d * d
            rate_d = s2 - pt[done] * drag[done] * r  # d rate / dz
            sums_out[:, fin] = sums[:, done]
            sums_out[0, fin] += w2 * (d + 2.0 * r * half_d2)
            sums_out[1, fin] += vv * (d + r * half_d2)
            sums_out[2, fin] += w2 * sech * (d + (2.0 * r - tt) * half_d2)
            sums_out[3, fin] += w2 * (tt * d + (2.0 * r * tt + s2) * half_d2)
            v_out[fin] = vv * (1.0 + r * d + (r * r + rate_d) * half_d2)
            z_out[fin] = zt[done] + d
        step = ~done
        if not step.any():
            return z_out, sums_out, v_out
        nxt = todo[step]
        newton = zt[step] + dz[step]
        inside = (newton > lo[nxt]) & (newton < hi[nxt])
        z[nxt] = np.where(inside, newton, 0.5 * (lo[nxt] + hi[nxt]))
        todo = nxt
    raise RuntimeError("landing root did not converge")  # pragma: no cover


def _interpolant_root(
    med: _Panels, dy: np.ndarray, target: np.ndarray, steps: int = GUESS_STEPS
) -> np.ndarray:
    """``x`` in ``[-1, 1]`` where the integral from -1 of the interpolant of ``dy`` is ``target``.

    ``dy`` holds values at the panel's nodes (one column per element), ``target`` the
    integral sought in the panel's local units.  That integral ``F`` is a polynomial of
    degree ``order`` with ``F(-1) = 0``, increasing (``dy >= 0``); its values at the nodes
    are the cumulative sums ``S @ dy``, so ``F`` and its derivative (the interpolant) are
    evaluated anywhere by the barycentric formula on ``{-1, nodes}`` and on the nodes
    (:func:`arcmax.core.quadrature.barycentric_weights`).  The start is linear between the
    values at the two nodes that bracket the root; then ``steps`` Newton steps on ``F``
    (:data:`GUESS_STEPS`; each squares the error, down to the interpolant's), kept inside
    that bracket as they shrink it (bisection when a step leaves it).
    """
    dy = np.ascontiguousarray(dy)  # einsum sums a column's nodes in another order otherwise
    m = dy.shape[1]
    if m == 1:  # as two columns, like a lone element's panel (:meth:`_Panels.panel`)
        return _interpolant_root(med, np.repeat(dy, 2, axis=1), np.repeat(target, 2), steps)[:1]
    cumul = np.concatenate(
        [np.zeros((1, m)), np.einsum("ij,jk->ik", med.cum, dy), med.integrate(dy)[None]]
    )
    nodes = med.ends
    cols = np.arange(m)
    j = np.clip((cumul < target).sum(axis=0) - 1, 0, nodes.size - 2)
    c_lo, c_hi = cumul[j, cols], cumul[j + 1, cols]
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.clip(np.where(c_hi > c_lo, (target - c_lo) / (c_hi - c_lo), 0.5), 0.0, 1.0)
    lo, hi = nodes[j], nodes[j + 1]  # F is increasing: the root lies between them
    x = lo + (hi - lo) * frac
    values = cumul[:-1]  # F at -1 and at the nodes
    work = med.scratch(m, 2, med.order + 1)
    for _ in range(steps):
        resid = _barycentric(med.bary_f, nodes[:-1, None], values, x, work) - target
        slope = _barycentric(med.bary_x, med.x, dy, x, [w[:-1] for w in work])
        lo = np.where(resid < 0, x, lo)
        hi = np.where(resid > 0, x, hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = x - resid / slope
        x = np.where((newton >= lo) & (newton <= hi), newton, 0.5 * (lo + hi))
    return x


def _barycentric(
    weights: np.ndarray,
    points: np.ndarray,
    values: np.ndarray,
    x: np.ndarray,
    work: list[np.ndarray],
) -> np.ndarray:
    """The polynomial through ``(points, values[:, i])`` at ``x[i]``, per column ``i``.

    The second (true) barycentric formula, stable for any ``x`` in the interval; an ``x``
    on a point is moved off it by ``1e-300``, where the formula returns that point's value
    to rounding.  ``work``: two arrays of the shape of ``values``.
    """
    r, prod = work
    np.subtract(x, points, out=r)
    r[r == 0.0] = 1e-300
    np.divide(weights, r, out=r)
    np.multiply(r, values, out=prod)
    return prod.sum(axis=0) / r.sum(axis=0)
