"""Pairs with different exponents ``p`` in one engine call (``model="power"``).

The hodograph march, its terminal tail and the vertical throw carry ``p`` per element, so a
call over mixed exponents does per element the arithmetic of a call per exponent; only the
panel rules' matrix products may round by other blocks of the batch (a few ulps).  ``p = 1``
and ``p = 2`` keep their closed forms, grouped, within the same call.
"""

import numpy as np
import pytest

import arcmax
from arcmax.engine import dimensionless_flights

FIELDS = ("arc_length", "flight_time", "range", "max_height", "impact_speed", "impact_angle")
ULPS = 8 * np.finfo(float).eps
EXPONENTS = np.array([0.25, 0.4, 1.0, 1.3, 2.0, 2.7, 4.0])
BETAS = np.array([0.0, 1e-9, 1e-3, 0.3, 5.0, 300.0, 1e6])
ANGLES_DEG = np.array([1e-6, 0.5, 7.0, 45.0, 80.0, 89.999, 90.0])


def _pairs():
    p, beta, theta = (
        g.ravel() for g in np.meshgrid(EXPONENTS, BETAS, np.radians(ANGLES_DEG), indexing="ij")
    )
    order = np.random.default_rng(7).permutation(p.size)  # neighbours differ in p and beta
    return p[order], beta[order], np.minimum(theta[order], np.pi / 2)


def test_mixed_exponents_match_a_call_per_exponent():
    p, beta, theta = _pairs()
    got = dimensionless_flights("power", p, beta, theta)
    for q in EXPONENTS:
        sel = p == q
        one = dimensionless_flights("power", float(q), beta[sel], theta[sel])
        for name in FIELDS:
            np.testing.assert_allclose(
                getattr(got, name)[sel], getattr(one, name), rtol=ULPS, atol=0, err_msg=name
            )
        assert np.isfinite(one.arc_length).all()


def test_mixed_exponents_are_deterministic():
    p, beta, theta = _pairs()
    first = dimensionless_flights("power", p, beta, theta)
    again = dimensionless_flights("power", p.copy(), beta.copy(), theta.copy())
    for name in FIELDS:
        assert np.array_equal(getattr(first, name), getattr(again, name)), name


def test_a_scalar_and_a_constant_array_exponent_agree():
    _, beta, theta = _pairs()
    for q in (0.25, 1.0, 2.0, 3.1):
        scalar = dimensionless_flights("power", q, beta, theta)
        array = dimensionless_flights("power", np.full(beta.shape, q), beta, theta)
        for name in FIELDS:
            assert np.array_equal(getattr(scalar, name), getattr(array, name)), (q, name)


def _assert_same_optima(got, want):
    theta, unc = got["theta_max_deg"], got["theta_max_uncertainty_deg"]
    ref_theta, ref_unc = want["theta_max_deg"], want["theta_max_uncertainty_deg"]
    for i in range(theta.size):
        where = f"point {i}: p={got['p'][i]} beta={got['beta'][i]}"
        if ref_unc[i] < 1e-8:
            assert abs(theta[i] - ref_theta[i]) < 1e-9, where
            assert unc[i] == pytest.approx(ref_unc[i], rel=1e-6), where
        else:  # a flat top near the vertical: the golden section may stop elsewhere on it
            assert abs(theta[i] - ref_theta[i]) <= max(unc[i], ref_unc[i]), where
            assert 1 / 3 < unc[i] / ref_unc[i] < 3, where


