"""theta_max_uncertainty_deg bounds the error of theta* (strength 3: an independent method).

The reference is a 40-digit mpmath theta*: the mpmath arc length (``mp_reference.mp_flight``)
at five angles 2e-4 rad apart around the engine's optimum, the quartic through them, and the
root of its derivative (the quartic's own error in locating the maximum is ~h^4 ~ 1e-15 rad).
The points are those where the engine's noise was largest against the uncertainty that
arcmax 0.1 reported (16 ulps of slope noise), which they exceeded up to 3.1-fold.
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from references.mp_reference import mp_flight, mp_linear_theta_max_deg

from arcmax.api import optima
from arcmax.engine import dimensionless_flights


def mp_theta_max_deg(model: str, p: float, beta: float, theta_rad: float, h: float = 2e-4):
    def arc(theta: float):
        guess = dimensionless_flights(model, p, np.array([beta]), np.array([theta]))
        return mp_flight(theta, beta, p, float(guess.impact_angle[0]), dps=40)["arc_length"]

    offsets = [k * h for k in (-2, -1, 0, 1, 2)]
    with mp.workdps(40):
        values = mp.matrix([arc(theta_rad + x) for x in offsets])
        quartic = mp.lu_solve(
            mp.matrix([[mp.mpf(x) ** k for k in range(5)] for x in offsets]), values
        )

        def slope(x):
            return sum(k * quartic[k] * x ** (k - 1) for k in range(1, 5))

        return float(mp.degrees(mp.mpf(theta_rad) + mp.findroot(slope, 0)))


@pytest.mark.parametrize(
    ("model", "p", "beta"),
    [
        ("linear", 1.0, 0.1333521432163324),  # 2.9x arcmax 0.1's uncertainty
        ("linear", 1.0, 0.1),
        ("quadratic", 2.0, 800.0),  # 3.1x
        ("quadratic", 2.0, 100.0),
    ],
)
def test_uncertainty_bounds_the_error(model, p, beta):
    best = optima(model, n=[beta], v0=1.0)
    theta, uncertainty = (
        float(best["theta_max_deg"][0]),
        float(best["theta_max_uncertainty_deg"][0]),
    )
    exact = mp_theta_max_deg(model, p, beta, math.radians(theta))
    assert abs(theta - exact) <= uncertainty, (theta - exact, uncertainty)
    assert uncertainty < 1e-8  # still far inside the promised 1e-5 degrees


@pytest.mark.parametrize(
    "beta",
    [
        *(0.10281614160178916, 0.10594657486086298, 0.10894041227537872, 0.1181320694317332),
        *(0.29999999999999993, 0.3, 0.31, 0.35),
    ],
)
def test_linear_drag_where_its_closed_form_starts(beta):
    """Linear drag's closed-form arc length cancels as 1/beta^2 at small beta: used from
    beta = 0.1 on, its noise put these optima (found by a review) 1.06 to 1.45 times their
    reported uncertainty off; from 0.3 on (``core.linear.BETA_MIN``) it stays inside it.
    The reference is the root of dL/dtheta from the closed-form velocity, in 30-digit
    mpmath."""
    best = optima("linear", n=[beta], v0=1.0)
    theta = float(best["theta_max_deg"][0])
    uncertainty = float(best["theta_max_uncertainty_deg"][0])
    exact = mp_linear_theta_max_deg(beta, math.radians(theta))
    assert abs(theta - exact) <= 0.5 * uncertainty, (theta - exact, uncertainty)


@pytest.mark.parametrize("beta", [4.5, 6.0, 7.5, 9.0, 10.5, 12.0, 14.0, 16.0, 18.0, 20.0, 24.0])
def test_near_the_vertical_the_optimum_holds_its_accuracy(beta):
    """Where theta* is 83-89.999 degrees, L goes as delta^2 ln delta in the distance delta
    from the vertical and the five-point difference's truncation error grows as (h/delta)^4.
    With a step of a quarter of delta, linear drag at beta = 12 came out 5.8e-5 degrees low,
    6 times the promised 1e-5 and 3000 times its reported 1.8e-8.  The reference is the root
    of dL/dtheta from linear drag's closed-form velocity, in 30-digit mpmath."""
    best = optima("linear", n=[beta], v0=1.0)
    theta = float(best["theta_max_deg"][0])
    uncertainty = float(best["theta_max_uncertainty_deg"][0])
    exact = mp_linear_theta_max_deg(beta, math.radians(theta))
    assert abs(theta - exact) <= uncertainty, (theta - exact, uncertainty)
    assert abs(theta - exact) <= 1e-6, theta - exact  # a tenth of the promise, and better
