"""Gauss–Legendre panels of the hodograph quadrature (:mod:`arcmax.core.hodograph`).

One panel ``[a, b]`` in ``z`` integrates ``v^2, v, v^2 sech z, v^2 tanh z`` and carries ``q``
for many elements (columns) at once: ``q`` at the nodes from the panel's interpolant of
``(c cosh z)^p`` (:func:`arcmax.core.quadrature.cumulative_matrix`), the hyperbolic functions
from one ``expm1``, every node array written into work arrays kept between panels.  The node
counts (:data:`ORDERS`) and widths (:data:`MAX_WIDTH`, :data:`MAX_GROWTH`) make the
interpolant exact to ~1e-15 of the panel's integral and the Gauss rule on the flight
integrands (poles at ``Im z = pi/2``) exact to below rounding (the derivation is on the
documentation's numerics page).
"""

from __future__ import annotations

import numpy as np

from arcmax.core.quadrature import barycentric_weights, cumulative_matrix, gauss_legendre

#: Largest panel width in z: analytic strip half-width pi/2 gives Bernstein rho ~ 6.4.
MAX_WIDTH = 1.0
#: Largest ``p`` times the panel width: the interpolant of ``(c cosh z)^p ~ e^{p z}`` on a
#: panel of half-width ``h`` has Legendre coefficients ~ ``(p h / 2)^n / n!``, below 1e-15
#: of the panel's integral for ``p h <= 1.5`` at 16 nodes (``p <= 3`` at width 1).
MAX_GROWTH = 3.0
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


def _max_width(p: np.ndarray) -> np.ndarray:
    """The widest panel for exponent ``p``: :data:`MAX_WIDTH`, narrower for ``p > MAX_GROWTH``."""
    return MAX_WIDTH * np.minimum(1.0, MAX_GROWTH / p)
