"""The batched optimum against a per-point algorithm (strength 3: a second method).

:mod:`optimum_reference` keeps a scalar optimiser, one point at a time (a 0.5-degree bracket grid,
Brent per point, the near-vertical golden section and flat width).  The batched optimiser must
find the same angles and uncertainties, with the built-in bracket grid and with a caller's
sweep, over random points of every model, including the near-vertical cases (linear drag with
beta 20 to 40, p = 0.5 with beta 3).  Where the maximum is resolved (uncertainty < 1e-8
degrees) the angles agree to 1e-8 degrees: bit for bit when the points' values are, and
otherwise to the engine's own noise, for a batch rounds in other places than one point in
physical units, so Brent's path, and where in the noisy zero of the slope it stops, can
change.  That noise was measured as a polynomial fit's residual of L over 1e-4 rad around the
optimum: ~1 ulp at beta = 1, ~120 ulps rms for quadratic drag at beta = 800, where the
angles then differ by up to ~4e-9 degrees (the promise is 1e-5).  Near the vertical that noise
decides the golden section, so a batch (whose values may differ in the last bit from one
point's) may land elsewhere within the flat top: there the angles agree within the reported
uncertainty, and the uncertainties (the flat width on a grid with ratio 10^(1/8)) within a
factor of 3.
"""

from __future__ import annotations

import numpy as np
import pytest
from references.optimum_reference import reference_optimum

import arcmax


def _cases() -> list[tuple[str, float | None, np.ndarray]]:
    rng = np.random.default_rng(20261213)
    log_beta = lambda k: 10 ** rng.uniform(-3, 3, k)  # noqa: E731
    return [
        ("vacuum", None, np.array([0.0])),
        ("linear", None, np.concatenate([log_beta(4), rng.uniform(20, 40, 3), [25.0]])),
        ("quadratic", None, log_beta(5)),
        ("power", 0.5, np.concatenate([log_beta(3), [3.0], rng.uniform(2, 4, 2)])),
        ("power", float(rng.uniform(0.7, 4)), log_beta(4)),
    ]


CASES = _cases()


def _assert_same(model, p, n, got, ref_theta, ref_unc):
    theta, unc = got["theta_max_rad"], got["theta_max_uncertainty_deg"]
    for i in range(len(n)):
        where = f"{model} p={p} n={n[i]!r}"
        d = abs(np.degrees(theta[i] - ref_theta[i]))
        if ref_unc[i] < 1e-8:
            assert d < 1e-8, where
            assert unc[i] == pytest.approx(ref_unc[i], rel=0.05), where
        else:
            assert d <= max(unc[i], ref_unc[i]), where
            assert 1 / 3 < unc[i] / ref_unc[i] < 3, where


