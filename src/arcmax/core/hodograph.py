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

Numerics.  Composite Gauss–Legendre panels, marched panel by panel with the elements (angle,
drag number and exponent) in arrays, no loop over angles or points: the elements with ``p``
exactly 1 or 2 in a group each (no ``pow`` in ``(c cosh z)^p`` and ``q^(-1/p)``), all others
in one march with ``p`` per element, each in blocks of :data:`BLOCK` elements whose node
arrays stay in cache.  ``q`` at the nodes is the integral of the panel's interpolant of
``(c cosh z)^p`` (:func:`arcmax.core.quadrature.cumulative_matrix`): that function is
analytic in ``|Im z| < pi/2`` (entire for p = 1, 2) and grows like ``e^{p z}``, so on panels of
width :data:`MAX_WIDTH` (narrower for ``p >`` :data:`MAX_GROWTH`) its interpolant with
:data:`ORDERS` nodes (12 for p = 1, 14 for p = 2, 16 otherwise) is exact to ~1e-15 of the
panel's integral, and the Gauss rule on the flight integrands (poles at ``Im z = pi/2``,
Bernstein ``rho ~ 6.4``) to ``rho^(-2 order)``, below rounding.
The ascent from ``z0`` down to 0 on panels that grow
geometrically from width ``1/(p beta)`` (the relaxation scale: ``q`` has a branch point
``1/(p beta)`` beyond ``z0``) up to the widest; the descent from 0 until the drop in
height exceeds ``H``.  In the landing panel the root of the interpolant's height balance is
the first guess (1e-9 of the width or better), one fresh Gauss rule on ``[a, z]`` gives the
integrals there to relative precision, however small ``z - a``, and a second-order Taylor
step carries them to the root (:func:`_land`).  Far down the descent (``|z| >= 19``, where
``tanh z = 1`` and ``cosh z = e^z/2`` in double precision) the speed is known in closed form,
``v = v_t (1 + kappa e^{-p (z - z_c)})^(-1/p)`` with ``v_t = beta^(-1/p)`` the terminal speed:
once ``|kappa| <= 0.1`` the rest of the fall, however long (up to ~1e30 in ``z``), is done by
convergent series and a Newton landing (:func:`_tail`); ``p < 0.7`` approach ``v_t`` only like
``e^{-p z}``, and with the rounding accumulated in ``q`` never to rounding level.

Accuracy: relative error below 1e-12 for ``0 < beta <= 1e6``, ``0.25 <= p <= 4`` and
``0 < theta < pi/2`` (checked against the DOP853 reference and two mpmath references in the
tests, ``tests/test_engine_speedpath.py`` over the whole domain; measured 1e-13 or better).
``theta = pi/2`` is handled by :mod:`arcmax.core.vertical`.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight
from arcmax.core.quadrature import barycentric_weights, cumulative_matrix, gauss_legendre

#: Largest panel width in z: analytic strip half-width pi/2 gives Bernstein rho ~ 6.4.
MAX_WIDTH = 1.0
#: Largest ``p`` times the panel width: the interpolant of ``(c cosh z)^p ~ e^{p z}`` on a
#: panel of half-width ``h`` has Legendre coefficients ~ ``(p h / 2)^n / n!``, below 1e-15
#: of the panel's integral for ``p h <= 1.5`` at 16 nodes (``p <= 3`` at width 1).
MAX_GROWTH = 3.0
#: Beyond this |z|, tanh z == 1 and sech z < 1.2e-8 in double precision.
TAIL_Z = 19.0
#: The analytic tail starts once ``|kappa| = |(v_t/v)^p - 1| <= KAPPA_TAIL`` (beyond
#: :data:`TAIL_Z`): its series then converge geometrically (ratio <= 0.1) and the drop
#: equation is well conditioned (``v^2/v_t^2 >= 1.1^(-8)`` for ``p >= 0.25``).
KAPPA_TAIL = 0.1
#: Terms of the tail series: ``C(n+7, 7) 0.1^n < 1e-20`` for ``n = 30`` (worst case p = 0.25).
TAIL_TERMS = 30
#: Newton steps for the tail's landing (monotone convergence, quadratic; a few suffice).
TAIL_NEWTON = 40
#: Gauss rules for the landing root at most (one from the interpolant's guess, as a rule).
NEWTON_STEPS = 60
#: The landing's Taylor step is taken once ``|dz|`` times the integrands' rate of change is
#: at most this: the second-order series then leaves ``O(1e-18)`` relative.
LAND_REACH = 1e-6
#: Newton steps on the panel's interpolant for the landing's first guess (quadratic
#: convergence from the linear start between node values, ~1e-2 of the width, to 1e-9 of
#: it or better over the promised domain: one Gauss rule then lands, see :data:`LAND_REACH`).
GUESS_STEPS = 2
#: Elements marched together, at most: a panel's fixed cost (some 30 numpy calls, ~30 us) is
#: then under a tenth of its arithmetic (~120 ns an element), and its node arrays,
#: ``(order, BLOCK)``, stay in the last-level cache.
BLOCK = 2048
#: Hard cap on panels per leg: guards against a parameter regime outside the promise.
MAX_PANELS = 20000


