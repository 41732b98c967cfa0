"""Polynomial fits of arc length against launch angle: the paper's "reverse engineering".

The paper fits ``L(theta) = a + b theta + c theta^2 + d theta^3`` (theta in radians) to its
sweep and sets ``dL/dtheta = 0`` to find 56.73 degrees.  Here the least-squares fit is done in a
well-conditioned basis (:meth:`numpy.polynomial.Polynomial.fit` maps the angles onto
``[-1, 1]``) and then converted to the paper's monomial form.  The maximising angle is found
from the roots of the derivative in the mapped basis, then polished by Newton steps on the
derivative, and must be a maximum inside the swept range.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import Polynomial
from numpy.typing import ArrayLike

# A derivative root counts as real when its imaginary part is below this, relative to the
# width of the swept range (companion-matrix roots of a real root carry ~1e-12 noise).
_REAL_ROOT_RTOL = 1e-7
# Newton steps that polish a root of the derivative; each squares the relative error.
_NEWTON_STEPS = 3


@dataclass(frozen=True)
class PolynomialFit:
    """A least-squares polynomial fit of arc length against launch angle.

    Attributes
    ----------
    degree : int
        Polynomial degree.
    coefficients : tuple of float
        Monomial coefficients ``(a, b, c, ...)`` of ``a + b theta + c theta^2 + ...``, theta in
        radians, arc length in metres.
    rms_residual : float
        Root-mean-square residual, m.
    r_squared : float
        Coefficient of determination.
    theta_max_rad : float
        The maximising angle of the polynomial inside the swept range, rad (NaN if none).
    arc_length_max : float
        The polynomial's value there, m (NaN if none).
    series : numpy.polynomial.Polynomial
        The fitted series in its well-conditioned (mapped) basis.
    """

    degree: int
    coefficients: tuple[float, ...]
    rms_residual: float
    r_squared: float
    theta_max_rad: float
    arc_length_max: float
    series: Polynomial

    @property
    def theta_max_deg(self) -> float:
        """The maximising angle, degrees."""
        return float(np.degrees(self.theta_max_rad))

    def __call__(self, theta_rad: ArrayLike) -> np.ndarray:
        """Evaluate the fitted polynomial at ``theta_rad``."""
        return self.series(np.asarray(theta_rad, dtype=float))


def _maximum_inside(series: Polynomial, lo: float, hi: float) -> tuple[float, float]:
    """The stationary point of ``series`` that is the largest maximum inside ``[lo, hi]``."""
    slope, curvature = series.deriv(), series.deriv(2)
    width = hi - lo
    best = (float("nan"), -np.inf)
    for root in np.atleast_1d(slope.roots()):
        if abs(root.imag) > _REAL_ROOT_RTOL * width:
            continue
        x = float(root.real)
        for _ in range(_NEWTON_STEPS):
            c = curvature(x)
            if c == 0.0:
                break
            x -= slope(x) / c
        if lo <= x <= hi and curvature(x) < 0.0 and series(x) > best[1]:
            best = (x, float(series(x)))
    return (best[0], best[1]) if np.isfinite(best[1]) else (float("nan"), float("nan"))


def fit_polynomial(theta_rad: ArrayLike, arc_length: ArrayLike, degree: int) -> PolynomialFit:
    """Fit a polynomial of ``degree`` to arc length against launch angle.

    Parameters
    ----------
    theta_rad : array_like
        Launch angles, rad.
    arc_length : array_like
        Arc lengths, m, one per angle.
    degree : int
        Polynomial degree, ``1 <= degree < len(theta_rad)``.

    Returns
    -------
    PolynomialFit

    Raises
    ------
    ValueError
        If the degree is not below the number of angles, or the inputs do not match.

    Notes
    -----
    The fit is :meth:`numpy.polynomial.Polynomial.fit` (least squares on angles mapped to
    ``[-1, 1]``, condition number O(1) to O(10^3) for degree <= 8) followed by
    :meth:`~numpy.polynomial.Polynomial.convert` to the monomial basis; the monomial
    coefficients are reported, never used to evaluate.
    """
    x = np.asarray(theta_rad, dtype=np.float64)
    y = np.asarray(arc_length, dtype=np.float64)
    if x.shape != y.shape or x.ndim != 1:
        raise ValueError(
            f"theta_rad and arc_length must be 1-D of one length, got {x.shape}, {y.shape}"
        )
    if isinstance(degree, bool) or not isinstance(degree, int | np.integer) or degree < 1:
        raise ValueError(f"degree must be an integer >= 1, got {degree!r}")
    if degree >= x.size:
        raise ValueError(f"degree must be below the number of angles ({x.size}), got {degree!r}")
    series = Polynomial.fit(x, y, int(degree))
    monomial = series.convert()
    coefficients = np.zeros(degree + 1)
    coefficients[: monomial.coef.size] = monomial.coef
    residual = y - series(x)
    ss_res = float(residual @ residual)
    ss_tot = float(((y - y.mean()) ** 2).sum())
    theta_max, arc_max = _maximum_inside(series, float(x.min()), float(x.max()))
    return PolynomialFit(
        degree=int(degree),
        coefficients=tuple(float(c) for c in coefficients),
        rms_residual=float(np.sqrt(ss_res / x.size)),
        r_squared=1.0 - ss_res / ss_tot if ss_tot > 0 else float("nan"),
        theta_max_rad=theta_max,
        arc_length_max=arc_max,
        series=series,
    )


@dataclass(frozen=True)
class BatchFit:
    """Least-squares fits of one degree to many sweeps on the same angles (arrays over points).

    Attributes as :class:`PolynomialFit`, with a leading axis over points: ``coefficients``
    ``(points, degree + 1)`` (monomial, theta in rad), ``rms_residual``, ``r_squared``,
    ``theta_max_rad`` and ``arc_length_max`` ``(points,)`` (NaN where no maximum is inside).
    """

    degree: int
    coefficients: np.ndarray
    rms_residual: np.ndarray
    r_squared: np.ndarray
    theta_max_rad: np.ndarray
    arc_length_max: np.ndarray

    @property
    def theta_max_deg(self) -> np.ndarray:
        """The maximising angles, degrees."""
        return np.degrees(self.theta_max_rad)


def fit_polynomials(theta_rad: ArrayLike, arc_length: ArrayLike, degree: int) -> BatchFit:
    """:func:`fit_polynomial` for many sweeps at once: ``arc_length`` has shape (points, angles).

    The same method, vectorised: one least-squares solve with a column per point in the basis
    mapped onto ``[-1, 1]`` (as :meth:`numpy.polynomial.Polynomial.fit`), the derivative's
    roots as the eigenvalues of a stack of companion matrices, :data:`_NEWTON_STEPS` Newton
    steps on all roots at once, and the largest maximum inside the swept range.  The numbers
    agree with :func:`fit_polynomial` to rounding (not to the bit: LAPACK solves many
    right-hand sides in blocks); the pipeline uses this function for both ``fits`` and
    ``maxima``, so those two agree to the bit.
    """
    from numpy.polynomial import polynomial as P

    x = np.asarray(theta_rad, dtype=np.float64)
    y = np.atleast_2d(np.asarray(arc_length, dtype=np.float64))
    if x.ndim != 1 or y.shape[1] != x.size:
        raise ValueError(f"theta_rad must be 1-D and arc_length (points, {x.size}); got {y.shape}")
    if isinstance(degree, bool) or not isinstance(degree, int | np.integer) or degree < 1:
        raise ValueError(f"degree must be an integer >= 1, got {degree!r}")
    if degree >= x.size:
        raise ValueError(f"degree must be below the number of angles ({x.size}), got {degree!r}")
    lo, hi = float(x.min()), float(x.max())
    off, scl = -(hi + lo) / (hi - lo), 2.0 / (hi - lo)  # u = off + scl x maps [lo, hi] on [-1, 1]
    u = off + scl * x
    coef = P.polyfit(u, y.T, degree).T  # (points, degree + 1), in u
    fitted = coef @ P.polyvander(u, degree).T  # (points, angles)
    residual = y - fitted
    ss_res = np.einsum("ij,ij->i", residual, residual)
    centred = y - y.mean(axis=1, keepdims=True)
    ss_tot = np.einsum("ij,ij->i", centred, centred)
    with np.errstate(divide="ignore", invalid="ignore"):
        r_squared = np.where(ss_tot > 0, 1.0 - ss_res / ss_tot, np.nan)
    # Monomial coefficients in x: sum_k c_k (off + scl x)^k.
    to_x = np.zeros((degree + 1, degree + 1))
    for k in range(degree + 1):
        power = P.polypow([off, scl], k)
        to_x[: power.size, k] = power
    monomial = coef @ to_x.T
    theta_max, arc_max = _maxima_inside(coef, off, scl, lo, hi)
    return BatchFit(
        degree=int(degree),
        coefficients=monomial,
        rms_residual=np.sqrt(ss_res / x.size),
        r_squared=r_squared,
        theta_max_rad=theta_max,
        arc_length_max=arc_max,
    )


def _maxima_inside(
    coef: np.ndarray, off: float, scl: float, lo: float, hi: float
) -> tuple[np.ndarray, np.ndarray]:
    """Per row of ``coef`` (a polynomial in u = off + scl x): its largest maximum in [lo, hi]."""

    size, count = coef.shape
    theta = np.full(size, np.nan)
    best = np.full(size, -np.inf)
    if count < 3:  # a straight line has no maximum inside
        return theta, np.full(size, np.nan)
    slope = coef[:, 1:] * np.arange(1, count)  # d/du, (points, degree)
    curve = slope[:, 1:] * np.arange(1, count - 1)  # d2/du2
    lead = slope[:, -1]
    regular = lead != 0.0
    m = count - 2  # roots of the slope
    roots = np.full((size, m), np.nan + 0j)
    if regular.any():
        comp = np.zeros((int(regular.sum()), m, m))
        if m > 1:
            comp[:, np.arange(1, m), np.arange(m - 1)] = 1.0
        comp[:, :, -1] -= slope[regular, :-1] / lead[regular, None]
        roots[regular] = np.linalg.eigvals(comp[:, ::-1, ::-1])
    for i in np.flatnonzero(~regular):  # a vanishing leading term: the one-point method
        series = Polynomial(coef[i])
        found = np.atleast_1d(series.deriv().roots())
        roots[i, : found.size] = found
    width_u = scl * (hi - lo)
    real = np.abs(roots.imag) <= _REAL_ROOT_RTOL * width_u
    r = np.where(real, roots.real, np.nan)
    for _ in range(_NEWTON_STEPS):
        c = _rows_polyval(curve, r)
        step = np.where(c != 0.0, _rows_polyval(slope, r) / np.where(c != 0.0, c, 1.0), 0.0)
        r = r - step
    xs = (r - off) / scl
    value = _rows_polyval(coef, r)
    ok = (xs >= lo) & (xs <= hi) & (_rows_polyval(curve, r) < 0.0) & np.isfinite(value)
    value = np.where(ok, value, -np.inf)
    k = np.argmax(value, axis=1)
    rows = np.arange(size)
    found = np.isfinite(value[rows, k])
    theta[found] = xs[rows, k][found]
    best[found] = value[rows, k][found]
    return theta, np.where(found, best, np.nan)


def _rows_polyval(coef: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Row i of ``coef`` evaluated at row i of ``x`` (Horner), shapes (P, k) and (P, m)."""
    out = np.zeros_like(x)
    for j in range(coef.shape[1] - 1, -1, -1):
        out = out * x + coef[:, j : j + 1]
    return out