@pytest.mark.parametrize(("model", "p", "n"), CASES, ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_batched_equals_the_scalar_algorithm(model, p, n):
    v0 = np.linspace(0.5, 2.0, len(n))
    g = 9.81
    n_phys = n * g / v0 ** (p if p is not None else {"linear": 1, "quadratic": 2}.get(model, 0))
    ref = np.array(
        [reference_optimum(model, n=x, v0=v, g=g, p=p) for x, v in zip(n_phys, v0, strict=True)]
    )
    got = arcmax.optima(model, n=n_phys, v0=v0, g=g, p=p)
    assert got["beta"] == pytest.approx(n, rel=1e-13)
    _assert_same(model, p, n, got, ref[:, 0], ref[:, 1])
    # With a caller's sweep (the paper's grid, 1.8 to 81 degrees) bracketing: same answers.
    angles = np.radians(np.arange(1.8, 81.01, 0.9))
    values = np.array(
        [
            arcmax.sweep_arrays(model, angles, n=x, v0=v, g=g, p=p)["arc_length"]
            for x, v in zip(n_phys, v0, strict=True)
        ]
    )
    swept = arcmax.optima(model, n=n_phys, v0=v0, g=g, p=p, theta_rad=angles, values=values)
    _assert_same(model, p, n, swept, ref[:, 0], ref[:, 1])
    # The flight at the optimum is the sweep's flight at that angle.
    for i in (0, len(n) - 1):
        at = arcmax.sweep_arrays(model, [got["theta_max_rad"][i]], n=n_phys[i], v0=v0[i], g=g, p=p)
        for key in ("flight_time", "range", "max_height", "impact_speed", "impact_angle_deg"):
            assert got[key][i] == pytest.approx(at[key][0], rel=1e-13, abs=1e-300)
        assert got["arc_length_max"][i] == pytest.approx(at["arc_length"][0], rel=1e-13)


def test_a_full_sweep_brackets_like_the_grid():
    """A sweep up to 90 degrees on the pipeline's default grid, near-vertical points included."""
    n = np.array([0.3, 2.0, 22.0, 30.0, 1000.0])
    angles = np.radians(np.arange(0.5, 90.01, 0.5))
    values = np.array([arcmax.sweep_arrays("linear", angles, n=x)["arc_length"] for x in n])
    plain = arcmax.optima("linear", n=n, v0=1.0)
    swept = arcmax.optima("linear", n=n, v0=1.0, theta_rad=angles, values=values)
    ref = np.array([reference_optimum("linear", n=x) for x in n])
    _assert_same("linear", None, n, plain, ref[:, 0], ref[:, 1])
    _assert_same("linear", None, n, swept, ref[:, 0], ref[:, 1])


def test_a_sweep_that_misplaces_the_maximum_is_bracketed_again():
    """Values that put the maximum in the wrong place cost time, never accuracy."""
    n = np.array([0.5, 1.0, 5.0])
    angles = np.radians(np.arange(5.0, 86.0, 5.0))
    wrong = np.zeros((3, angles.size))
    wrong[:, 1] = 1.0  # claims the maximum at 10 degrees
    got = arcmax.optima("quadratic", n=n, v0=1.0, theta_rad=angles, values=wrong)
    ref = np.array([reference_optimum("quadratic", n=x) for x in n])
    _assert_same("quadratic", None, n, got, ref[:, 0], ref[:, 1])


def test_range_objective_with_a_sweep_bracket():
    n = np.array([0.01, 1.0, 100.0, 1000.0])
    angles = np.radians(np.arange(0.5, 90.01, 0.5))
    values = np.array([arcmax.sweep_arrays("quadratic", angles, n=x)["range"] for x in n])
    plain = arcmax.optima("quadratic", n=n, v0=1.0, objective="range")
    swept = arcmax.optima(
        "quadratic", n=n, v0=1.0, objective="range", theta_rad=angles, values=values
    )
    assert swept["theta_max_deg"] == pytest.approx(plain["theta_max_deg"], abs=1e-9)
    assert (plain["theta_max_uncertainty_deg"] < 1e-8).all()
    assert (plain["range"] >= values.max(axis=1)).all()


def test_optimum_is_the_batched_optimum_of_one_point():
    for model, p, n in CASES:
        batch = arcmax.optima(model, n=n[-2:], v0=1.0, p=p)
        one = arcmax.optimum(model, n=float(n[-1]), p=p)
        assert one["theta_max_deg"] == pytest.approx(
            batch["theta_max_deg"][-1], abs=max(1e-8, one["theta_max_uncertainty_deg"])
        )
        assert set(one) == set(batch)


def _both_brackets(objective, size, grid):
    """The whole grid's table and the two-pass one, asserting the same argmax ``k`` of every
    point; returns both tables, ``k`` and the columns of the five values round it."""
    from arcmax.core import optimize

    index = np.arange(size)
    full = optimize._table(objective, index, grid)
    two = optimize._bracket_table(objective, index, grid)
    k = np.argmax(full, axis=1)
    assert (np.argmax(two, axis=1) == k).all()
    near = np.clip(k[:, None] + np.arange(-2, 3), 0, grid.size - 1)
    return full, two, k, near


@pytest.mark.parametrize("kind", ["arc_length", "range"])
def test_the_two_pass_bracket_finds_the_whole_grids_argmax(kind):
    """The built-in grid is searched on 44 or 45 values a point (every 8th angle, then a
    window round the best): its argmax, and the five values round it, must be the whole
    grid's."""
    from arcmax.core import optimize
    from arcmax.engine import dimensionless_flights

    rng = np.random.default_rng(7)
    beta = np.concatenate([10 ** rng.uniform(-3, 6, 300), [1e-3, 1.0, 25.0, 1e3, 1e6]])
    p = np.concatenate([rng.uniform(0.25, 4.0, 300), [0.25, 1.0, 4.0, 0.5, 2.0]])

    def objective(index, theta):
        return getattr(dimensionless_flights("power", p[index], beta[index], theta), kind)

    grid = optimize.OBJECTIVES[kind].grid
    _, two, k, near = _both_brackets(objective, beta.size, grid)
    assert np.isfinite(np.take_along_axis(two, near, axis=1)).all()
    assert (np.isfinite(two).sum(axis=1) == optimize._WINDOW).all()
    # The maxima lie in the grid's dense ends (the vertical; the range's low angles) as well
    # as inside it.
    ends = (k < 13) if kind == "range" else (k == grid.size - 1)
    assert ends.any() and (k > 20).any()


@pytest.mark.parametrize("kind", ["arc_length", "range"])
def test_the_two_pass_bracket_on_every_cell_of_the_grid(kind):
    """Unimodal stand-ins whose maximum visits every cell of the grid, and every place
    inside each, falling steeply on one side or the other (so that the grid's argmax can lie
    next to a neighbour of the best coarse angle): the window must hold the argmax and the
    two values on each side of it every time."""
    from arcmax.core import optimize

    grid = optimize.OBJECTIVES[kind].grid
    cells = np.linspace(0.0, 1.0, 41)[:-1]
    top = (grid[:-1, None] + np.diff(grid)[:, None] * cells).ravel()  # every cell, 40 places
    top = np.concatenate([top, top])
    steep = np.repeat([1e3, 1e-3], top.size // 2)  # the right side's slope over the left's

    def objective(index, theta):
        d = theta - top[index]
        return -np.where(d > 0, steep[index] * d, -d)

    full, two, _, near = _both_brackets(objective, top.size, grid)
    assert (np.take_along_axis(two, near, axis=1) == np.take_along_axis(full, near, axis=1)).all()


def test_a_maximum_flatter_than_its_curvature_resolves_has_a_bounded_uncertainty():
    """p = 0.25 by beta = 1.45, theta* 7e-4 degrees below the vertical: single-point optima
    whose second difference came out not negative (noise) were reported with an unbounded
    uncertainty (found by a new user).  It is now the flat width, as for a maximum of the
    near-vertical branch, and each angle lies within it of the same point in a batch."""
    betas = [1.4500000000000002, 1.450000001, 1.4501, 1.44933, 1.44987, 1.45067, 1.45094]
    batch = arcmax.optima("power", n=betas, v0=1.0, p=0.25)
    for i, beta in enumerate(betas):
        one = arcmax.optimum("power", n=beta, p=0.25)
        u = float(one["theta_max_uncertainty_deg"])
        assert 1e-7 <= u < 1e-3, (beta, u)
        apart = abs(float(one["theta_max_deg"]) - batch["theta_max_deg"][i])
        assert apart <= max(u, batch["theta_max_uncertainty_deg"][i]), (beta, apart, u)
