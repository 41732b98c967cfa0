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
from mp_reference import mp_flight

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
