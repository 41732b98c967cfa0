r"""Weak drag: the first-order shift of the optimum, ``c1(p)``, and the critical exponent.

For small drag number ``beta = n v0^p / g`` the optimum expands as

.. math:: \theta^*(\beta) = \theta_0 + c_1(p)\,\beta + c_2(p)\,\beta^2 + O(\beta^3),

with :math:`\theta_0 = 56.4658^\circ` the vacuum optimum (the root of
:math:`\sin\theta\,\operatorname{artanh}\sin\theta = 1`).

Method (units ``v0 = g = 1``; ``s = sin(theta)``, ``c = cos(theta)``; the derivation is in
the documentation, ``docs/explanation/derivations.md``): first-order perturbation of the
vacuum flight along the parabola reduces the change of the arc length to one integral,

.. math:: L_1(\theta) = -2 s \int_0^1 A^{q} B \,dx, \quad A = c^2 + s^2 x^2,
   \quad B = c^2 \operatorname{artanh} s + s x^2, \quad q = (p - 1)/2,

and the maximum of ``L0 + beta L1`` moves by ``c1 = s0 L1'(theta0) / 2`` (radians).  The
integrands are smooth (``A >= c^2 > 0``), so Gauss-Legendre quadrature converges
geometrically; at :data:`GAUSS_NODES` nodes the result is exact to rounding (checked against
twice the nodes).

``c2`` needs the second-order flight; it is taken from the engine instead
(:func:`engine_coefficients`): Richardson extrapolation of ``(theta*(beta) - theta0 - c1 beta)
/ beta^2`` over halving ``beta``, with the spread of the last two extrapolation levels as its
error.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache

import numpy as np

from arcmax.core.quadrature import gauss_legendre
from arcmax.core.roots import brent
from arcmax.models import P_RANGE  # the exponents whose accuracy the engine promises

#: Gauss-Legendre nodes for the c1 integrals.  The integrands are analytic on [0, 1] with
#: singularities at distance ~c/s from it, so 64 nodes give rounding-level results (the
#: tests compare with 128).
GAUSS_NODES = 64
#: Step of the p scan that brackets sign changes of c1 (c1 is smooth in p; the scan finds
#: every sign change whose two roots lie further apart than this).
P_SCAN_STEP = 0.01
#: Largest drag number of the Richardson ladder for c1 and c2 (engine points at BETA_START /
#: 2**k, k = 0..RICHARDSON_LEVELS-1).  Small enough that the expansion converges fast, large
#: enough that the engine's error bound on theta* (about 1e-9 degrees), divided by beta^2 and
#: carried through the extrapolation, bounds c2 to about 5e-4 degrees (the Findings' "± c2",
#: under 1e-3 of c2 at every p of the table).  The bound is conservative: engine changes
#: within it have moved c2 by 3e-6.
BETA_START = 0.04
RICHARDSON_LEVELS = 5


def _vacuum_theta0() -> float:
    """The vacuum optimum, radians: the root of ``s artanh(s) = 1`` (about 56.4658 degrees)."""
    return brent(lambda t: math.sin(t) * math.atanh(math.sin(t)) - 1.0, 0.5, 1.5, xtol=1e-16)


#: The vacuum optimum, radians and degrees.
THETA0_RAD = _vacuum_theta0()
THETA0_DEG = math.degrees(THETA0_RAD)


def _check_p(p: float) -> float:
    if isinstance(p, bool) or not isinstance(p, int | float | np.floating | np.integer):
        raise ValueError(f"p must be a real number, got {p!r}")
    x = float(p)
    if not (P_RANGE[0] <= x <= P_RANGE[1]):
        raise ValueError(f"p must be in [{P_RANGE[0]}, {P_RANGE[1]}], got {p!r}")
    return x


@cache
def _unit_gauss(nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights of the ``nodes``-point Gauss-Legendre rule mapped to ``[0, 1]``.

    The engine's rule on ``[-1, 1]`` (:func:`arcmax.core.quadrature.gauss_legendre`), then
    ``x -> (x + 1)/2``, ``w -> w/2``; computed once per ``nodes`` (the rule costs ~0.6 ms, a
    :func:`c1` without it ~0.07 ms, and the critical-exponent scan calls :func:`c1` hundreds
    of times).  The arrays are read-only: the same values as computing them afresh, bit for
    bit.
    """
    x, w = gauss_legendre(nodes)
    x, w = 0.5 * (x + 1.0), 0.5 * w
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


