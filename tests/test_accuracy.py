"""Accuracy against independent references (strength 3: other methods, higher precision).

The promise (docstrings, README): relative error <= 1e-10 in arc length, flight time and
range, for every model, 0 < theta <= 90 deg and 0 <= beta <= 1000; theta* within 1e-5 deg.
The tests hold the engine to that promise, and report the measured error in the assertion.
"""

import itertools

import mpmath as mp
import numpy as np
import pytest
from references.dop853_reference import reference_sweep
from references.mp_reference import mp_flight, mp_flight_z

import arcmax
from arcmax.core.hodograph import hodograph_flight
from arcmax.core.linear import linear_flight
from arcmax.engine import dimensionless_flight, dimensionless_flights
from arcmax.params import make_medium

PROMISE = 1e-10
KEYS = ("arc_length", "flight_time", "range", "max_height", "impact_speed")

# (theta in degrees, beta, p): every method and regime, from grazing to near-vertical and from
# weak to strong drag (steep landings, where the phi-formulation is ill-conditioned, are
# left to the DOP853 comparison below).  Kept to points where mpmath takes < 2 s.
MP_CASES = [
    (1e-6, 1000.0, 2.0),
    (1e-6, 1.0, 0.5),
    (0.3, 0.01, 1.0),
    (0.3, 1.0, 1.0),
    (5.0, 1e-3, 2.0),
    (30.0, 1.0, 1.0),
    (45.0, 1.0, 2.0),
    (60.0, 1.0, 1.5),
    (60.3, 0.05, 1.0),
    (70.0, 3.0, 1.0),
    (75.0, 10.0, 3.0),
    (20.0, 1000.0, 2.0),
    (50.0, 20.0, 1.0),
    (40.0, 0.5, 0.25),
    (55.0, 1.0, 4.0),
    (85.0, 1.0, 2.0),
]


@pytest.mark.parametrize(("theta_deg", "beta", "p"), MP_CASES)
def test_against_mpmath(theta_deg, beta, p):
    model = {1.0: "linear", 2.0: "quadratic"}.get(p, "power")
    medium = make_medium(model, n=beta, p=p if model == "power" else None)
    theta = np.radians(theta_deg)
    flight = dimensionless_flight(medium, np.array([theta]))
    exact = mp_flight(theta, beta, p, float(flight.impact_angle[0]))
    for key in KEYS:
        err = abs(getattr(flight, key)[0] / float(exact[key]) - 1)
        assert err < PROMISE, f"{key}: relative error {err:.2e}"
    assert float(abs(flight.impact_angle[0] - exact["impact_angle"])) < 1e-12


@pytest.mark.parametrize(
    ("model", "n", "p"),
    [
        ("linear", 1.0, None),
        ("quadratic", 1.0, None),
        ("power", 1.0, 1.5),
        ("quadratic", 1000.0, None),
        ("linear", 1000.0, None),
        ("power", 30.0, 3.0),
        ("linear", 0.02, None),
        ("power", 3.0, 0.5),
    ],
)
def test_against_dop853_reference(model, n, p):
    # The time-domain reference at rtol 1e-12 over the whole angle range.
    theta = np.radians(np.array([0.5, 3.0, 15.0, 35.0, 55.0, 70.0, 82.0, 88.0, 89.9, 90.0]))
    got = arcmax.sweep(model, theta, n=n, v0=2.0, g=9.81, p=p)
    ref = reference_sweep(model, theta, n=n, v0=2.0, g=9.81, p=p, rtol=1e-13, atol=1e-15)
    for key in ("arc_length", "flight_time", "range", "max_height"):
        scale = np.where(got[key] == 0, 1.0, ref[key])
        err = np.abs(got[key] - ref[key]) / np.abs(scale)
        if key == "range":  # zero at 90 deg: compare absolutely there
            err[-1] = abs(got[key].iloc[-1]) / (4.0 / 9.81)
        assert err.max() < 2e-11, f"{key}: {err.max():.2e} at {np.argmax(err)}"


