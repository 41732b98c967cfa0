r"""How fast polynomial fits of ``L(theta)`` converge to the true optimum (the paper's
"reverse engineering", taken further).

The paper fitted a cubic ``a + b theta + c theta^2 + d theta^3`` to ``L`` sampled on its grid
(``theta = 0.01 pi .. 0.45 pi``, step ``0.005 pi``: 1.8 to 81 degrees by 0.9) and found the
maximum 3.5 degrees off.  Here the degree runs up, and three bases are compared:

``monomial``
    The paper's power basis in ``theta`` (radians), by ``numpy.polyfit``.  Its Vandermonde
    matrix is ill-conditioned (condition number ~ 10^(0.5 d)), so high degrees lose digits:
    shown for comparison only.
``chebyshev``
    Chebyshev polynomials in ``theta`` mapped to [-1, 1] (``numpy.polynomial.Chebyshev.fit``):
    a well-conditioned basis, the recommended one.
``chebyshev_sin``
    Chebyshev polynomials in ``sin(theta)`` (another variable).

Why they converge as they do: ``L(theta)`` is analytic on the fitting interval, but even about
90 degrees with a logarithmic branch point there (vacuum: ``L ~ 1 + delta^2 ln(2/delta)``
with ``delta = 90 deg - theta``).  A least-squares fit in a stable basis on ``[a, b]``
converges like ``rho^-d``, where ``rho = x + sqrt(x^2 - 1)`` and ``x`` is the branch point
mapped to the interval's ``[-1, 1]`` (the Bernstein ellipse through it):
:func:`predicted_rate`.  On the paper's grid ``x = 1.23`` and ``rho = 1.94`` in ``theta``,
while ``sin(theta)`` squeezes the branch point to ``x = 1.03`` (``rho = 1.26``): a worse
variable.  The angle error of the fitted maximum follows the error of the slope, so it too
falls like ``rho^-d`` (times a power of ``d``).
"""

from __future__ import annotations

import math

import numpy as np

#: The paper's angle grid (Code 3): 0.01 pi to 0.45 pi by 0.005 pi, radians.
PAPER_GRID_RAD = np.pi * (0.01 + 0.005 * np.arange(89))
BASES = ("monomial", "chebyshev", "chebyshev_sin")
#: The accuracy levels whose required degree is tabulated, degrees.
LEVELS_DEG = (0.1, 0.01, 0.001)


def _fit(basis: str, theta: np.ndarray, arc: np.ndarray, degree: int):
    """The fitted polynomial as a callable of theta and the variable's range."""
    if basis == "monomial":
        import warnings

        with warnings.catch_warnings():  # the ill-conditioning is the point of this basis
            warnings.simplefilter("ignore", np.exceptions.RankWarning)
            coef = np.polyfit(theta, arc, degree)
        return np.poly1d(coef), (theta.min(), theta.max()), lambda t: t
    if basis == "chebyshev":
        poly = np.polynomial.Chebyshev.fit(theta, arc, degree)
        return poly, (theta.min(), theta.max()), lambda t: t
    if basis == "chebyshev_sin":
        s = np.sin(theta)
        poly = np.polynomial.Chebyshev.fit(s, arc, degree)
        return poly, (s.min(), s.max()), np.arcsin
    raise ValueError(f"basis must be one of {BASES}, got {basis!r}")


def fitted_maximum_deg(basis: str, theta: np.ndarray, arc: np.ndarray, degree: int) -> float:
    """The angle (degrees) that maximises the degree-``degree`` least-squares fit of ``arc``.

    The fit's maximum over the sampled interval: the largest of the fit at the real roots of
    its derivative inside the interval (dense evaluation then polishing by Newton's method),
    NaN when the maximum is at an end of the interval (the fit then says nothing).
    """
    poly, (lo, hi), back = _fit(basis, theta, arc, degree)
    x = np.linspace(lo, hi, 4001)
    y = poly(x)
    k = int(np.argmax(y))
    if k in (0, len(x) - 1):
        return float("nan")
    d1, d2 = poly.deriv(1), poly.deriv(2)
    try:
        xm = _newton(*_float_evaluators(d1, d2), float(x[k]))
    except ZeroDivisionError:  # a zero curvature: NumPy's inf/nan semantics, as they were
        xm = _newton(d1, d2, x[k])
    if not (x[k - 1] <= xm <= x[k + 1]):  # pragma: no cover - Newton left the bracket
        xm = x[k]
    return math.degrees(float(back(xm)))


#: Newton steps of the polish, and its relative step tolerance.
_NEWTON_STEPS = 50
_NEWTON_RTOL = 1e-15


def _newton(d1, d2, xm):
    """Newton's method on ``d1`` (the fit's slope) from ``xm``: at most :data:`_NEWTON_STEPS`
    steps, stopping at a step below :data:`_NEWTON_RTOL` times ``max(1, |xm|)``."""
    for _ in range(_NEWTON_STEPS):
        step = d1(xm) / d2(xm)
        xm -= step
        if abs(step) < _NEWTON_RTOL * max(1.0, abs(xm)):
            break
    return xm