def first_order_arc_length(
    p: float, theta: float, nodes: int = GAUSS_NODES
) -> tuple[float, float]:
    """``L1(theta)`` and ``dL1/dtheta``: the arc length's first-order change per unit beta.

    ``L(theta, beta) = L0(theta) + beta L1(theta) + O(beta^2)`` in units ``v0 = g = 1``
    (multiply by ``v0^2/g`` for metres); the integrals of the module docstring, by
    ``nodes``-point Gauss-Legendre quadrature (:func:`_unit_gauss`).
    """
    x, w = _unit_gauss(nodes)
    s, c = math.sin(theta), math.cos(theta)
    q = 0.5 * (p - 1.0)
    ath = math.atanh(s)
    a = c * c + s * s * x * x
    b = c * c * ath + s * x * x
    a_t = -2.0 * s * c * (1.0 - x * x)
    b_t = c * (1.0 + x * x) - 2.0 * s * c * ath
    i0 = float(w @ (a**q * b))
    i1 = float(w @ (q * a ** (q - 1.0) * a_t * b + a**q * b_t))
    return -2.0 * s * i0, -2.0 * c * i0 - 2.0 * s * i1


def c1(p: float, nodes: int = GAUSS_NODES) -> float:
    """First-order coefficient ``c1(p) = d theta*/d beta`` at ``beta = 0``, degrees per unit beta.

    From the perturbation integrals of the module docstring; accurate to rounding (~1e-15
    relative).  Valid for ``0.25 <= p <= 4`` (the integrals exist for every ``p > -1``, but
    the engine that checks them promises only that range).
    """
    p = _check_p(p)
    _, slope = first_order_arc_length(p, THETA0_RAD, nodes)
    return math.degrees(0.5 * math.sin(THETA0_RAD) * slope)


def critical_exponents(
    lo: float = P_RANGE[0], hi: float = P_RANGE[1], step: float = P_SCAN_STEP, xtol: float = 1e-13
) -> list[float]:
    """Every ``p`` in ``[lo, hi]`` where ``c1(p)`` changes sign, ascending.

    A scan at ``step`` brackets the sign changes and Brent's method refines each to ``xtol``
    (the root is as accurate as ``c1``, ~1e-13 in p).
    """
    grid = np.linspace(lo, hi, round((hi - lo) / step) + 1)
    vals = np.array([c1(float(p)) for p in grid])
    roots = []
    for k in np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0):
        roots.append(float(brent(c1, float(grid[k]), float(grid[k + 1]), xtol=xtol, rtol=1e-15)))
    roots.extend(float(grid[k]) for k in np.flatnonzero(vals == 0.0))
    return sorted(roots)


def engine_theta_max_deg(p: float, betas: np.ndarray) -> np.ndarray:
    """The engine's ``theta*`` (degrees) at drag numbers ``betas`` (``v0 = g = 1``, n = beta)."""
    from arcmax.science.engine_map import optima_pairs

    return optima_pairs(_check_p(p), betas)["theta_max_deg"]


def _richardson(values: np.ndarray) -> np.ndarray:
    """Richardson table for ``f(h) = f0 + a1 h + a2 h^2 + ...`` at ``h, h/2, h/4, ...``.

    Returns the diagonal: the estimate of ``f0`` after eliminating 0, 1, 2, ... powers of h.
    """
    row = np.asarray(values, dtype=float)
    diag = [row[-1]]
    k = 1
    while len(row) > 1:
        row = (2.0**k * row[1:] - row[:-1]) / (2.0**k - 1.0)
        diag.append(row[-1])
        k += 1
    return np.array(diag)


def engine_coefficients(
    p: float, beta_start: float = BETA_START, levels: int = RICHARDSON_LEVELS
) -> dict[str, float]:
    """``c1`` and ``c2`` of one exponent from the engine: :func:`engine_coefficients_many`."""
    return engine_coefficients_many([p], beta_start, levels)[0]


