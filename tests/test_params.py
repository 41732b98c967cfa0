"""Bad input raises ValueError naming the argument, its value and what is allowed."""

import math

import numpy as np
import pytest

import arcmax
from arcmax.params import make_medium

GOOD = {"n": 1.0, "v0": 1.0, "g": 1.0}


@pytest.mark.parametrize(
    ("model", "kwargs", "words"),
    [
        ("air", {}, ["model", "'air'", "vacuum, linear, quadratic, power"]),
        ("linear", {"n": -1.0}, ["n", "-1.0", ">= 0"]),
        ("linear", {"v0": 0.0}, ["v0", "0.0", "> 0"]),
        ("linear", {"v0": -2.0}, ["v0", "-2.0", "> 0"]),
        ("linear", {"g": 0.0}, ["g", "0.0", "> 0"]),
        ("linear", {"g": -9.81}, ["g", "-9.81", "> 0"]),
        ("linear", {"n": math.nan}, ["n", "nan", "finite real"]),
        ("linear", {"v0": math.inf}, ["v0", "inf", "finite real"]),
        ("linear", {"g": "9.81"}, ["g", "'9.81'", "finite real"]),
        ("linear", {"n": True}, ["n", "True", "finite real"]),
        ("power", {}, ["p", "required", "0.25 <= p <= 4"]),
        ("power", {"p": 0.0}, ["p", "0.0", "> 0"]),
        ("power", {"p": -1.5}, ["p", "-1.5", "> 0"]),
        ("power", {"p": math.nan}, ["p", "nan", "finite real"]),
        ("power", {"p": 0.1}, ["p", "0.1", "[0.25, 4]"]),
        ("power", {"p": 5.0}, ["p", "5.0", "[0.25, 4]"]),
        ("quadratic", {"p": 1.5}, ["p=1.5", "quadratic", "power"]),
        ("linear", {"n": 2.0e6}, ["beta", "2e+06", "1e+06"]),
    ],
)
def test_bad_medium(model, kwargs, words):
    args = {**GOOD, **kwargs}
    for call in (
        lambda: arcmax.sweep(model, [0.5], **args),
        lambda: arcmax.optimum(model, **args),
        lambda: arcmax.trajectory(model, [0.5], **args),
    ):
        with pytest.raises(ValueError) as err:
            call()
        for word in words:
            assert word in str(err.value), (word, str(err.value))


@pytest.mark.parametrize(
    ("angles", "shown"),
    [
        ([0.0], "0.0"),
        ([-0.1], "-0.1"),
        ([2.0], "2.0"),
        ([np.nan], "nan"),
        ([0.5, np.inf], "inf"),
        ([], "empty"),
        (["a"], "real numbers"),
        ([[0.1, 0.2]], "1-D"),
    ],
)
def test_bad_angles(angles, shown):
    with pytest.raises(ValueError) as err:
        arcmax.sweep("linear", angles, n=1.0)
    assert "theta_rad" in str(err.value)
    assert shown in str(err.value)


def test_vertical_from_degrees_is_accepted():
    frame = arcmax.sweep("quadratic", np.radians([90.0]), n=1.0)
    assert frame["theta_deg"].iloc[0] == 90.0


def test_vacuum_ignores_n_and_p():
    a = arcmax.sweep("vacuum", [0.7], n=5.0, p=3.0)
    b = arcmax.sweep("vacuum", [0.7])
    assert a.equals(b)
    assert arcmax.optimum("vacuum", n=5.0)["n"] == 0.0


def test_named_model_accepts_its_own_exponent():
    a = arcmax.sweep("quadratic", [0.7], n=1.0, p=2.0)
    b = arcmax.sweep("power", [0.7], n=1.0, p=2.0)
    assert a.equals(b)


def test_sweep_columns_and_order():
    frame = arcmax.sweep("linear", [0.2, 0.4], n=1.0)
    assert tuple(frame.columns) == arcmax.SWEEP_COLUMNS
    assert len(frame) == 2


