"""Gauss–Legendre panels: nodes, weights and the cumulative (indefinite) integration matrix."""

from __future__ import annotations

from functools import cache

import numpy as np
from numpy.polynomial import legendre


@cache
def gauss_legendre(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights of the ``order``-point Gauss–Legendre rule on ``[-1, 1]``.

    Exact for polynomials of degree ``2*order - 1``; for a function analytic inside the
    Bernstein ellipse of parameter ``rho`` the error falls like ``rho**(-2*order)``.
    """
    x, w = legendre.leggauss(order)
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


@cache
def cumulative_matrix(order: int) -> np.ndarray:
    """Matrix ``S`` with ``(S @ f)_i = integral_{-1}^{x_i} P f``, ``P f`` the interpolant.

    ``f`` holds values at the Gauss nodes; ``P f`` is their degree ``order - 1`` Legendre
    interpolant.  The integral from ``x_i`` to 1 is ``(w - S) @ f``.  The error is that of the
    interpolant, ``rho**(-order)`` for a function analytic in the ellipse ``rho``.
    """
    x, _ = gauss_legendre(order)
    vander = legendre.legvander(x, order - 1)  # vander[i, k] = P_k(x_i)
    coeffs = np.linalg.inv(vander)  # column j: Legendre coefficients of the j-th cardinal
    antider = np.stack(
        [legendre.legval(x, legendre.legint(np.eye(order)[k], lbnd=-1)) for k in range(order)],
        axis=1,
    )  # antider[i, k] = integral_{-1}^{x_i} P_k
    out = antider @ coeffs
    out.setflags(write=False)
    return out


def barycentric_weights(points: np.ndarray) -> np.ndarray:
    """Weights ``1 / prod_(j != k) (x_k - x_j)`` of the barycentric interpolation formula.

    Scaled by a common factor (it cancels in the second barycentric formula) so that the
    largest is 1.
    """
    diff = points[:, None] - points[None, :]
    np.fill_diagonal(diff, 1.0)
    w = 1.0 / np.prod(diff, axis=1)
    return w / np.max(np.abs(w))