def _float_evaluators(d1, d2):
    """``d1`` and ``d2`` (``numpy.poly1d`` or ``numpy.polynomial.Chebyshev``) as functions
    of one Python float, doing NumPy's own arithmetic on it.

    ``poly1d`` evaluates by Horner's rule from ``y = 0`` (``numpy.polyval``); a Chebyshev
    series maps its argument by ``off + scl x`` (``mapparms``) and sums by Clenshaw's
    recurrence (``numpy.polynomial.chebyshev.chebval``).  The same IEEE operations in the
    same order on floats instead of NumPy scalars give the same bits, some 20 times faster
    (the monomial fits run all 50 Newton steps: rounding keeps their steps above 1e-15).
    Division by zero raises :class:`ZeroDivisionError` here (NumPy returns inf or nan):
    the caller then redoes the polish with NumPy.
    """
    if isinstance(d1, np.poly1d):
        return tuple(_horner([float(c) for c in d.coeffs]) for d in (d1, d2))
    return tuple(_clenshaw(d) for d in (d1, d2))


def _horner(coeffs: list[float]):
    def value(x: float) -> float:
        y = 0.0
        for c in coeffs:
            y = y * x + c
        return y

    return value


def _clenshaw(series):
    off, scl = (float(v) for v in series.mapparms())
    c = [float(v) for v in series.coef]

    def value(t: float) -> float:
        x = off + scl * t
        if len(c) == 1:
            return c[0] + 0.0 * x
        c0, c1 = c[-2], c[-1]
        x2 = 2.0 * x
        for i in range(3, len(c) + 1):
            c0, c1 = c[-i] - c1, c0 + c1 * x2
        return c0 + c1 * x

    return value


def predicted_rate(lo: float, hi: float, singular: float) -> float:
    """``rho`` of the Bernstein ellipse through ``singular`` for the interval ``[lo, hi]``.

    Fits in a stable basis converge like ``rho^-degree`` (a real singularity outside the
    interval).
    """
    x = abs((2.0 * singular - lo - hi) / (hi - lo))
    return x + math.sqrt(x * x - 1.0)


def convergence_table(cases, degrees=range(1, 26), theta=PAPER_GRID_RAD):
    """The fitted maximum's error against degree for each case and basis.

    Parameters
    ----------
    cases : iterable of (label, model_kwargs, beta)
        ``model_kwargs`` for :func:`arcmax.sweep_arrays` (``model``, optional ``p``); the
        flight is at ``v0 = g = 1``, ``n = beta``.
    degrees : iterable of int
        Polynomial degrees to fit (below the number of angles).
    theta : numpy.ndarray
        Sample angles, radians (default: the paper's grid).

    Returns
    -------
    list of dict
        Rows with ``case``, ``beta``, ``basis``, ``degree``, ``theta_fit_deg``,
        ``theta_exact_deg`` (the engine's optimum) and ``error_deg`` (NaN where the fit's
        maximum is at the grid's end, or the true optimum lies beyond the grid).
    """
    from arcmax.api import optimum, sweep_arrays

    rows = []
    for label, kw, beta in cases:
        n = 0.0 if kw["model"] == "vacuum" else float(beta)
        arc = sweep_arrays(theta_rad=theta, n=n, **kw)["arc_length"]
        exact = optimum(n=n, **kw)["theta_max_deg"]
        inside = math.radians(exact) < theta.max()
        for basis in BASES:
            for d in degrees:
                fit = fitted_maximum_deg(basis, theta, arc, d)
                err = abs(fit - exact) if inside else float("nan")
                rows.append(
                    {
                        "case": label,
                        "beta": float(beta),
                        "basis": basis,
                        "degree": int(d),
                        "theta_fit_deg": fit,
                        "theta_exact_deg": exact,
                        "error_deg": err,
                    }
                )
    return rows


def degrees_needed(rows, levels=LEVELS_DEG):
    """The smallest degree from which the error stays below each level, per case and basis.

    ``None`` where no fitted degree reaches the level for good (the error must stay below it
    for every higher degree in the table, so that a lucky crossing does not count).
    """
    out = []
    keys = sorted({(r["case"], r["beta"], r["basis"]) for r in rows}, key=str)
    for case, beta, basis in keys:
        sel = sorted(
            (r for r in rows if (r["case"], r["beta"], r["basis"]) == (case, beta, basis)),
            key=lambda r: r["degree"],
        )
        errs = np.array([r["error_deg"] for r in sel])
        degs = [r["degree"] for r in sel]
        row = {"case": case, "beta": beta, "basis": basis}
        for level in levels:
            ok = np.isfinite(errs) & (errs <= level)
            need = None
            for i in range(len(degs)):
                if ok[i:].all():
                    need = degs[i]
                    break
            row[f"degree_for_{level:g}_deg"] = need
        out.append(row)
    return out


#: The cases of the published table: each model at a few drag numbers.
DEFAULT_CASES = (
    ("vacuum", {"model": "vacuum"}, 0.0),
    ("linear", {"model": "linear"}, 0.1),
    ("linear", {"model": "linear"}, 1.0),
    ("linear", {"model": "linear"}, 3.0),
    ("quadratic", {"model": "quadratic"}, 0.1),
    ("quadratic", {"model": "quadratic"}, 1.0),
    ("quadratic", {"model": "quadratic"}, 10.0),
    ("power p=0.5", {"model": "power", "p": 0.5}, 1.0),
    ("power p=3", {"model": "power", "p": 3.0}, 1.0),
)
