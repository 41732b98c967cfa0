"""Brent's root finder for a scalar function on a bracket.

A small, dependency-free version of the classic method (R. P. Brent, *Algorithms for
Minimization without Derivatives*, 1973, ch. 4; the ``zeroin`` algorithm): inverse quadratic
interpolation or the secant step where it makes progress, bisection where it does not, so
convergence is guaranteed on a sign-changing bracket and superlinear near a simple root.
Kept here so that pipeline jobs need not import ``scipy.optimize`` (about 1 s of start-up).
"""

from __future__ import annotations

from collections.abc import Callable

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
