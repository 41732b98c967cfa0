"""The flight from infinite launch speed (p > 2) against two independent methods.

Strength 3 (independent methods at higher or comparable precision):

- DOP853 in terminal-speed units, started at a large finite speed ``V`` at the end of the
  straight line on which the speed falls from infinity to ``V`` (length
  ``V^(2-p)/(p-2)``, added analytically, as are its time, height and width).  The line
  neglects gravity, an error ``O(V^-p)``: ``V`` is chosen so that ``V^-p <= 1e-12``.
- The finite-``beta`` engine as ``beta`` grows: its optimum angle approaches ``theta_inf``
  as ``beta^-(1-2/p)`` with the coefficient that :func:`arcmax.core.limit.limit_approach`
  predicts, and its arc length, in ``v_t^2/g``, approaches ``L_inf`` less the straight line
  and the last stretch of the fall.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import arcmax
from arcmax.core import limit
from arcmax.core.hodograph import hodograph_flight

#: Launch speeds for the DOP853 check (terminal-speed units): V^-p <= 1e-12.
SPEED = {2.5: 1e5, 3.0: 1e4, 4.0: 1e3}


def _dop853_from_line(theta: float, p: float) -> dict[str, float]:
    """The limit flight by DOP853 from speed ``V`` at the end of the straight line."""
    speed = SPEED[p]
    line = speed ** (2.0 - p) / (p - 2.0)
    line_time = speed ** (1.0 - p) / (p - 1.0)

    def rhs(_t, y):
        v = np.hypot(y[2], y[3])
        drag = v ** (p - 1.0)
        return [y[2], y[3], -drag * y[2], -1.0 - drag * y[3], v]

    def land(_t, y):
        return y[1]

    land.terminal, land.direction = True, -1.0
    start = [line * np.cos(theta), line * np.sin(theta)]
    sol = solve_ivp(
        rhs,
        (0.0, 50.0),
        [*start, speed * np.cos(theta), speed * np.sin(theta), 0.0],
        method="DOP853",
        rtol=1e-13,
        atol=1e-16,
        events=land,
    )
    y = sol.y_events[0][0]
    return {
        "arc_length": line + y[4],
        "flight_time": line_time + sol.t_events[0][0],
        "range": y[0],
    }


@pytest.mark.parametrize("p", [2.5, 3.0, 4.0])
@pytest.mark.parametrize("theta_deg", [40.0, 70.0])
def test_limit_flight_against_dop853_from_a_finite_speed(theta_deg, p):
    theta = np.radians(theta_deg)
    mine = limit.limit_flight(theta, p)
    ref = _dop853_from_line(theta, p)
    for key, value in ref.items():
        err = abs(mine[key] / value - 1.0)
        assert err < 1e-10, f"{key}: relative difference {err:.2e}"


@pytest.mark.parametrize("p", [3.0, 4.0])
def test_finite_beta_optimum_approaches_the_limit_as_predicted(p):
    # theta*(beta) - theta_inf = coeff beta^-(1-2/p) (1 + O(beta^-(1-2/p))): the ratio's
    # distance from the predicted coefficient falls by the factor 10^(1-2/p) a decade.
    law = limit.limit_approach(p)
    gaps = []
    for beta in (1e4, 1e5, 1e6):
        got = arcmax.optimum("power", n=beta, p=p)["theta_max_deg"]
        ratio = (got - law["theta_inf_deg"]) / beta ** -(1.0 - 2.0 / p)
        gaps.append(abs(ratio / law["theta_coeff_deg"] - 1.0))
    assert gaps[0] > gaps[1] > gaps[2]
    assert gaps[2] < 0.01, gaps
    assert gaps[1] / gaps[2] > 10 ** (1.0 - 2.0 / p) * 0.7


@pytest.mark.parametrize("p", [2.5, 3.0, 4.0])
def test_finite_beta_arc_length_is_the_limit_less_the_line_and_the_last_fall(p):
    # L_beta(theta) beta^(2/p) = L_inf - s (1 + sin theta / sin phi_f) + o(s), s =
    # beta^-(1-2/p)/(p-2): the remainder over s falls with s.
    theta = np.radians(60.0)
    lim = limit.limit_flight(theta, p)
    g = 1.0 + np.sin(theta) / np.sin(lim["impact_angle"])
    rest = []
    for beta in (1e4, 1e6):
        s = beta ** -(1.0 - 2.0 / p) / (p - 2.0)
        length = hodograph_flight(np.array([theta]), beta, p).arc_length[0] * beta ** (2 / p)
        rest.append(abs(length - (lim["arc_length"] - s * g)) / s)
    assert rest[1] < rest[0] * 10 ** -(1.0 - 2.0 / p) * 2.0
    assert rest[1] < 0.05 * g


def test_limit_optimum_is_resolved_to_1e_6_degrees():
    out = limit.limit_optimum(3.0)
    assert out["theta_inf_err_deg"] < 1e-6
    # The slope vanishes there and the arc length is a maximum.
    t = np.radians(out["theta_inf_deg"])
    for d in (-1e-3, 1e-3):
        assert limit.limit_arc_length(t + d, 3.0) < out["arc_length_inf"]


@pytest.mark.parametrize(("theta", "p"), [(1.0, 2.0), (1.0, 4.5), (0.0, 3.0), (np.pi / 2, 3.0)])
def test_limit_flight_names_what_is_out_of_range(theta, p):
    with pytest.raises(ValueError, match=r"p = |theta = "):
        limit.limit_flight(theta, p)