def engine_coefficients_many(
    ps: Sequence[float], beta_start: float = BETA_START, levels: int = RICHARDSON_LEVELS
) -> list[dict[str, float]]:
    """``c1`` and ``c2`` from the engine's ``theta*`` alone, by Richardson extrapolation.

    ``D(beta) = (theta*(beta) - theta0) / beta = c1 + c2 beta + ...`` and
    ``E(beta) = (theta*(beta) - theta0 - c1 beta) / beta^2 = c2 + c3 beta + ...`` are
    extrapolated to ``beta = 0`` over ``beta_start / 2**k``.  ``E`` uses the perturbative
    ``c1`` (:func:`c1`), so ``c2`` is the engine's.  Errors: the change of the last
    extrapolation step plus the engine's own uncertainty of each ``theta*``
    (``theta_max_uncertainty_deg``) carried through the extrapolation (the sum of its weights'
    magnitudes times each value's bound): dividing by ``beta^2`` amplifies that noise, and it
    dominates the error of ``c2``.  Degrees; one entry per exponent of ``ps``, all from one
    batched set of ``levels x len(ps)`` engine optima
    (:func:`arcmax.science.engine_map.optima_pairs`).
    """
    from arcmax.science.engine_map import optima_pairs

    ps = [_check_p(p) for p in ps]
    betas = beta_start / 2.0 ** np.arange(levels)
    best = optima_pairs(np.repeat(ps, levels), np.tile(betas, len(ps)))
    thetas = best["theta_max_deg"].reshape(len(ps), levels)
    bounds = best["theta_max_uncertainty_deg"].reshape(len(ps), levels)
    # weights[i, j]: weight of the i-th value in the j-th Richardson estimate (it is linear).
    weights = np.array([_richardson(row) for row in np.eye(levels)])
    out = []
    for p, theta, bound in zip(ps, thetas, bounds, strict=True):
        d = _richardson((theta - THETA0_DEG) / betas)
        d_noise = np.abs(weights).T @ (bound / betas)
        e = _richardson((theta - THETA0_DEG - c1(p) * betas) / betas**2)
        e_noise = np.abs(weights).T @ (bound / betas**2)
        out.append(
            {
                "c1_fd_deg": float(d[-1]),
                "c1_fd_error_deg": float(abs(d[-1] - d[-2]) + d_noise[-1]),
                "c2_deg": float(e[-2]),
                "c2_error_deg": float(abs(e[-2] - e[-3]) + e_noise[-2]),
            }
        )
    return out


def weak_drag(p: float, *, second_order: bool = False) -> dict[str, float]:
    """The weak-drag law ``theta* = theta0 + c1 beta + c2 beta^2 + O(beta^3)`` for exponent ``p``.

    Parameters
    ----------
    p : float
        Drag exponent, ``0.25 <= p <= 4`` (1 is linear, 2 quadratic drag).
    second_order : bool, default False
        Also compute ``c2`` from the engine (a few hundred ms; see
        :func:`engine_coefficients`).

    Returns
    -------
    dict
        ``p``, ``theta0_deg`` (56.4658...), ``c1_deg`` (degrees per unit beta, from the
        perturbation integrals, exact to ~1e-15 relative); with ``second_order``, also
        ``c2_deg`` and ``c2_error_deg`` (degrees per unit beta^2) and the engine's own
        finite-difference ``c1_fd_deg`` with ``c1_fd_error_deg``.

    Raises
    ------
    ValueError
        If ``p`` is not a number in [0.25, 4].
    """
    return weak_drag_many([p], second_order=second_order)[0]


def weak_drag_many(ps: Sequence[float], *, second_order: bool = False) -> list[dict[str, float]]:
    """:func:`weak_drag` for each exponent of ``ps``, the engine's optima of all in one batch."""
    ps = [_check_p(p) for p in ps]
    rows = [{"p": p, "theta0_deg": THETA0_DEG, "c1_deg": c1(p)} for p in ps]
    if second_order:
        for row, extra in zip(rows, engine_coefficients_many(ps), strict=True):
            row.update(extra)
    return rows
