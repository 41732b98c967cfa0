"""Properties over random inputs (strength 4: hypothesis), over the whole promised range.

beta = n v0^p / g in [0, BETA_MAX = 1e6], v0 in [1e-3, 1e3], g in [0.1, 100], p in [0.25, 4]
and launch angles from 1e-6 degrees up to exactly 90.  Every call runs with numpy warnings as
errors.
"""

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import arcmax
from arcmax.params import BETA_MAX

MODELS = st.sampled_from(["vacuum", "linear", "quadratic", "power"])
BETA = st.one_of(
    st.just(0.0),
    st.floats(1e-6, 1000.0),
    st.floats(1000.0, BETA_MAX),
    st.sampled_from([1e-3, 1.0, 1000.0, BETA_MAX]),
)
V0 = st.floats(1e-3, 1e3)
G = st.floats(0.1, 100.0)
P = st.floats(0.25, 4.0)
ANGLE_DEG = st.one_of(st.floats(1e-6, 90.0), st.sampled_from([1e-6, 1e-3, 45.0, 89.999999, 90.0]))
ANGLES = st.lists(ANGLE_DEG, min_size=1, max_size=6)
SETTINGS = settings(max_examples=150, deadline=None)


def _exponent(model, p):
    return {"vacuum": 1.0, "linear": 1.0, "quadratic": 2.0}.get(model, p)


def _sweep(model, angles_deg, beta, v0, g, p):
    exponent = _exponent(model, p)
    n = beta * g / v0**exponent
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return arcmax.sweep(
            model, np.radians(angles_deg), n=n, v0=v0, g=g, p=p if model == "power" else None
        )


@SETTINGS
@given(MODELS, ANGLES, BETA, V0, G, P)
def test_scaling_law(model, angles, beta, v0, g, p):
    # L(n, v0, g) = (v0^2/g) Lambda(beta, theta); T scales with v0/g, speeds with v0.
    scaled = _sweep(model, angles, beta, v0, g, p)
    unit = _sweep(model, angles, beta, 1.0, 1.0, p)
    for key, factor in [
        ("arc_length", v0**2 / g),
        ("range", v0**2 / g),
        ("max_height", v0**2 / g),
        ("flight_time", v0 / g),
        ("impact_speed", v0),
        ("impact_angle_deg", 1.0),
    ]:
        np.testing.assert_allclose(scaled[key], unit[key] * factor, rtol=1e-12, atol=0)


@SETTINGS
@given(MODELS, ANGLES, BETA, V0, G, P)
def test_finite_positive_and_bounded(model, angles, beta, v0, g, p):
    frame = _sweep(model, angles, beta, v0, g, p)
    values = frame.drop(columns=["theta_rad", "theta_deg"]).to_numpy()
    assert np.isfinite(values).all()
    for key in ("arc_length", "flight_time", "max_height", "impact_speed"):
        assert (frame[key] > 0).all(), key
    vertical = frame["theta_deg"] == 90.0
    assert (frame.loc[~vertical, "range"] > 0).all()
    # The path is longer than its chord and than the climb plus the fall.
    slack = 1 + 1e-12
    assert (frame["arc_length"] * slack >= frame["range"]).all()
    assert (frame["arc_length"] * slack >= 2 * frame["max_height"]).all()
    # Drag only slows: the impact is no faster than the launch, and steeper.
    assert (frame["impact_speed"] <= v0 * slack).all()
    assert (frame["impact_angle_deg"] * slack >= frame["theta_deg"]).all()
    assert (frame["impact_angle_deg"] <= 90.0).all()


@SETTINGS
@given(MODELS, BETA, V0, G, P)
def test_vertical_throw(model, beta, v0, g, p):
    frame = _sweep(model, [90.0, 90.0 - 1e-7], beta, v0, g, p)
    up, near = frame.iloc[0], frame.iloc[1]
    assert up["range"] == 0.0
    assert up["arc_length"] == pytest.approx(2 * up["max_height"], rel=1e-13)
    assert up["impact_angle_deg"] == 90.0
    # The vertical throw is the limit of near-vertical throws (a different method).
    for key in ("arc_length", "flight_time", "max_height", "impact_speed"):
        assert near[key] == pytest.approx(up[key], rel=1e-9), key


@settings(max_examples=40, deadline=None)
@given(BETA, V0, G)
def test_vacuum_limit_of_weak_drag(beta, v0, g):
    # As n -> 0 every medium tends to the vacuum: L = L_vac (1 + O(beta)).
    angles = [10.0, 45.0, 80.0]
    vac = _sweep("vacuum", angles, 0.0, v0, g, None)["arc_length"]
    for model in ("linear", "quadratic"):
        weak = _sweep(model, angles, 1e-9, v0, g, None)["arc_length"]
        np.testing.assert_allclose(weak, vac, rtol=1e-8)


def test_power_law_fine_sweep_in_p_with_strong_drag():
    # Valid power-law inputs with p < 0.7 land only through the exact terminal tail.  Every
    # p on a 0.01 grid over the promised range, strong drag (beta 10, 1000 and the largest
    # promised), grazing to vertical angles, all pairs of one p in one vectorised call.
    from arcmax.engine import dimensionless_flights
    from arcmax.params import P_RANGE

    angles = np.radians([1e-6, 0.01, 1.0, 30.0, 60.0, 89.0, 89.999999, 90.0])
    betas = np.array([10.0, 1000.0, BETA_MAX])
    beta = np.repeat(betas, angles.size)
    theta = np.minimum(np.tile(angles, betas.size), np.pi / 2)
    for p in np.round(np.arange(P_RANGE[0], P_RANGE[1] + 1e-9, 0.01), 2):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            f = dimensionless_flights("power", float(p), beta, theta)
        where = f"p={p}"
        for name in ("arc_length", "flight_time", "range", "max_height", "impact_speed"):
            assert np.isfinite(getattr(f, name)).all(), where
        assert (f.arc_length > 0).all() and (f.flight_time > 0).all(), where
        assert (f.arc_length >= f.range).all(), where
        assert (f.arc_length >= 2 * f.max_height * (1 - 1e-12)).all(), where
        # Drag dissipates energy: back at launch height the speed is below the launch speed.
        assert (f.impact_speed <= 1.0).all(), where
        assert ((f.impact_angle > 0) & (f.impact_angle <= np.pi / 2)).all(), where
