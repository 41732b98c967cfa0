"""The optimiser's shortcuts change its cost, never its answer.

Two shortcuts of :func:`arcmax.core.optimize.maximise`: the end angles are evaluated only for
points whose sweep maximum is at the sweep's edge, and a bracket around the stationary point
of the grid values' quartic interpolant is tried before the grid bracket.  With both turned
off (every end evaluated, no quartic guess) the angles must agree to far inside the promise
and the uncertainties to a few percent.
"""

import numpy as np
import pytest

import arcmax
import arcmax.core.optimize as opt


def _cases():
    rng = np.random.default_rng(5)
    p = np.concatenate([[0.25, 1.0, 2.0, 4.0, 0.6], rng.uniform(0.25, 4.0, 7)])
    n = np.concatenate([[0.01, 3.0, 1e3, 1e-3, 1e5], 10 ** rng.uniform(-3, 3, 7)])
    return p, n


@pytest.mark.parametrize("objective", ["arc_length", "range"])
def test_shortcuts_do_not_move_the_optimum(objective, monkeypatch):
    p, n = _cases()
    angles = np.radians(np.arange(0.5, 90.01, 0.5))
    values = np.array(
        [arcmax.sweep_arrays("power", angles, n=n[i], p=p[i])[objective] for i in range(p.size)]
    )
    kwargs = {"n": n, "v0": 1.0, "p": p, "objective": objective}
    fast = arcmax.optima("power", theta_rad=angles, values=values, **kwargs)
    calls = []
    estimate = opt._vertex_estimate

    def counted(grid, table, k):
        est, delta = estimate(grid, table, k)
        calls.append(np.isfinite(est).sum())
        return np.full(k.size, np.nan), delta

    monkeypatch.setattr(opt, "_vertex_estimate", counted)
    slow = arcmax.optima("power", **kwargs)  # the built-in grid: all ends, no shortcut
    assert sum(calls) > 0  # the quartic guess would have applied
    unc = np.maximum(fast["theta_max_uncertainty_deg"], slow["theta_max_uncertainty_deg"])
    d = np.abs(fast["theta_max_deg"] - slow["theta_max_deg"])
    resolved = unc < 1e-8
    assert (d[resolved] < 1e-9).all()
    assert (d[~resolved] <= unc[~resolved]).all()
    np.testing.assert_allclose(
        fast["theta_max_uncertainty_deg"][resolved],
        slow["theta_max_uncertainty_deg"][resolved],
        rtol=0.05,
    )


def test_a_sweep_maximum_at_its_edge_still_reaches_the_ends():
    # Strong linear drag: the range's maximum lies below 0.5 degrees, the sweep's first angle,
    # and the arc length's within 1e-3 degrees of the vertical, beyond the sweep's last.
    angles = np.radians(np.arange(0.5, 89.51, 0.5))
    for objective, n in (("range", 1e4), ("arc_length", 1e3)):
        values = arcmax.sweep_arrays("linear", angles, n=n)[objective][None, :]
        swept = arcmax.optima(
            "linear", n=n, v0=1.0, objective=objective, theta_rad=angles, values=values
        )
        plain = arcmax.optima("linear", n=n, v0=1.0, objective=objective)
        assert swept["theta_max_deg"][0] == pytest.approx(
            plain["theta_max_deg"][0], abs=max(1e-9, plain["theta_max_uncertainty_deg"][0])
        )
        if objective == "range":
            assert swept["theta_max_deg"][0] < 0.5
        else:
            assert swept["theta_max_deg"][0] > 89.5
