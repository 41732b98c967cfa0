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

Numerics.  Composite Gauss–Legendre panels, marched panel by panel with every element (angle,
drag number and exponent) in one array, no loop over angles or points: the elements with
``p`` exactly 1 or 2 in a group each (closed-form ``q``), all others in one march with ``p``
per element.  The ascent from ``z0`` down to 0 on panels that grow
geometrically from width ``1/(p beta)`` (the relaxation scale: ``q`` has a branch point
``1/(p beta)`` beyond ``z0``) up to :data:`MAX_WIDTH`; the descent from 0 until the drop in
height exceeds ``H``.  In the landing panel the root is found by safeguarded Newton steps,
each a fresh Gauss rule on ``[a, z]``, so the landing is resolved to relative precision even
for tiny angles.  Far down the descent (``|z| >= 19``, where ``tanh z = 1`` and ``cosh z =
e^z/2`` in double precision) the speed is known in closed form,
``v = v_t (1 + kappa e^{-p (z - z_c)})^(-1/p)`` with ``v_t = beta^(-1/p)`` the terminal speed:
once ``|kappa| <= 0.1`` the rest of the fall, however long (up to ~1e30 in ``z``), is done by
convergent series and a Newton landing (:func:`_tail`).  An earlier version waited for
``|v/v_t - 1| < 3e-15`` instead, which ``p < 0.7`` approach only like ``e^{-p z}`` and, with
the rounding accumulated in ``q``, never reached: the march ran out of panels.
Integrands are analytic within ``pi/2`` of the real axis, so panels of
width 1 with 12 (closed-form ``q``) or 20 (quadrature ``q``) nodes reach rounding level.

Accuracy: relative error below 1e-12 for ``0 < beta <= 1e6``, ``0.25 <= p <= 4`` and
``0 < theta < pi/2`` (checked against the DOP853 reference and two mpmath references in the
tests; measured 1e-14 or better at ``beta = 1e6``).
``theta = pi/2`` is handled by :mod:`arcmax.core.vertical`.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight
from arcmax.core.quadrature import cumulative_matrix, gauss_legendre

#: Largest panel width in z: analytic strip half-width pi/2 gives Bernstein rho ~ 6.4.
MAX_WIDTH = 1.0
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
#: Newton iterations for the landing root (quadratic convergence from a linear guess).
NEWTON_STEPS = 60
#: Hard cap on panels per leg: guards against a parameter regime outside the promise.
MAX_PANELS = 20000