@pytest.mark.parametrize("n", [0.05, 1.0, 30.0, 1000.0])
@pytest.mark.parametrize("model", ["linear", "quadratic"])
def test_dop853_reference_meets_the_vertical_throw_closed_form(model, n):
    """Closed form: the oracle itself, at the vertical throw, where |v| = |v_y| has a kink at
    the apex (a step across it puts the quadratic arc length 1e-8 off at n = 1).  Up and
    down cover the apex height H each: 2H = ln(1 + n v0^2/g)/n (quadratic), and
    2 (v0/n - g/n^2 ln(1 + n v0/g)) (linear)."""
    v0, g = 2.0, 9.81
    ref = reference_sweep(model, np.array([np.pi / 2]), n=n, v0=v0, g=g, rtol=1e-13, atol=1e-15)
    if model == "quadratic":
        height = np.log1p(n * v0**2 / g) / (2 * n)
    else:
        height = v0 / n - g / n**2 * np.log1p(n * v0 / g)
    assert ref["max_height"][0] == pytest.approx(height, rel=1e-12)
    assert ref["arc_length"][0] == pytest.approx(2 * height, rel=1e-12)


def test_linear_closed_form_against_quadrature_where_both_apply():
    # Two formulations of linear drag: the Lambert-W/elementary closed forms and the p = 1
    # hodograph quadrature, over the region where the engine uses the closed form.
    theta = np.radians(np.linspace(1.0, 89.999, 400))
    for beta in (0.1, 0.5, 1.0, 7.0, 60.0, 1000.0):
        a, b = linear_flight(theta, beta), hodograph_flight(theta, beta, 1.0)
        for key in KEYS:
            err = np.max(np.abs(getattr(a, key) / getattr(b, key) - 1))
            assert err < 1e-11, f"beta={beta} {key}: {err:.2e}"


def test_linear_flight_time_is_the_lambert_root():
    # (1 + beta s)(1 - e^{-beta T}) = beta T, solved at 40 digits.
    theta = np.radians([0.01, 1.0, 30.0, 60.0, 90.0])
    for beta in (1e-4, 0.3, 1.0, 1000.0):
        times = arcmax.sweep("linear", theta, n=beta)["flight_time"]
        for t, tf in zip(theta, times, strict=True):
            with mp.workdps(40):
                a = 1 + beta * mp.sin(t)
                u = a + mp.lambertw(-a * mp.exp(-a))
                assert tf == pytest.approx(float(mp.re(u) / beta), rel=1e-13)


def test_lambert_w0_against_mpmath():
    """The engine's own W_0 (no scipy.special) against 40-digit mpmath at the same z: within
    the conditioning of W_0, eps / |1 + W|, which grows towards the branch point -1/e; at
    z = -a e^{-a} (the flight time's), a from 1.01 to 1e6, and within 1e-16 to 0.1 of -1/e."""
    from arcmax.core.linear import _lambert_w0

    eps = np.finfo(float).eps
    a = 1.0 + np.geomspace(1e-2, 1e6, 4000)
    z = np.concatenate([-a * np.exp(-a), -np.exp(-1.0) + np.geomspace(1e-16, 0.1, 400)])
    w = _lambert_w0(z)
    with mp.workdps(40):
        ref = np.array([float(mp.lambertw(mp.mpf(float(x)))) for x in z])
    zero = ref == 0.0  # z underflowed
    assert zero.sum() > 1000 and (w[zero] == 0.0).all()
    err = np.abs(w[~zero] / ref[~zero] - 1.0)
    worst = np.max(err / (eps / np.abs(1.0 + ref[~zero]) + eps))
    assert worst < 1.0, f"{worst:.2f} of the bound"
    flight = (np.arange(z.size) < a.size)[~zero]  # the flight time's z
    assert np.max(err[flight]) < 2e-14