def test_optimum_keys():
    best = arcmax.optimum("power", n=1.0, p=1.5)
    for key in (
        "theta_max_deg",
        "theta_max_rad",
        "arc_length_max",
        "flight_time",
        "range",
        "max_height",
        "beta",
    ):
        assert isinstance(best[key], float)
    assert best["beta"] == 1.0
    assert best["theta_max_rad"] == pytest.approx(np.radians(best["theta_max_deg"]), rel=1e-15)


def test_trajectory_lands_where_the_sweep_says():
    theta = np.pi / 6 + np.pi / 10 * np.arange(4)  # the paper's Figures 2 and 3
    for model in ("vacuum", "linear", "quadratic"):
        path = arcmax.trajectory(model, theta, n=1.0, samples=50)
        ends = path.groupby("theta_rad").tail(1)
        swept = arcmax.sweep(model, theta, n=1.0)
        np.testing.assert_allclose(ends["x"], swept["range"], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(
            path.groupby("theta_rad")["y"].max(), swept["max_height"], rtol=1e-3
        )


# Extreme scales are refused at the door with the supported range, never a silent wrong
# number (unchecked, v0 = 1e-170 gives theta* = 0.5 deg and L = 0, 1e200 an OverflowError,
# and g <= 1e-320 or v0 = 1.3e154 internal "no sign change" messages).
@pytest.mark.parametrize(
    ("model", "kwargs", "shown"),
    [
        ("quadratic", {"n": 1.0, "v0": 1e-170}, "v0=1e-170"),
        ("quadratic", {"n": 1.0, "v0": 1e-158}, "v0=1e-158"),
        ("vacuum", {"v0": 1e200}, "v0=1e+200"),
        ("linear", {"n": 1.0, "g": 1e-320}, "g=1e-320"),
        ("linear", {"n": 1e-300, "v0": 1.3e154}, "v0=1.3e+154"),
        ("linear", {"n": 1.0, "v0": 1e60, "g": 1e-50}, "v0/g"),
    ],
)
def test_extreme_scales_are_refused(model, kwargs, shown):
    for call in (
        lambda: arcmax.optimum(model, **kwargs),
        lambda: arcmax.sweep(model, [0.5], **kwargs),
    ):
        with pytest.raises(ValueError) as err:
            call()
        message = str(err.value)
        assert shown in message and "[1e-100, 1e+100]" in message, message


@pytest.mark.parametrize("v0", [1e-45, 1e45])
def test_large_and_small_scales_inside_the_range_are_exact(v0):
    # Everything scales as v0^2/g and v0/g: the optimum at v0 = 1e+-45 (g = 1, the same
    # beta) is the unit one, scaled.
    unit = arcmax.optimum("quadratic", n=2.0)
    big = arcmax.optimum("quadratic", n=2.0 / v0**2, v0=v0)
    assert big["beta"] == pytest.approx(2.0, rel=1e-14)
    assert big["theta_max_deg"] == pytest.approx(unit["theta_max_deg"], abs=1e-9)
    assert big["arc_length_max"] == pytest.approx(unit["arc_length_max"] * v0**2, rel=1e-12)
    assert big["flight_time"] == pytest.approx(unit["flight_time"] * v0, rel=1e-12)


def test_tiny_angles_are_refused_below_the_smallest_and_exact_above():
    # Angles <= 1e-160 deg with drag gave L/theta ~ 1.005 instead of 2.
    with pytest.raises(ValueError, match=r"at least 1e-100 radians \(5.73e-99 degrees\)"):
        arcmax.sweep("linear", np.radians([1e-160]), n=1.0)
    for model in ("vacuum", "linear", "quadratic"):
        got = arcmax.sweep(model, [1e-100, 1e-60], n=1.0)
        np.testing.assert_allclose(got["arc_length"] / [1e-100, 1e-60], 2.0, rtol=1e-14)
        np.testing.assert_allclose(got["max_height"] / [5e-201, 5e-121], 1.0, rtol=1e-14)


def test_negligible_drag_is_the_vacuum():
    # beta below 1e-30 is computed as vacuum (its terminal speed squared would overflow at
    # p = 0.25 below ~1e-37); just above, the drag is below rounding.
    theta = [0.5, 1.0, np.pi / 2]
    tiny = arcmax.sweep("power", theta, n=1e-70, p=0.25)
    vacuum = arcmax.sweep("vacuum", theta)
    np.testing.assert_array_equal(tiny["arc_length"], vacuum["arc_length"])
    near = arcmax.sweep("power", theta, n=1e-29, p=0.25)
    np.testing.assert_allclose(near["arc_length"], vacuum["arc_length"], rtol=1e-15)


# Acceptance is consistent, real numbers only.
NOT_REAL = [
    "0.5",
    True,
    np.True_,
    0.5 + 0j,
    np.complex128(0.5),
    np.timedelta64(1, "s"),
    np.datetime64("2020-01-01"),
]


@pytest.mark.parametrize("value", NOT_REAL, ids=repr)
def test_angles_and_parameters_must_be_real(value):
    with pytest.raises(ValueError, match="theta_rad must be real numbers"):
        arcmax.sweep("linear", value, n=1.0)
    with pytest.raises(ValueError, match="theta_rad must be real numbers"):
        arcmax.sweep("linear", [0.5, value], n=1.0)
    with pytest.raises(ValueError, match="n must be a finite real number"):
        arcmax.sweep("linear", [0.5], n=value)


@pytest.mark.parametrize(
    "array",
    [
        np.array([0.5 + 1e-3j]),
        np.array([True, False]),
        np.array([1, 2], dtype="m8[s]"),
        np.array(["2020-01-01"], dtype="M8[D]"),
        np.array(["0.5"]),
    ],
    ids=lambda a: str(a.dtype),
)
def test_angle_arrays_of_other_kinds_are_refused(array):
    # Complex angles were silently truncated to their real part.
    with pytest.raises(ValueError, match="theta_rad must be real numbers"):
        arcmax.sweep("linear", array, n=1.0)


def test_real_numbers_of_every_kind_are_accepted():
    from fractions import Fraction

    base = arcmax.sweep("linear", [0.5], n=1.0)["arc_length"].iloc[0]
    for theta, n in [(Fraction(1, 2), Fraction(1)), (np.float32(0.5), np.int64(1)), (0.5, 1)]:
        got = arcmax.sweep("linear", [theta], n=n)["arc_length"].iloc[0]
        assert got == base


def test_float32_vertical_is_accepted():
    # np.float32(pi/2) lies 2.8e-8 above pi/2: within 4 float32 ulps, it is the vertical.
    for theta in (np.float32(np.pi / 2), np.array([0.5, np.pi / 2], dtype=np.float32)):
        got = arcmax.sweep("quadratic", theta, n=1.0)
        assert got["theta_deg"].iloc[-1] == 90.0
    with pytest.raises(ValueError, match="pi/2"):  # float64 keeps its own, tighter, tolerance
        arcmax.sweep("quadratic", [float(np.float32(np.pi / 2))], n=1.0)


def test_negative_zero_drag_is_echoed_as_zero():
    best = arcmax.optimum("linear", n=-0.0)
    assert math.copysign(1.0, best["n"]) == 1.0
    assert make_medium("linear", n=-0.0).n == 0.0
    assert math.copysign(1.0, make_medium("linear", n=-0.0).n) == 1.0


@pytest.mark.parametrize(
    ("value", "digits", "text"),
    [
        (0.0, 12, "0"),
        (1e7, 6, "1e+07"),
        (1000001.0, 6, "1000001"),  # not "1e+06", the limit it exceeds
        (90.0000000000001, 12, "90.0000000000001"),  # not "90"
        (0.1 + 0.2, 12, "0.30000000000000004"),
        (2.5, 6, "2.5"),
    ],
)
def test_shown_number_gives_the_value_back(value, digits, text):
    from arcmax.params import shown_number

    assert shown_number(value, digits) == text
    assert float(shown_number(value, digits)) == value
