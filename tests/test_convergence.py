"""Convergence of polynomial fits of L(theta): the paper's cubic, stable bases, the rate."""

from __future__ import annotations

import math

import numpy as np
import pytest

from arcmax.science import convergence as cv


@pytest.fixture(scope="module")
def rows():
    cases = [("vacuum", {"model": "vacuum"}, 0.0), ("linear", {"model": "linear"}, 1.0)]
    return cv.convergence_table(cases, degrees=range(1, 26))


def _errors(rows, case, basis):
    sel = sorted(
        (r for r in rows if r["case"] == case and r["basis"] == basis), key=lambda r: r["degree"]
    )
    return np.array([r["error_deg"] for r in sel])


def test_paper_cubic(rows):
    # The paper: the cubic's maximum is 56.73 deg, 3.5 deg off the numeric 60.30 deg.
    cubic = next(
        r for r in rows if r["case"] == "linear" and r["basis"] == "chebyshev" and r["degree"] == 3
    )
    assert round(cubic["theta_fit_deg"], 2) == 56.73
    assert round(cubic["theta_exact_deg"], 2) == 60.30
    assert 3.5 <= cubic["error_deg"] < 3.6


def test_monomial_equals_chebyshev_at_low_degree(rows):
    # Same least-squares problem, different basis: identical while the power basis is
    # well-conditioned.
    for case in ("vacuum", "linear"):
        m, c = _errors(rows, case, "monomial"), _errors(rows, case, "chebyshev")
        assert np.allclose(m[2:10], c[2:10], rtol=1e-6, atol=1e-9)


def test_geometric_rate_matches_branch_point(rows):
    # Error ~ rho^-d with rho from the log branch point at 90 deg (rho = 1.94 on this grid).
    rho = cv.predicted_rate(cv.PAPER_GRID_RAD.min(), cv.PAPER_GRID_RAD.max(), math.pi / 2)
    assert rho == pytest.approx(1.94, abs=0.01)
    err = _errors(rows, "vacuum", "chebyshev")
    measured = (err[9] / err[24]) ** (1 / 15)  # degree 10 -> 25
    assert 0.7 * rho < measured < 1.5 * rho
    assert err[24] < 1e-8
    # sin(theta) moves the branch point closer: slower, as predicted.
    assert _errors(rows, "vacuum", "chebyshev_sin")[24] > 100 * err[24]


def test_degrees_needed():
    rows = [
        {"case": "a", "beta": 1.0, "basis": "b", "degree": d, "error_deg": e}
        for d, e in [(1, 1.0), (2, 0.05), (3, 0.2), (4, 0.005), (5, 0.0005), (6, 0.0002)]
    ]
    (need,) = cv.degrees_needed(rows)
    assert need["degree_for_0.1_deg"] == 4  # 2 is a lucky crossing: 3 is above again
    assert need["degree_for_0.01_deg"] == 4
    assert need["degree_for_0.001_deg"] == 5


def test_unknown_basis():
    with pytest.raises(ValueError, match="basis"):
        cv.fitted_maximum_deg("legendre", cv.PAPER_GRID_RAD, cv.PAPER_GRID_RAD, 3)


def _numpy_polish(basis, theta, arc, degree):
    """The polish as NumPy does it: Newton with the fit's own ``deriv`` objects."""
    poly, (lo, hi), back = cv._fit(basis, theta, arc, degree)
    x = np.linspace(lo, hi, 4001)
    k = int(np.argmax(poly(x)))
    if k in (0, len(x) - 1):
        return float("nan")
    with np.errstate(all="ignore"):
        xm = cv._newton(poly.deriv(1), poly.deriv(2), x[k])
    if not (x[k - 1] <= xm <= x[k + 1]):
        xm = x[k]
    return math.degrees(float(back(xm)))


@pytest.mark.parametrize("basis", cv.BASES)
def test_float_polish_is_numpys_bit_for_bit(rows, basis):
    # The Newton polish on floats does NumPy's operations in NumPy's order: every fitted
    # maximum, up to degree 35 where the monomial basis is at its noisiest, is the same double.
    from arcmax.api import sweep_arrays

    theta = cv.PAPER_GRID_RAD
    for kw, beta in (({"model": "linear"}, 1.0), ({"model": "power", "p": 0.5}, 1.0)):
        arc = sweep_arrays(theta_rad=theta, n=beta, **kw)["arc_length"]
        for degree in range(1, 36):
            new = cv.fitted_maximum_deg(basis, theta, arc, degree)
            old = _numpy_polish(basis, theta, arc, degree)
            assert (math.isnan(new) and math.isnan(old)) or new == old, degree


def test_float_evaluators_are_numpys():
    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 7, 26):
        c = rng.normal(size=n)
        mono = np.poly1d(c)
        cheb = np.polynomial.Chebyshev(c, domain=[0.03, 1.4])
        f_mono, _ = cv._float_evaluators(mono, mono)
        f_cheb, _ = cv._float_evaluators(cheb, cheb)
        for x in rng.uniform(-2, 2, 50):
            assert f_mono(float(x)) == mono(x)
            assert f_cheb(float(x)) == cheb(x)
