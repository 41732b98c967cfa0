"""Polynomial fits (arcmax.fit): the paper's cubic and the fit machinery.

The paper (../shared/reference/paper.md, Sect. 2, Figure 9) fits
``a + b theta + c theta^2 + d theta^3`` to its linear-drag sweep (n = v0 = g = 1, theta from
0.01 pi to 0.45 pi in steps of 0.005 pi) and prints a = 0.0267161, b = 1.64468, c = -1.43487,
d = 0.406906, and 56.73 degrees for the fitted maximum.

What the tests establish (strength 2, tests/README.md: published values at their printed
precision):

* From the engine's arc lengths (exact to ~1e-12), the cubic gives c = -1.43487 and 56.73
  degrees exactly at the paper's precision, but a = 0.0267165, b = 1.64467, d = 0.406905: the
  last printed digit of a, b and d differs.
* The cause is the paper's data, not the fit.  The cubic's a, b and d move in their 6th digit
  under data changes of 1e-7 m, and the paper's arc lengths carry errors of that order: they
  come from NDSolve + NIntegrate at default goals (about 6 to 8 digits), and its own inset
  prints 0.646787 at 1.03672 rad where the exact value is 0.6467880.
  ``test_paper_cubic_all_digits`` proves it: arc lengths within 1.3e-7 m of the exact ones
  (less than half a unit of the 6 decimals the paper prints) give all four printed
  coefficients and 56.73 degrees, digit for digit.
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.polynomial import Polynomial
from scipy.optimize import linprog

import arcmax
from arcmax.fit import fit_polynomial

#: The paper's printed cubic (Sect. 2, after Figure 8) and its number of decimals.
PAPER_CUBIC = {"a": (0.0267161, 7), "b": (1.64468, 5), "c": (-1.43487, 5), "d": (0.406906, 6)}
PAPER_THETA_FIT_DEG = 56.73
#: The paper's inset table (Code 3): theta (rad, 5 decimals) and arc length (6 decimals).
PAPER_INSET = [(1.02101, 0.646601), (1.03672, 0.646787), (1.05243, 0.646849), (1.06814, 0.646789)]
#: Half a unit in the last digit of the paper's arc lengths (printed to 6 decimals, in m).
PAPER_ARC_HALF_UNIT = 0.5e-6
#: One inset row (0.646787 at 1.03672 rad) is 1.02e-6 m below the exact 0.6467880: about one
#: unit in its last digit.
PAPER_INSET_ERROR = 1.1e-6


@pytest.fixture(scope="module")
def paper_sweep() -> tuple[np.ndarray, np.ndarray]:
    """The paper's grid, 0.01 pi .. 0.45 pi by 0.005 pi (89 angles), linear drag n=v0=g=1."""
    theta = np.pi * (0.01 + 0.005 * np.arange(89))
    frame = arcmax.sweep("linear", theta, n=1.0, v0=1.0, g=1.0)
    return theta, frame["arc_length"].to_numpy()


def _printed(value: float, decimals: int) -> float:
    return round(value, decimals)


def test_paper_grid_has_89_angles_from_1_8_to_81_degrees() -> None:
    """Strength 1: the config's 1.8:81:0.9 degree grid is the paper's 0.01 pi..0.45 pi grid."""
    from arcmax.study import angle_grid_deg

    degrees = np.array(angle_grid_deg(1.8, 81.0, 0.9))
    assert degrees.size == 89
    np.testing.assert_allclose(
        np.radians(degrees), np.pi * (0.01 + 0.005 * np.arange(89)), rtol=0, atol=1e-15
    )


def test_paper_cubic_c_and_fitted_angle(paper_sweep) -> None:
    """Strength 2: c = -1.43487 and the fitted maximum 56.73 deg, at the paper's precision."""
    theta, arc = paper_sweep
    fit = fit_polynomial(theta, arc, 3)
    value, decimals = PAPER_CUBIC["c"]
    assert _printed(fit.coefficients[2], decimals) == value
    assert round(fit.theta_max_deg, 2) == PAPER_THETA_FIT_DEG


def test_paper_inset_is_within_its_data_error(paper_sweep) -> None:
    """Strength 2: the paper's inset rows against the exact sweep; three match to the digit.

    The row at 1.03672 rad is 1.0e-6 m off (0.646787 printed, 0.6467880 exact): the size of
    the paper's data error, which is what moves the last digits of its cubic.
    """
    theta, arc = paper_sweep
    for theta_printed, arc_printed in PAPER_INSET:
        k = int(np.argmin(np.abs(theta - theta_printed)))
        assert 0 <= theta[k] - theta_printed < 1e-5  # the inset truncates its angles
        assert abs(arc[k] - arc_printed) <= PAPER_INSET_ERROR
    exact = [round(arc[int(np.argmin(np.abs(theta - t)))], 6) for t, _ in PAPER_INSET]
    assert [e == p for e, (_, p) in zip(exact, PAPER_INSET, strict=True)] == [
        True,
        False,
        True,
        True,
    ]


