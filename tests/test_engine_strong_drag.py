"""The promise at the strong-drag end, beta up to ``BETA_MAX = 1e6``.

Every model against the z-form mpmath reference (:func:`mp_reference.mp_flight_z`, 40 digits,
a fall of up to ~1e12 in ``z`` done in its own variable) and the vertical throw against
:func:`mp_reference.mp_vertical`.  Two defects that this end exposed are pinned here: the
closed-form ``int (c cosh)^p`` (p = 1, 2) formed panel widths as differences of node
coordinates (5e-11 at beta = 1e6, 89 deg), and the linear flight time's Newton polish
amplified rounding by ``(beta s)^2`` (5.6e-11 at beta = 1e6, 30 deg).
"""

import numpy as np
import pytest
from references.mp_reference import mp_flight_z, mp_vertical

from arcmax.engine import dimensionless_flights
from arcmax.params import BETA_MAX

PROMISE = 1e-10
KEYS = ("arc_length", "flight_time", "range", "max_height", "impact_speed")
MODEL = {1.0: "linear", 2.0: "quadratic"}

CASES = [
    (30.0, BETA_MAX, 1.0),
    (89.999999, BETA_MAX, 1.0),
    (89.0, BETA_MAX, 2.0),
    (0.5, BETA_MAX, 2.0),
    (60.0, 1e4, 2.0),
    (60.0, BETA_MAX, 0.25),
    (89.999999, BETA_MAX, 0.5),
    (1e-6, BETA_MAX, 0.5),
    (30.0, BETA_MAX, 1.5),
    (0.5, BETA_MAX, 3.0),
    (5.0, BETA_MAX, 4.0),
]


def _flight(p, beta, theta):
    return dimensionless_flights(MODEL.get(p, "power"), p, np.array([beta]), np.array([theta]))


@pytest.mark.parametrize(("theta_deg", "beta", "p"), CASES)
def test_strong_drag_against_mpmath(theta_deg, beta, p):
    theta = np.radians(theta_deg)
    flight = _flight(p, beta, theta)
    z_f = float(np.arcsinh(np.tan(flight.impact_angle[0])))
    exact = mp_flight_z(theta, beta, p, z_guess=z_f)
    for key in KEYS:
        err = abs(getattr(flight, key)[0] / float(exact[key]) - 1)
        assert err < PROMISE, f"{key}: relative error {err:.2e}"


@pytest.mark.parametrize(
    ("beta", "p"),
    [
        (BETA_MAX, 1.0),
        (BETA_MAX, 0.25),
        (1e4, 1.5),
        (BETA_MAX, 4.0),
        (6.3, 0.5),
        (1e-12, 0.25),
        (0.3, 3.0),
    ],
)
def test_strong_drag_vertical_against_mpmath(beta, p):
    flight = _flight(p, beta, np.pi / 2)
    exact = mp_vertical(beta, p)
    for key in ("arc_length", "flight_time", "max_height", "impact_speed"):
        err = abs(getattr(flight, key)[0] / float(exact[key]) - 1)
        assert err < PROMISE, f"{key}: relative error {err:.2e}"
    assert flight.range[0] == 0.0