def test_linear_flight_time_to_rounding():
    """The closed-form flight time, from the W_0 guess and Newton, to a few ulps."""
    from arcmax.core.linear import flight_time

    s = np.sin(np.radians([0.5, 1.0, 10.0, 30.0, 60.0, 89.0, 90.0]))
    worst = 0.0
    for beta in (1e-2, 0.1, 1.0, 10.0, 1e3, 1e6):
        for si, ti in zip(s, flight_time(s, beta), strict=True):
            with mp.workdps(40):
                a = 1 + beta * mp.mpf(float(si))
                u = a + mp.lambertw(-a * mp.exp(-a))
                worst = max(worst, abs(ti / float(mp.re(u) / beta) - 1))
    assert worst < 4 * np.finfo(float).eps, f"{worst:.2e}"


def test_quadratic_vertical_closed_form():
    # Up: H = log(1+beta)/(2 beta); down: v_f = (1+beta)^-1/2 (from v dv/dy = beta v^2 - 1).
    for beta in (1e-3, 1.0, 1000.0):
        row = arcmax.sweep("quadratic", [np.pi / 2], n=beta).iloc[0]
        assert row["max_height"] == pytest.approx(np.log1p(beta) / (2 * beta), rel=1e-14)
        assert row["arc_length"] == pytest.approx(2 * row["max_height"], rel=1e-15)
        assert row["impact_speed"] == pytest.approx((1 + beta) ** -0.5, rel=1e-14)


def _optimum_from_reference(model, n, p=None):
    """theta* from the DOP853 reference alone: Brent on its dL/dtheta, the five-point
    differences at steps h and 2h extrapolated (error O(h^6)).  Near the vertical, where
    ``L`` goes as ``delta^2 ln delta``, the plain difference at h = 1e-3 is off: at linear
    n = 10 (89.4 degrees) it put the optimum 3.4e-6 degrees low."""
    from scipy.optimize import brentq

    def slope(t):
        h = 1e-3
        f = reference_sweep(
            model, t + h * np.array([-4, -2, -1, 1, 2, 4]), n=n, p=p, rtol=1e-13, atol=1e-16
        )
        a = f["arc_length"]
        d_h = (a[1] - 8 * a[2] + 8 * a[3] - a[4]) / (12 * h)
        d_2h = (a[0] - 8 * a[1] + 8 * a[4] - a[5]) / (24 * h)
        return (16 * d_h - d_2h) / 15

    best = np.radians(arcmax.optimum(model, n=n, p=p)["theta_max_deg"])
    hi = min(best + 0.02, np.pi / 2 - 4.5e-3)  # the stencil reaches 4e-3 rad above
    return np.degrees(brentq(slope, best - 0.02, hi, xtol=1e-13))


@pytest.mark.parametrize(
    ("model", "n", "p"),
    [
        ("linear", 1.0, None),
        ("linear", 10.0, None),
        ("quadratic", 1.0, None),
        ("quadratic", 100.0, None),
        ("power", 1.0, 0.5),
    ],
)
def test_optimum_angle_against_reference(model, n, p):
    got = arcmax.optimum(model, n=n, p=p)["theta_max_deg"]
    assert got == pytest.approx(_optimum_from_reference(model, n, p), abs=1e-6)


def test_optimum_is_a_stationary_maximum():
    for model, n, p in [("linear", 0.3, None), ("quadratic", 1000.0, None), ("power", 10.0, 2.5)]:
        best = arcmax.optimum(model, n=n, p=p)
        t = np.radians(best["theta_max_deg"])
        around = arcmax.sweep(model, t + np.array([-1e-3, 0.0, 1e-3]), n=n, p=p)["arc_length"]
        assert around[1] > around[0] and around[1] > around[2]
        assert around[1] == pytest.approx(best["arc_length_max"], rel=1e-15)


def test_optimum_creeps_towards_vertical_with_drag():
    angles = [
        arcmax.optimum("quadratic", n=b)["theta_max_deg"] for b in (0.0, 0.1, 1, 10, 100, 1000)
    ]
    assert angles[0] == pytest.approx(56.4658, abs=1e-4)
    assert all(b > a for a, b in itertools.pairwise(angles))
    assert angles[-1] < 90.0