@pytest.mark.parametrize("objective", ["arc_length", "range"])
@pytest.mark.parametrize("swept", [False, True])
def test_optima_over_mixed_exponents_match_a_call_per_exponent(objective, swept):
    rng = np.random.default_rng(11)
    p = np.concatenate([[0.25, 1.0, 2.0, 4.0, 0.5, 1.0, 2.0], rng.uniform(0.25, 4.0, 9)])
    n = np.concatenate([[3.0, 30.0, 1e6, 1e-3, 3.0, 0.2, 5.0], 10 ** rng.uniform(-3, 3, 9)])
    v0 = rng.uniform(0.5, 2.0, p.size)
    angles = np.radians(np.arange(0.5, 90.01, 0.5))
    kwargs = {}
    if swept:
        values = np.array(
            [
                arcmax.sweep_arrays("power", angles, n=n[i], v0=v0[i], g=9.81, p=p[i])[objective]
                for i in range(p.size)
            ]
        )
        kwargs = {"theta_rad": angles, "values": values}
    got = arcmax.optima("power", n=n, v0=v0, g=9.81, p=p, objective=objective, **kwargs)
    assert got["p"].tolist() == p.tolist()
    for q in np.unique(p):
        sel = p == q
        part = {key: value[sel] for key, value in kwargs.items() if key == "values"}
        if swept:
            part["theta_rad"] = angles
        one = arcmax.optima(
            "power", n=n[sel], v0=v0[sel], g=9.81, p=float(q), objective=objective, **part
        )
        _assert_same_optima({k: v[sel] for k, v in got.items()}, one)
        for key in ("beta", "arc_length_max", "range", "flight_time"):
            np.testing.assert_allclose(got[key][sel], one[key], rtol=1e-12, err_msg=key)


def test_optima_over_mixed_exponents_are_deterministic():
    p = np.array([0.3, 1.0, 2.0, 3.5, 0.3])
    n = np.array([1.0, 25.0, 1.0, 100.0, 3.0])
    first = arcmax.optima("power", n=n, v0=1.0, p=p)
    again = arcmax.optima("power", n=n.copy(), v0=1.0, p=p.copy())
    for key, value in first.items():
        assert np.array_equal(value, again[key]), key


def test_optima_name_the_point_with_a_bad_exponent():
    with pytest.raises(ValueError, match=r"point 1 \(n=1.0, v0=1.0, g=1.0, p=5.0\): p must lie"):
        arcmax.optima("power", n=1.0, v0=1.0, p=[1.0, 5.0])
    with pytest.raises(ValueError, match=r"point 0 .*p=2.0\): .*model 'linear'"):
        arcmax.optima("linear", n=1.0, v0=1.0, p=[2.0])


def test_a_shard_of_mixed_exponents_optimises_all_points_in_one_call(monkeypatch):
    """compute_shard: sweep blocks of bounded memory, then one optimiser call per objective."""
    import arcmax.api
    import arcmax.data.compute as datasets
    from arcmax.study import angle_grid_deg, make_point

    points = [
        make_point("power", n, 1.0, p)
        for n, p in [(0.01, 0.25), (0.5, 1.0), (2.0, 2.0), (30.0, 0.7), (300.0, 3.9)]
    ]
    angles = angle_grid_deg(0.5, 90.0, 0.5)
    whole_sweep, whole = datasets.compute_shard("power", "0000", points, 9.81, angles)
    calls = []
    optima = arcmax.api.optima

    def counted(*args, **kwargs):
        calls.append(kwargs["objective"])
        return optima(*args, **kwargs)

    monkeypatch.setattr(arcmax.api, "optima", counted)
    monkeypatch.setattr(datasets, "PAIRS_PER_CALL", 2 * len(angles))  # blocks of 2 points
    done = []
    sweep, best = datasets.compute_shard(
        "power", "0000", points, 9.81, angles, lambda i, n: done.append((i, n))
    )
    assert sorted(calls) == ["arc_length", "range"]
    assert done == [(2, 5), (4, 5), (5, 5)]
    # Other batches round the last bits otherwise (see arcmax.engine.dimensionless_flights).
    for name in ("arc_length", "range", "flight_time"):
        np.testing.assert_allclose(sweep.column(name), whole_sweep.column(name), rtol=ULPS)
    unc = np.maximum(best.column("theta_max_uncertainty_deg"), 1e-9)
    d = np.abs(np.subtract(best.column("theta_max_deg"), whole.column("theta_max_deg")))
    assert (d <= unc).all()
    d = np.abs(
        np.subtract(best.column("range_theta_max_deg"), whole.column("range_theta_max_deg"))
    )
    assert (d < 1e-9).all()
    for name in ("arc_length_max", "range_max"):
        np.testing.assert_allclose(best.column(name), whole.column(name), rtol=1e-13)