class _Panels:
    """How to integrate ``(c cosh z)^p`` over panels, for elements (rows) marched together.

    ``closed`` is 1.0 or 2.0 for the closed-form integrals of a group of elements all with
    that exponent, or ``None`` for the Gauss rule, where every element carries its own ``p``.
    The drag number and the exponent enter through per-element arrays (``pb = p beta`` and
    ``p``, passed with each panel), so that elements with different ``beta`` and ``p`` share
    every array operation.
    """

    def __init__(self, closed: float | None) -> None:
        self.closed = closed
        self.order = 12 if closed is not None else 20
        self.x, self.w = gauss_legendre(self.order)
        self.cum = cumulative_matrix(self.order)

    def inverse_root(self, q: np.ndarray, p: np.ndarray) -> np.ndarray:
        """``q^(-1/p)``, with ``p`` per row of ``q``; the cheaper forms for p = 1 and 2."""
        if self.closed == 1.0:
            return 1.0 / q
        if self.closed == 2.0:
            return 1.0 / np.sqrt(q)
        return q ** (-1.0 / p if q.ndim == 1 else -1.0 / p[:, None])

    def power_integral(self, c: np.ndarray, d: np.ndarray, m: np.ndarray) -> np.ndarray:
        """``int_lo^hi (c cosh z)^p dz`` in closed form (p = 1, 2), elementwise.

        Takes the width ``d = hi - lo`` and ``m = hi + lo``: the caller forms ``d`` from the
        panel's own offsets, since ``hi - lo`` of two node coordinates loses
        ``log10(|z|/d)`` digits where panels are narrow (strong drag near the launch).
        """
        if self.closed == 1.0:
            return 2.0 * c * np.cosh(0.5 * m) * np.sinh(0.5 * d)
        return c * c * 0.5 * (d + np.cosh(m) * np.sinh(d))

    def panel(
        self,
        c: np.ndarray,
        p: np.ndarray,
        pb: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
        q_ref: np.ndarray,
        from_top: bool,
        cumulative: bool = False,
    ) -> tuple[np.ndarray, ...]:
        """Integrate one panel ``[a, b]`` per element (``p`` and ``pb = p beta`` per element).

        ``q`` at a node ``z`` is ``q_ref + p beta I(z, b)`` when ``from_top`` (the ascent,
        ``q_ref = q(b)``) and ``q_ref + p beta I(a, z)`` otherwise (the descent, ``q_ref =
        q(a)``), with ``I`` the integral of ``(c cosh)^p``.  Returns ``sums`` of shape
        ``(5, k)``: the integrals of ``v^2, v, v^2 sech z, v^2 |tanh z|`` over the panel and
        ``q`` at the far end; and ``v`` at the far end (``a`` ascending, ``b`` descending).
        With ``cumulative``, also the integral of ``v^2 |tanh z|`` from ``a`` to each node
        and to ``b`` (``(k, order + 1)``, interpolant accuracy), for a first landing guess.
        """
        half = 0.5 * (b - a)
        z = (0.5 * (a + b))[:, None] + half[:, None] * self.x[None, :]
        cz = np.cosh(z)
        if self.closed is not None:
            cc = c[:, None]
            if from_top:  # [z, b]
                d = half[:, None] * (1.0 - self.x)[None, :]
                partial = self.power_integral(cc, d, 2.0 * b[:, None] - d)
            else:  # [a, z]
                d = half[:, None] * (1.0 + self.x)[None, :]
                partial = self.power_integral(cc, d, 2.0 * a[:, None] + d)
            total = self.power_integral(c, 2.0 * half, a + b)
        else:
            f = (c[:, None] * cz) ** p[:, None]
            left = (f @ self.cum.T) * half[:, None]  # int_a^z
            total = (f @ self.w) * half
            partial = total[:, None] - left if from_top else left
        q = q_ref[:, None] + pb[:, None] * partial
        v = c[:, None] * cz * self.inverse_root(q, p)
        v2 = v * v
        sums = np.empty((5, len(a)))
        sums[0] = (v2 @ self.w) * half
        sums[1] = (v @ self.w) * half
        sums[2] = ((v2 / cz) @ self.w) * half
        dy = v2 * np.abs(np.tanh(z))
        sums[3] = (dy @ self.w) * half
        sums[4] = q_ref + pb * total
        far = a if from_top else b
        v_far = c * np.cosh(far) * self.inverse_root(sums[4], p)
        if not cumulative:
            return sums, v_far
        drop_nodes = np.concatenate([(dy @ self.cum.T) * half[:, None], sums[3][:, None]], axis=1)
        return sums, v_far, drop_nodes


