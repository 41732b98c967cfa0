"""The sampled paths of Figs. 2-4 (:mod:`arcmax.flight_paths`): the Runge-Kutta paths agree with
the Radau paths they replace, and stiff paths still go to Radau."""

from __future__ import annotations

import importlib
import math

import numpy as np
import pytest

import arcmax
from arcmax.engine import evaluate
from arcmax.params import make_medium

traj = importlib.import_module("arcmax.flight_paths")

#: The media of the paper's and the survey's trajectory figures (n = 1, v0 = 1) and weak drag.
MEDIA = [
    ("quadratic", 1.0, None, 1.0),
    ("power", 1.0, 0.5, 1.0),
    ("power", 1.0, 1.5, 1.0),
    ("power", 1.0, 3.0, 1.0),
    ("power", 0.01, 0.5, 0.5),
    ("quadratic", 0.01, None, 0.5),
    ("quadratic", 0.3, None, 2.0),
]


def _times(medium, theta: float, samples: int = 200) -> np.ndarray:
    return np.linspace(0.0, evaluate(medium, np.array([theta]))["flight_time"][0], samples)


@pytest.mark.parametrize(("model", "n", "p", "v0"), MEDIA)
def test_runge_kutta_paths_match_radau_far_below_a_pixel(model, n, p, v0, monkeypatch) -> None:
    """At the figures' angles the explicit method is accepted and its samples lie within
    1e-10 of the path's extent of Radau's (rtol 1e-10); a pixel of the figures is ~1e-3."""
    medium = make_medium(model, n=n, v0=v0, g=1.0, p=p)
    for deg in (30.0, 48.0, 66.0, 84.0):
        theta = math.radians(deg)
        t = _times(medium, theta)
        expected = traj._radau(medium, theta, t)
        monkeypatch.setattr(traj, "_radau", _no_radau)
        got = traj._integrated(medium, theta, t)
        monkeypatch.undo()
        extent = max(np.ptp(expected[0]), np.ptp(expected[1]))
        for a, b in zip(got, expected, strict=True):
            assert np.abs(a - b).max() <= 1e-10 * extent, (model, p, deg)


def _no_radau(*_args):
    raise AssertionError("the path went to Radau")


@pytest.mark.parametrize(("n", "p", "v0"), [(10.0, 0.25, 1.0), (100.0, 0.5, 2.0)])
def test_stiff_paths_go_to_radau(n, p, v0, monkeypatch) -> None:
    """Strong drag with p < 1: the explicit steps do not converge at fourth order, and the
    path is integrated by Radau instead."""
    medium = make_medium("power", n=n, v0=v0, g=1.0, p=p)
    theta = math.radians(48.0)
    t = _times(medium, theta)
    calls = []
    radau = traj._radau
    monkeypatch.setattr(traj, "_radau", lambda *a: calls.append(1) or radau(*a))
    x, y = traj._integrated(medium, theta, t)
    assert calls == [1]
    assert np.isfinite(x).all() and np.isfinite(y).all()


def test_sample_paths_are_the_table_of_trajectory() -> None:
    """``trajectory`` is ``sample_paths`` as a long table, row by row."""
    theta = np.radians([30.0, 66.0])
    frame = traj.trajectory("quadratic", theta, n=1.0, samples=7)
    angles, t, x, y = traj.sample_paths("quadratic", theta, n=1.0, samples=7)
    assert list(frame.columns) == ["theta_rad", "theta_deg", "t", "x", "y"]
    np.testing.assert_array_equal(frame["theta_rad"], angles.repeat(7))
    np.testing.assert_array_equal(frame["theta_deg"], np.degrees(angles.repeat(7)))
    for name, values in (("t", t), ("x", x), ("y", y)):
        np.testing.assert_array_equal(frame[name], values.ravel())
    assert (y[:, -1] == 0.0).all()


