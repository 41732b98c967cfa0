"""Vacuum: exact closed forms and limits (strength 1: closed forms)."""

import mpmath as mp
import numpy as np
import pytest

import arcmax

ANGLES = np.radians(np.linspace(0.5, 90.0, 180))


def test_closed_forms_match_direct_integration_of_the_speed():
    # L = int_0^T sqrt(c^2 + (s - t)^2) dt, done independently in mpmath.
    frame = arcmax.sweep("vacuum", ANGLES[::17], v0=1.0, g=1.0)
    for theta, arc in zip(frame["theta_rad"], frame["arc_length"], strict=True):
        s, c = mp.sin(theta), mp.cos(theta)
        exact = mp.quad(lambda t, c=c, s=s: mp.sqrt(c**2 + (s - t) ** 2), [0, s, 2 * s])
        assert arc == pytest.approx(float(exact), rel=1e-14)


def test_range_time_height_and_impact():
    frame = arcmax.sweep("vacuum", ANGLES, v0=3.0, g=9.81)
    s, c = np.sin(ANGLES), np.cos(ANGLES)
    np.testing.assert_allclose(frame["flight_time"], 2 * 3.0 * s / 9.81, rtol=1e-15)
    np.testing.assert_allclose(frame["range"], 9.0 * 2 * s * c / 9.81, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(frame["max_height"], 9.0 * s**2 / (2 * 9.81), rtol=1e-15)
    np.testing.assert_allclose(frame["impact_speed"], 3.0)
    np.testing.assert_allclose(frame["impact_angle_deg"], np.degrees(ANGLES), rtol=1e-15)


def test_vertical_throw_arc_is_twice_the_height():
    row = arcmax.sweep("vacuum", [np.pi / 2], v0=2.0, g=4.0).iloc[0]
    assert row["arc_length"] == pytest.approx(2 * row["max_height"], rel=1e-15)
    assert row["arc_length"] == pytest.approx(1.0, rel=1e-15)  # v0^2/g
    assert row["range"] == 0.0


def test_small_angle_limit():
    # L -> range as theta -> 0: L/R = 1 + theta^2/6 + O(theta^4) for the parabola.
    theta = np.array([1e-8, 1e-6, 1e-4])
    frame = arcmax.sweep("vacuum", theta)
    np.testing.assert_allclose(frame["arc_length"] / frame["range"], 1 + theta**2 / 6, rtol=1e-12)


def test_optimum_is_root_of_the_vacuum_condition():
    # sin(theta) artanh(sin theta) = 1 (the paper's reference [6]): 56.4658 deg, L = 1.19968.
    with mp.workdps(30):
        root = mp.findroot(lambda t: mp.sin(t) * mp.atanh(mp.sin(t)) - 1, 1.0)
        exact_deg = float(mp.degrees(root))
        exact_arc = float(mp.sin(root) + mp.cos(root) ** 2 * mp.atanh(mp.sin(root)))
    best = arcmax.optimum("vacuum", v0=2.0, g=9.81)
    assert best["theta_max_deg"] == pytest.approx(exact_deg, abs=1e-8)
    assert round(best["theta_max_deg"], 4) == 56.4658
    assert best["arc_length_max"] == pytest.approx(exact_arc * 4.0 / 9.81, rel=1e-13)
    assert round(exact_arc, 5) == 1.19968
    assert best["beta"] == 0.0