def _ascent(
    med: _Panels, c: np.ndarray, p: np.ndarray, pb: np.ndarray, z0: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """March from ``z0`` down to 0; returns the four integrals ``(4, k)`` and ``q(0)``."""
    k = len(z0)
    acc = np.zeros((4, k))
    q = np.ones(k)
    top = z0.copy()
    width = np.minimum(MAX_WIDTH, 1.0 / pb)
    active = np.arange(k)
    for _ in range(MAX_PANELS):
        if active.size == 0:
            return acc, q
        b = top[active]
        a = np.maximum(b - width[active], 0.0)
        sums, _ = med.panel(c[active], p[active], pb[active], a, b, q[active], from_top=True)
        acc[:, active] += sums[:4]
        q[active] = sums[4]
        top[active] = a
        width[active] = np.minimum(2.0 * width[active], MAX_WIDTH)
        active = active[a > 0.0]
    raise RuntimeError("ascent did not reach the apex: parameters outside the method's range")


def _land(
    med: _Panels,
    c: np.ndarray,
    p: np.ndarray,
    pb: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    q_a: np.ndarray,
    remaining: np.ndarray,
    drop_nodes: np.ndarray,
    height: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve ``int_a^z v^2 tanh = remaining`` for ``z`` in ``[a, b]``.

    The first guess comes from the cumulative integral at the panel's nodes
    (``drop_nodes``, linear between nodes).  Safeguarded Newton steps follow, each integrating
    ``[a, z]`` afresh with the panel rule, so the root keeps relative precision however small
    ``z - a`` is.  A root is accepted once the height equation holds to rounding relative to
    the apex ``height`` (the size of the terms it balances), or the step is at rounding in z.
    Returns ``z``, the integrals ``(5, k)`` over ``[a, z]`` and the speed at ``z``.
    """
    half = 0.5 * (b - a)
    nodes = np.concatenate(
        [a[:, None], 0.5 * (a + b)[:, None] + half[:, None] * med.x[None, :], b[:, None]], axis=1
    )
    cumul = np.concatenate([np.zeros((len(a), 1)), drop_nodes], axis=1)
    j = np.clip((cumul < remaining[:, None]).sum(axis=1) - 1, 0, nodes.shape[1] - 2)
    rows = np.arange(len(a))
    lo, hi = nodes[rows, j], nodes[rows, j + 1]
    c_lo, c_hi = cumul[rows, j], cumul[rows, j + 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.clip(np.where(c_hi > c_lo, (remaining - c_lo) / (c_hi - c_lo), 0.5), 0, 1)
    z = lo + (hi - lo) * frac
    lo, hi = a.copy(), b.copy()
    z_out = z.copy()
    sums_out = np.empty((5, len(a)))
    v_out = np.empty(len(a))
    todo = np.arange(len(a))
    for _ in range(NEWTON_STEPS):
        zt = z[todo]
        sums, v_z = med.panel(c[todo], p[todo], pb[todo], a[todo], zt, q_a[todo], from_top=False)
        resid = sums[3] - remaining[todo]
        slope = v_z * v_z * np.tanh(zt)
        lo[todo] = np.where(resid < 0, zt, lo[todo])
        hi[todo] = np.where(resid > 0, zt, hi[todo])
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = zt - np.where(slope > 0, resid / slope, np.inf)
        inside = (newton > lo[todo]) & (newton < hi[todo])
        z_new = np.where(inside, newton, 0.5 * (lo[todo] + hi[todo]))
        # Converged: the residual or the step is at rounding level; the integrals at zt are
        # then final.
        eps = np.finfo(float).eps
        done = (np.abs(resid) <= 8 * eps * height[todo]) | (
            np.abs(z_new - zt) <= 8 * eps * np.abs(zt)
        )
        fin = todo[done]
        z_out[fin] = zt[done]
        sums_out[:, fin] = sums[:, done]
        v_out[fin] = v_z[done]
        z[todo] = z_new
        todo = todo[~done]
        if todo.size == 0:
            return z_out, sums_out, v_out
    raise RuntimeError("landing root did not converge")  # pragma: no cover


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
    except that the panel rules' matrix products may round by blocks of the batch (a few
    ulps); the same arrays give bit-identical results.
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
            out.put(group, _march(_Panels(closed), theta[group], beta[group], p[group]))
    if general.any():
        out.put(general, _march(_Panels(None), theta[general], beta[general], p[general]))
    return out


def _march(med: _Panels, theta: np.ndarray, beta: np.ndarray, p: np.ndarray) -> Flight:
    """The ascent, descent and landing of every element at once (``p`` per element)."""
    pb = p * beta
    c = np.cos(theta)
    z0 = np.arcsinh(np.tan(theta))
    k = len(theta)

    up, q_apex = _ascent(med, c, p, pb, z0)
    height = up[3]
    out = Flight.empty(k)
    total = up[:3].copy()  # arc length, time, range so far
    drop = np.zeros(k)
    q = q_apex.copy()
    start = np.zeros(k)
    # First descent panel mirrors the scale of the ascent near the apex.
    width = np.minimum(MAX_WIDTH, np.maximum(z0, 1e-300))
    v_terminal = beta ** (-1.0 / p)
    tail_width = MAX_WIDTH * np.maximum(1.0, 1.0 / p)
    active = np.arange(k)
    for _ in range(MAX_PANELS):
        if active.size == 0:
            break
        ca, pe, pa, a, qa = c[active], p[active], pb[active], start[active], q[active]
        b = a + width[active]
        sums, v_b, drop_nodes = med.panel(ca, pe, pa, a, b, qa, from_top=False, cumulative=True)
        lands = drop[active] + sums[3] >= height[active]
        if lands.any():
            idx = active[lands]
            z_f, part, v_f = _land(
                med,
                ca[lands],
                pe[lands],
                pa[lands],
                a[lands],
                b[lands],
                qa[lands],
                height[idx] - drop[idx],
                drop_nodes[lands],
                height[idx],
            )
            _finish(out, idx, total[:, idx] + part[:3], v_f, z_f)
        go = ~lands
        idx = active[go]
        total[:, idx] += sums[:3, go]
        drop[idx] += sums[3, go]
        q[idx] = sums[4, go]
        start[idx] = b[go]
        v_t = v_terminal[idx]
        p_go = pe[go]
        kappa = (v_t / v_b[go]) ** p_go - 1.0
        terminal = (b[go] >= TAIL_Z) & (np.abs(kappa) <= KAPPA_TAIL)
        if terminal.any():
            tdx = idx[terminal]
            rest = height[tdx] - drop[tdx]
            part, v_f, z_f = _tail(
                rest, start[tdx], v_t[terminal], kappa[terminal], p_go[terminal]
            )
            _finish(out, tdx, total[:, tdx] + part, v_f, z_f)
            idx = idx[~terminal]
        grow = np.where(start[idx] >= TAIL_Z, tail_width[idx], MAX_WIDTH)
        width[idx] = np.minimum(2.0 * width[idx], grow)
        active = idx
    else:
        raise RuntimeError("descent did not land: parameters outside the method's range")
    out.max_height[:] = height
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