#: Gauss–Legendre nodes per panel, by exponent group (1.0, 2.0, or None for every other p).
ORDERS: dict[float | None, int] = {1.0: 12, 2.0: 14, None: 16}


class _Panels:
    """How to integrate one panel for elements (columns) marched together.

    Node arrays have shape ``(order, k)``: one column per element, so that every per-element
    factor broadcasts along contiguous rows.  ``closed`` is 1.0 or 2.0 for a group of
    elements all with that exponent (the integrand of ``q`` and the root ``q^(-1/p)`` then
    need no ``pow``), or ``None`` for elements each with its own ``p``.
    """

    def __init__(self, closed: float | None) -> None:
        self.closed = closed
        self.order = ORDERS[closed]
        x, w = gauss_legendre(self.order)
        self.x = x[:, None]
        self.w = w
        self.cum = cumulative_matrix(self.order)
        #: -1, the nodes and 1; barycentric weights of the nodes and of -1 with the nodes.
        self.ends = np.concatenate([[-1.0], x, [1.0]])
        self.bary_x = barycentric_weights(x)[:, None]
        self.bary_f = barycentric_weights(self.ends[:-1])[:, None]
        self._buffers: dict[tuple[int, int], list[np.ndarray]] = {}

    def inverse_root(
        self, q: np.ndarray, p: np.ndarray, out: np.ndarray | None = None
    ) -> np.ndarray:
        """``q^(-1/p)``, with ``p`` per element (column); the cheaper forms for p = 1 and 2."""
        if self.closed == 1.0:
            return np.divide(1.0, q, out=out)
        if self.closed == 2.0:
            root = np.sqrt(q, out=out)
            return np.divide(1.0, root, out=root)
        return np.power(q, -1.0 / p, out=out)

    def power(self, u: np.ndarray, p: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """``u^p`` with ``p`` per element (column); ``u`` itself for p = 1."""
        if self.closed == 1.0:
            return u
        if self.closed == 2.0:
            return np.multiply(u, u, out=out)
        return np.power(u, p, out=out)

    def integrate(self, values: np.ndarray) -> np.ndarray:
        """The Gauss rule on ``[-1, 1]`` applied to node values ``(order, k)``, per column.

        By ``einsum``, whose sum over the nodes runs in node order for every column of a
        C-contiguous array of two columns or more, not by BLAS ``gemv``, whose kernels round
        by blocks of columns: an element marched alone and in a batch get the same bits
        (the optimum's uncertainty compares the two; ``tests/test_optimum_batched.py``).
        A lone column would be summed in another order: :meth:`panel` doubles it.
        """
        return np.einsum("j,jk->k", self.w, values)

    def scratch(self, k: int, count: int, rows: int | None = None) -> list[np.ndarray]:
        """``count`` contiguous ``(rows, k)`` work arrays (``rows`` = order by default).

        Views of buffers kept for the life of the instance: a panel writes its node arrays
        into them (``out=``) rather than allocating.  Freeing a panel's temporaries at once
        would let the C allocator return their pages to the system, and faulting them in
        again on the next panel costs more than the arithmetic (measured 3.7-fold on a
        virtual machine).
        """
        rows = self.order if rows is None else rows
        key = (rows, count)
        have = self._buffers.get(key)
        if have is None or have[0].size < rows * k:
            have = [np.empty(rows * k) for _ in range(count)]
            self._buffers[key] = have
        return [buf[: rows * k].reshape(rows, k) for buf in have]

    def panel(
        self,
        c: np.ndarray,
        p: np.ndarray,
        pb: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
        q_ref: np.ndarray,
        from_top: bool,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Integrate one panel ``[a, b]`` per element (``p`` and ``pb = p beta`` per element).

        ``q`` at a node ``z`` is ``q_ref + p beta I(z, b)`` when ``from_top`` (the ascent,
        ``q_ref = q(b)``) and ``q_ref + p beta I(a, z)`` otherwise (the descent, ``q_ref =
        q(a)``), with ``I`` the integral of ``(c cosh)^p`` by the panel's interpolant
        (:func:`cumulative_matrix`).  Returns ``sums`` of shape ``(5, k)``: the integrals of
        ``v^2, v, v^2 sech z, v^2 tanh z`` over the panel and ``q`` at the far end; ``v`` at
        the far end (``a`` ascending, ``b`` descending); and ``v^2 tanh z`` at the nodes
        ``(order, k)``, for the landing's first guess (a work array, valid until the next
        panel).

        The hyperbolic functions come from one ``expm1``: with ``e = 1 + expm1 z``,
        ``2 cosh z = e + 1/e`` and ``2 sinh z = expm1(z) (1 + 1/e)`` have no cancellation
        for ``z >= 0`` (every ``z`` here is ``|z|``), so ``tanh z`` keeps its relative
        precision down to the smallest angles.  For p = 2 the node values are those of
        ``(2 cosh z)^2`` and ``q`` is carried in units of ``(c/2)^2``, so that ``v^2 sech z
        / 2 = 2 cosh z / q`` takes one division.
        """
        k = len(a)
        if k == 1:  # as two columns: numpy's reductions sum a lone column in another order
            pair = (np.repeat(x, 2) for x in (c, p, pb, a, b, q_ref))
            return tuple(x[..., :1] for x in self.panel(*pair, from_top))
        z, em, e, inv, c2, u, f = self.scratch(k, 7)
        half = 0.5 * (b - a)
        np.multiply(half, self.x, out=z)
        z += 0.5 * (a + b)
        np.expm1(z, out=em)
        np.add(em, 1.0, out=e)
        np.divide(1.0, e, out=inv)  # e^-z
        np.add(e, inv, out=c2)  # 2 cosh z
        if self.closed == 2.0:
            unit = 0.25 * c * c
            f = np.multiply(c2, c2, out=f)  # (c cosh z)^2 / unit
        else:
            unit = 1.0
            f = self.power(np.multiply(c2, 0.5 * c, out=u), p, out=f)  # (c cosh z)^p
        step = pb * half  # q / unit gained per local unit of the integral of f
        total = self.integrate(f)
        q_far = q_ref + unit * step * total
        q = np.einsum("ij,jk->ik", self.cum, f, out=z)  # int_-1^x at the nodes (local units)
        q *= -step if from_top else step
        q += (q_far if from_top else q_ref) / unit  # q / unit at the nodes
        if self.closed == 2.0:
            r = np.divide(c2, q, out=e)  # v^2 sech z / 2
            v2 = np.multiply(r, c2, out=q)
        else:
            v = self.inverse_root(q, p, out=e)
            v *= u
            v2 = np.multiply(v, v, out=q)
            r = np.divide(v2, c2, out=c2)
        sums = np.empty((5, k))
        sums[0] = self.integrate(v2)
        sums[1] = self.integrate(np.sqrt(v2, out=c2) if self.closed == 2.0 else v)
        sums[2] = self.integrate(r)
        dy = np.multiply(em, inv, out=f)
        dy += em  # 2 sinh z
        dy *= r  # v^2 tanh z
        sums[3] = self.integrate(dy)
        sums[2] *= 2.0
        sums[:4] *= half
        sums[4] = q_far
        far = a if from_top else b
        v_far = c * np.cosh(far) * self.inverse_root(q_far, p)
        return sums, v_far, dy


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


def _max_width(p: np.ndarray) -> np.ndarray:
    """The widest panel for exponent ``p``: :data:`MAX_WIDTH`, narrower for ``p > MAX_GROWTH``."""
    return MAX_WIDTH * np.minimum(1.0, MAX_GROWTH / p)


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
    solved together at the end (:func:`_land`), from copies of their panels' node values.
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


def _tail(
    rest: np.ndarray, z_c: np.ndarray, v_t: np.ndarray, kappa: np.ndarray, p: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""The rest of the fall beyond ``z_c >= TAIL_Z``, in closed form (``p`` per element).

    There ``tanh z = 1`` and ``cosh z = e^z/2`` to rounding, so ``int (c cosh)^p`` is
    elementary and the speed is exactly

    .. math::

        v(z) = v_t\,(1 + \kappa\,e^{-p(z - z_c)})^{-1/p},\qquad
        \kappa = (v_t/v(z_c))^p - 1,

    the approach to the terminal speed ``v_t``.  With ``D = rest/v_t^2`` the landing
    ``z_f = z_c + Delta`` solves ``Delta + I_{2/p}(Delta) = D``, where

    .. math::

        I_a(\Delta) = \int_0^\Delta [(1 + \kappa e^{-p\zeta})^{-a} - 1]\,d\zeta
          = \sum_{n\ge1} \frac{(a)_n (-\kappa)^n}{n!\,n p}\,(1 - e^{-n p \Delta}),

    (convergent for ``|kappa| <= KAPPA_TAIL``), by Newton steps, which converge monotonically
    from ``Delta = D (1 + kappa)^(2/p)`` since the equation is convex or concave.  Then the
    arc length is ``rest`` (``ds = dy``), the time ``v_t (Delta + I_{1/p})`` and the range
    ``2 v_t^2 e^{-z_c} sum_n (a)_n (-kappa)^n/n! (1 - e^{-(1+np) Delta})/(1 + np)``.
    No term cancels, however long the fall (``Delta`` up to ~1e30).

    Returns the increments ``(3, k)`` of arc length, time and range, the impact speed and
    ``z_f``.
    """
    n = np.arange(1, TAIL_TERMS + 1)
    pc = p[:, None]

    def coefficients(a: np.ndarray) -> np.ndarray:  # (a)_n (-kappa)^n / n!, n = 0..TAIL_TERMS
        ratios = (a[:, None] + n - 1.0) / n
        return np.cumprod(
            np.concatenate([np.ones((len(kappa), 1)), -kappa[:, None] * ratios], axis=1),
            axis=1,
        )

    drop_c, time_c = coefficients(2.0 / p), coefficients(1.0 / p)

    def integral(coeffs: np.ndarray, delta: np.ndarray, pk: np.ndarray) -> np.ndarray:
        decay = -np.expm1(-pk[:, None] * n[None, :] * delta[:, None])
        return (coeffs[:, 1:] / n[None, :] * decay).sum(axis=1) / pk

    target = rest / (v_t * v_t)
    delta = target * (1.0 + kappa) ** (2.0 / p)
    todo = np.arange(len(rest))
    for _ in range(TAIL_NEWTON):
        d, pt = delta[todo], p[todo]
        resid = d + integral(drop_c[todo], d, pt) - target[todo]
        slope = (1.0 + kappa[todo] * np.exp(-pt * d)) ** (-2.0 / pt)
        new = d - resid / slope
        delta[todo] = new
        todo = todo[np.abs(new - d) > 4 * np.finfo(float).eps * np.abs(new)]
        if todo.size == 0:
            break
    else:  # pragma: no cover - monotone quadratic convergence
        raise RuntimeError("terminal tail: landing did not converge")
    time = v_t * (delta + integral(time_c, delta, p))
    m = 1.0 + pc * np.concatenate([[0.0], n])[None, :]
    decay = -np.expm1(-m * delta[:, None])
    x_range = 2.0 * v_t * v_t * np.exp(-z_c) * (drop_c / m * decay).sum(axis=1)
    v_f = v_t * (1.0 + kappa * np.exp(-p * delta)) ** (-1.0 / p)
    return np.stack([rest, time, x_range]), v_f, z_c + delta