def test_strong_drag_puts_the_maximum_at_the_vertical():
    # L is even about 90 deg.  For linear drag at beta = 1000 it rises monotonically towards the
    # vertical, and the maximum is within the engine's resolution of it.
    best = arcmax.optimum("linear", n=1000.0)
    assert 90.0 - best["theta_max_deg"] <= 1e-5
    assert best["theta_max_uncertainty_deg"] <= 1e-5
    vertical = arcmax.sweep("linear", [np.pi / 2], n=1000.0)["arc_length"].iloc[0]
    assert vertical == pytest.approx(best["arc_length_max"], rel=4e-15)  # indistinguishable
    arcs = arcmax.sweep("linear", np.radians([80.0, 89.0, 89.9, 89.99, 90.0]), n=1000.0)
    assert np.all(np.diff(arcs["arc_length"]) > 0)


@pytest.mark.parametrize(("n", "gap_deg"), [(25.0, 4.98e-4), (28.0, 1.19e-4)])
def test_maximum_just_below_the_vertical(n, gap_deg):
    # Near the critical drag the maximum sits a few 1e-4 deg below 90, above L(90) by only
    # ~1e-12 relative: the near-vertical search must find it, not return 90.
    best = arcmax.optimum("linear", n=n)
    gap = 90.0 - best["theta_max_deg"]
    assert gap == pytest.approx(gap_deg, abs=best["theta_max_uncertainty_deg"])
    assert best["theta_max_uncertainty_deg"] < 0.2 * gap
    around = np.radians(best["theta_max_deg"] + np.array([-2 * gap, 0.0, gap]))
    arcs = arcmax.sweep("linear", around, n=n)["arc_length"].to_numpy()
    assert arcs[1] > arcs[0] and arcs[1] > arcs[2]  # above both 90 - 3 gap and 90 itself


def test_uncertainty_is_reported_and_small_away_from_the_vertical():
    for model, n, p in [
        ("vacuum", 0.0, None),
        ("linear", 1.0, None),
        ("power", 10.0, 2.5),
        ("quadratic", 1000.0, None),
    ]:
        assert arcmax.optimum(model, n=n, p=p)["theta_max_uncertainty_deg"] < 1e-8


# Power-law points whose descent only the analytic terminal tail finishes (without it:
# "descent did not land"): the fall at beta = 10 in the time domain, and beta = 1000 (a fall
# of up to 1e12 in z, beyond any time-domain solver) against the z-form mpmath reference.
@pytest.mark.parametrize("p", [0.4, 0.45, 0.47])
def test_repaired_power_points_against_dop853(p):
    theta = np.radians(np.array([0.5, 15.0, 55.0, 82.0, 89.9]))
    got = arcmax.sweep("power", theta, n=10.0, p=p)
    ref = reference_sweep("power", theta, n=10.0, p=p, rtol=1e-13, atol=1e-15)
    for key in ("arc_length", "flight_time", "range", "max_height"):
        err = np.max(np.abs(got[key] / ref[key] - 1))
        assert err < 2e-11, f"{key}: {err:.2e}"


MP_Z_CASES = [
    (60.0, 10.0, 0.4),
    (60.0, 1000.0, 0.4),
    (30.0, 1000.0, 0.27),
    (80.0, 1000.0, 0.3),
    (5.0, 1000.0, 0.69),
    (45.0, 1000.0, 0.82),
]


@pytest.mark.parametrize(("theta_deg", "beta", "p"), MP_Z_CASES)
def test_repaired_power_points_against_mpmath(theta_deg, beta, p):
    theta = np.radians(theta_deg)
    flight = dimensionless_flights("power", p, np.array([beta]), np.array([theta]))
    z_f = float(np.arcsinh(np.tan(flight.impact_angle[0])))
    exact = mp_flight_z(theta, beta, p, z_guess=z_f)
    for key in KEYS:
        err = abs(getattr(flight, key)[0] / float(exact[key]) - 1)
        assert err < PROMISE, f"{key}: relative error {err:.2e}"