def test_paper_cubic_all_digits(paper_sweep) -> None:
    """Strength 2: the printed coefficients and 56.73 deg, from data the paper cannot tell apart.

    Finds the smallest max-norm change of the exact arc lengths whose least-squares cubic
    prints as the paper's (a linear programme: the fit is linear in the data).  It is 1.3e-7 m,
    below half a unit of the 6 decimals the paper prints its arc lengths to, so the paper's
    digits are those of arc lengths equal to the exact ones at the paper's own precision.  The
    changed data are refitted with :func:`arcmax.fit.fit_polynomial` and every digit read back.
    """
    theta, arc = paper_sweep
    exact = np.array(fit_polynomial(theta, arc, 3).coefficients)
    lo = np.array([v - 0.45 * 10.0**-d for v, d in PAPER_CUBIC.values()])
    hi = np.array([v + 0.45 * 10.0**-d for v, d in PAPER_CUBIC.values()])
    # Coefficient change per unit change of the data: the least-squares operator.
    operator = np.linalg.pinv(np.vander(theta, 4, increasing=True))
    m = theta.size
    # Variables: m data changes, then their bound t; minimise t.
    cost = np.zeros(m + 1)
    cost[-1] = 1.0
    bound_rows = np.block([[np.eye(m), -np.ones((m, 1))], [-np.eye(m), -np.ones((m, 1))]])
    coef_rows = np.block([[operator, np.zeros((4, 1))], [-operator, np.zeros((4, 1))]])
    result = linprog(
        cost,
        A_ub=np.vstack([bound_rows, coef_rows]),
        b_ub=np.concatenate([np.zeros(2 * m), hi - exact, exact - lo]),
        bounds=[(None, None)] * m + [(0, None)],
        method="highs",
    )
    assert result.status == 0
    change = result.x[:m]
    print(f"largest data change giving the paper's cubic: {np.abs(change).max():.3g} m")
    assert np.abs(change).max() <= PAPER_ARC_HALF_UNIT
    fit = fit_polynomial(theta, arc + change, 3)
    for (value, decimals), got in zip(PAPER_CUBIC.values(), fit.coefficients, strict=True):
        assert _printed(got, decimals) == value
    assert round(fit.theta_max_deg, 2) == PAPER_THETA_FIT_DEG


def test_exact_data_cubic_regression(paper_sweep) -> None:
    """Strength 5 (regression): the cubic of the exact sweep, to 1e-9."""
    theta, arc = paper_sweep
    fit = fit_polynomial(theta, arc, 3)
    np.testing.assert_allclose(
        fit.coefficients, [0.0267165336, 1.6446743988, -1.4348697885, 0.4069049995], atol=1e-9
    )
    assert fit.theta_max_deg == pytest.approx(56.72978, abs=1e-5)


def test_recovers_an_exact_polynomial() -> None:
    """Strength 1: data from a known polynomial give back its coefficients and maximum."""
    theta = np.linspace(0.05, 1.5, 60)
    true = Polynomial([0.1, 2.0, -1.5, 0.2, 0.05])
    fit = fit_polynomial(theta, true(theta), 4)
    np.testing.assert_allclose(fit.coefficients, true.coef, rtol=1e-9, atol=1e-11)
    assert fit.rms_residual < 1e-12
    assert fit.r_squared == pytest.approx(1.0, abs=1e-12)
    stationary = [r.real for r in true.deriv().roots() if abs(r.imag) < 1e-12]
    best = max((r for r in stationary if 0.05 <= r <= 1.5 and true.deriv(2)(r) < 0), key=true)
    assert fit.theta_max_rad == pytest.approx(best, abs=1e-12)


def test_no_maximum_inside_the_range_is_nan() -> None:
    """Strength 1: a monotonic fit has no maximum inside the swept range."""
    theta = np.linspace(0.1, 1.0, 20)
    fit = fit_polynomial(theta, 3.0 * theta + 1.0, 3)
    assert np.isnan(fit.theta_max_rad)
    assert np.isnan(fit.arc_length_max)


@pytest.mark.parametrize("degree", [0, 5, 2.5, True])
def test_bad_degree_raises(degree) -> None:
    theta = np.linspace(0.1, 1.0, 5)
    with pytest.raises(ValueError, match="degree"):
        fit_polynomial(theta, theta, degree)


def test_well_conditioned_at_degree_8(paper_sweep) -> None:
    """Strength 3: the degree-8 fit's residual is at the level of its truncation, not rounding."""
    theta, arc = paper_sweep
    fit = fit_polynomial(theta, arc, 8)
    assert fit.rms_residual < 1e-5
    # The monomial form reproduces the mapped series to rounding level.
    np.testing.assert_allclose(Polynomial(fit.coefficients)(theta), fit(theta), atol=1e-10)
    assert fit.theta_max_deg == pytest.approx(60.2995, abs=0.01)
