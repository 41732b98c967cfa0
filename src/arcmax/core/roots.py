"""Brent's root finder on a bracket: one scalar function, or many at once on arrays.

A small, dependency-free version of the classic method (R. P. Brent, *Algorithms for
Minimization without Derivatives*, 1973, ch. 4; the ``zeroin`` algorithm): inverse quadratic
interpolation or the secant step where it makes progress, bisection where it does not, so
convergence is guaranteed on a sign-changing bracket and superlinear near a simple root.
Kept here so that pipeline jobs need not import ``scipy.optimize`` (about 1 s of start-up).

:func:`brent_many` runs the same iteration for many independent roots at once: every root
still searching is advanced by one step per call of the function, which receives the indices
of those roots and their trial points as arrays.  With the same function values it takes the
same steps as :func:`brent` on each root.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

_EPS = 2.220446049250313e-16


def brent(
    f: Callable[[float], float],
    a: float,
    b: float,
    *,
    xtol: float = 1e-14,
    rtol: float = 4 * _EPS,
    maxiter: int = 200,
) -> float:
    """A root of ``f`` in ``[a, b]``, where ``f(a)`` and ``f(b)`` differ in sign.

    Parameters
    ----------
    f : callable
        Scalar function of one float.
    a, b : float
        The bracket.
    xtol, rtol : float
        Absolute and relative tolerance on the root: it stops when the bracket is below
        ``xtol + rtol |x|`` (plus a few ulps).
    maxiter : int
        Most evaluations.

    Returns
    -------
    float
        The root, within the tolerance.

    Raises
    ------
    ValueError
        Without a sign change on the bracket.
    RuntimeError
        After ``maxiter`` steps.
    """
    fa, fb = f(a), f(b)
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa > 0) == (fb > 0):
        raise ValueError(f"no sign change on [{a!r}, {b!r}]: f = {fa!r}, {fb!r}")
    c, fc = a, fa
    d = e = b - a
    for _ in range(maxiter):
        if (fb > 0) == (fc > 0):
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 2.0 * _EPS * abs(b) + 0.5 * (xtol + rtol * abs(b))
        half = 0.5 * (c - b)
        if abs(half) <= tol or fb == 0.0:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:  # secant
                p, q = 2.0 * half * s, 1.0 - s
            else:  # inverse quadratic interpolation
                q, r = fa / fc, fb / fc
                p = s * (2.0 * half * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0:
                q = -q
            p = abs(p)
            if 2.0 * p < min(3.0 * half * q - abs(tol * q), abs(e * q)):
                e, d = d, p / q
            else:
                d = e = half
        else:
            d = e = half
        a, fa = b, fb
        b += d if abs(d) > tol else (tol if half > 0 else -tol)
        fb = f(b)
    raise RuntimeError(f"brent: no convergence in {maxiter} steps on [{a!r}, {b!r}]")


def brent_many(
    f: Callable[[np.ndarray, np.ndarray], np.ndarray],
    a: np.ndarray,
    b: np.ndarray,
    fa: np.ndarray,
    fb: np.ndarray,
    *,
    xtol: float = 1e-14,
    rtol: float = 4 * _EPS,
    maxiter: int = 200,
) -> np.ndarray:
    """Roots of many functions at once, each on its own sign-changing bracket.

    The vectorised form of :func:`brent`: root ``i`` lies in ``[a[i], b[i]]`` of the function
    ``x -> f(np.array([i]), np.array([x]))[0]``.  Each step calls ``f`` once, on the roots
    still searching, with inverse quadratic interpolation, the secant or bisection chosen per
    root exactly as in :func:`brent`.

    Parameters
    ----------
    f : callable
        ``f(index, x)``: the values at points ``x`` of the functions ``index`` (both 1-D
        arrays of one length, ``index`` integer).
    a, b : numpy.ndarray
        The brackets, 1-D.
    fa, fb : numpy.ndarray
        The function values at ``a`` and ``b``, of opposite signs (or zero).
    xtol, rtol, maxiter
        As for :func:`brent`.

    Returns
    -------
    numpy.ndarray
        The roots, each within its tolerance.

    Raises
    ------
    ValueError
        If a bracket has no sign change; the message names the first such index.
    RuntimeError
        If a root is not found in ``maxiter`` steps.

    Notes
    -----
    One function, as a numerical kernel: Brent's method is one loop whose state (each root's
    bracket, its last two steps and the choice of interpolation or bisection) is carried from
    step to step as arrays over the roots still searching; split into functions, all of that
    state would pass in and out of each on every step, and the steps are read against
    :func:`brent` line by line.
    """
    a, b = np.array(a, dtype=float), np.array(b, dtype=float)
    fa, fb = np.array(fa, dtype=float), np.array(fb, dtype=float)
    bad = (fa != 0.0) & (fb != 0.0) & ((fa > 0) == (fb > 0))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"no sign change on bracket {i}, [{a[i]!r}, {b[i]!r}]: f = {fa[i]!r}, {fb[i]!r}"
        )
    root = np.where(fa == 0.0, a, b)
    active = (fa != 0.0) & (fb != 0.0)
    c, fc = a.copy(), fa.copy()
    d, e = b - a, b - a
    for _ in range(maxiter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            return root
        A, B, C, FA, FB, FC, D, E = (x[idx] for x in (a, b, c, fa, fb, fc, d, e))
        same = (FB > 0) == (FC > 0)
        C, FC = np.where(same, A, C), np.where(same, FA, FC)
        D = np.where(same, B - A, D)
        E = np.where(same, B - A, E)
        swap = np.abs(FC) < np.abs(FB)
        A, B, C = np.where(swap, B, A), np.where(swap, C, B), np.where(swap, B, C)
        FA, FB, FC = np.where(swap, FB, FA), np.where(swap, FC, FB), np.where(swap, FB, FC)
        tol = 2.0 * _EPS * np.abs(B) + 0.5 * (xtol + rtol * np.abs(B))
        half = 0.5 * (C - B)
        done = (np.abs(half) <= tol) | (FB == 0.0)
        root[idx[done]] = B[done]
        active[idx[done]] = False
        # Store the updated state of the roots that are done too; only the rest step on.
        a[idx], b[idx], c[idx], fa[idx], fb[idx], fc[idx], d[idx], e[idx] = (
            A,
            B,
            C,
            FA,
            FB,
            FC,
            D,
            E,
        )
        go = ~done
        idx = idx[go]
        if idx.size == 0:
            continue
        A, B, C, FA, FB, FC, D, E, tol, half = (
            x[go] for x in (A, B, C, FA, FB, FC, D, E, tol, half)
        )
        interp = (np.abs(E) >= tol) & (np.abs(FA) > np.abs(FB))
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            S = FB / FA
            secant = A == C
            Q, R = FA / FC, FB / FC
            P = np.where(
                secant, 2.0 * half * S, S * (2.0 * half * Q * (Q - R) - (B - A) * (R - 1.0))
            )
            Q = np.where(secant, 1.0 - S, (Q - 1.0) * (R - 1.0) * (S - 1.0))
            Q = np.where(P > 0, -Q, Q)
            P = np.abs(P)
            accept = interp & (
                2.0 * P < np.minimum(3.0 * half * Q - np.abs(tol * Q), np.abs(E * Q))
            )
            step = np.where(accept, P / Q, half)
        E = np.where(accept, D, half)
        D = step
        A, FA = B, FB
        B = B + np.where(np.abs(D) > tol, D, np.where(half > 0, tol, -tol))
        FB = np.asarray(f(idx, B), dtype=float)
        a[idx], b[idx], c[idx], fa[idx], fb[idx], fc[idx], d[idx], e[idx] = (
            A,
            B,
            C,
            FA,
            FB,
            FC,
            D,
            E,
        )
    if active.any():
        i = int(np.flatnonzero(active)[0])
        raise RuntimeError(
            f"brent_many: no convergence in {maxiter} steps for root {i} on [{a[i]!r}, {b[i]!r}]"
        )
    return root