def test_paths_of_many_samples_go_to_radau_without_runge_kutta(monkeypatch) -> None:
    """More samples than RK_MAX_STEPS can check by halving: Radau at once (a 100,000-sample
    path under strong drag once cost ~12 s of Runge-Kutta runs before reaching Radau); fewer
    samples of the same path still take the explicit method."""
    medium = make_medium("power", n=1e6, v0=1.0, g=1.0, p=4.0)
    theta = math.radians(40.0)
    t = _times(medium, theta, samples=traj.RK_MAX_STEPS // 2 + 2)

    def no_runge_kutta(*_args):
        raise AssertionError("Runge-Kutta ran")

    monkeypatch.setattr(traj, "_runge_kutta", no_runge_kutta)
    got = traj._integrated(medium, theta, t)
    for a, b in zip(got, traj._radau(medium, theta, t), strict=True):
        np.testing.assert_array_equal(a, b)
    monkeypatch.undo()
    calls, runge_kutta = [], traj._runge_kutta
    monkeypatch.setattr(traj, "_radau", _no_radau)
    monkeypatch.setattr(
        traj, "_runge_kutta", lambda *args: calls.append(args[-1]) or runge_kutta(*args)
    )
    quadratic = make_medium("quadratic", n=1.0, v0=1.0, g=1.0)
    traj._integrated(quadratic, theta, _times(quadratic, theta, samples=200))
    assert calls and max(calls) * 199 <= traj.RK_MAX_STEPS


@pytest.mark.parametrize(
    ("n", "v0", "g"),
    [(1e-12, 10.0, 9.81), (1e-6, 30.0, 9.81), (1.0, 1.0, 1.0), (1e-18, 1e18, 1e36)],
)
def test_linear_paths_hold_their_accuracy_under_weak_drag(n, v0, g) -> None:
    """y = (v0 s + g/n)(1 - e^{-nt})/n - g t/n cancels terms ~1/beta times y: at beta =
    1e-12 it lost 4 digits, and the path of n = 1e-18, v0 = 1e18, g = 1e36 (beta = 1e-36)
    came out 1e20 m high, crashing Fig. 2's layout.  Against the closed form in 60 digits."""
    import mpmath as mp

    from arcmax.flight_paths import trajectory

    frame = trajectory("linear", [math.radians(48.0)], n=n, v0=v0, g=g, samples=50)
    theta = mp.radians(48)
    with mp.workdps(60):
        nn, vv, gg = mp.mpf(n), mp.mpf(v0), mp.mpf(g)
        want_x, want_y = [], []
        for t in frame["t"]:
            decay = -mp.expm1(-nn * mp.mpf(t)) / nn
            want_x.append(float(vv * mp.cos(theta) * decay))
            want_y.append(float((vv * mp.sin(theta) + gg / nn) * decay - gg * mp.mpf(t) / nn))
    extent = v0 * v0 / g
    np.testing.assert_allclose(frame["x"], want_x, rtol=0, atol=1e-14 * extent)
    np.testing.assert_allclose(frame["y"], want_y, rtol=0, atol=1e-14 * extent)


def test_stiff_trajectories_finish_and_land() -> None:
    """p = 0.25 under strong drag: the fall at terminal speed is stiff (it took DOP853 minutes);
    the path must end where the engine says (range 0 for the vertical throw)."""
    frame = arcmax.trajectory("power", np.pi / 2, n=10.0, p=0.25, samples=50)
    flight = arcmax.sweep("power", [np.pi / 2], n=10.0, p=0.25)["flight_time"][0]
    assert frame["t"].iloc[-1] == pytest.approx(flight, rel=1e-12)
    assert abs(frame["x"].iloc[-1]) < 1e-12 and frame["y"].iloc[-1] == 0.0
    height = arcmax.sweep("power", [np.pi / 2], n=10.0, p=0.25)["max_height"][0]
    assert (frame["y"] <= height * (1 + 1e-9)).all() and (frame["y"] >= -1e-12).all()


def test_a_path_beyond_the_step_budget_is_refused_with_a_message() -> None:
    with pytest.raises(RuntimeError, match="integration steps"):
        arcmax.trajectory("power", np.radians(89.0), n=1e6, p=0.25, samples=10)
    with pytest.raises(ValueError, match=r"samples must be an integer in \[2, 100000\]"):
        arcmax.trajectory("linear", 1.0, n=1.0, samples=10**12)


@pytest.mark.parametrize(("model", "p"), [("quadratic", None), ("power", 0.5), ("power", 3.0)])
def test_integrated_paths_land_at_the_engines_range(model: str, p: float | None) -> None:
    """The Radau path (an independent method) ends at the hodograph engine's range."""
    theta = np.radians([20.0, 60.0])
    frame = arcmax.trajectory(model, theta, n=2.0, p=p, samples=20)
    ends = frame.groupby("theta_rad")["x"].last().to_numpy()
    expected = arcmax.sweep(model, theta, n=2.0, p=p)["range"].to_numpy()
    assert ends == pytest.approx(expected, rel=1e-8)
