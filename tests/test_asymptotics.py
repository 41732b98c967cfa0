"""Strong drag: the near-vertical law against the engine, and the fitted limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from arcmax.science import asymptotics as asy
from arcmax.science.engine_map import theta_max


@pytest.mark.parametrize(
    "p, beta, rel",
    # For p < 1 the drag factor |v|^(p-1) is singular at the apex, which adds terms of order
    # (delta U)^p to the expansion that the 4-term fit does not model: a looser check there.
    [
        (1.0, 10.0, 2e-3),
        (2.0, 100.0, 2e-3),
        (1.5, 100.0, 2e-3),
        (4.0, 1000.0, 2e-3),
        (0.75, 5.0, 1e-2),
    ],
)
def test_apex_speed_closed_form(p, beta, rel):
    # The fitted coefficient of delta^2 ln(1/delta) is the apex speed (1 + beta)^(-2/p).
    nv = asy.near_vertical(p, beta)
    assert nv["u2_fit"] == pytest.approx(asy.apex_speed_squared(p, beta), rel=rel)


def test_vacuum_limit_of_the_expansion():
    # Vacuum: L(90 - delta) = 1 + delta^2 (ln(2/delta) - 1/2) + ..., so C = ln 2 - 1/2.
    nv = asy.near_vertical(1.0, 1e-9)
    assert nv["C"] == pytest.approx(math.log(2.0) - 0.5, abs=1e-5)
    assert math.isnan(nv["delta_star_deg"])  # C > 0: 90 deg is a minimum


@pytest.mark.parametrize(
    "p, beta, rel",
    [
        (1.0, 20.0, 2e-3),
        (1.5, 1000.0, 2e-3),
        (1.0, 15.0, 2e-3),
        # p < 1: the law misses terms of order (delta U)^p (NEAR_VERTICAL_MAX_RAD's note),
        # which shrink with delta*.
        (0.5, 2.8, 6e-2),
        (0.75, 6.0, 2e-2),
    ],
)
def test_near_vertical_law_matches_engine(p, beta, rel):
    nv = asy.near_vertical(p, beta)
    theta, unc, ok = theta_max(p, beta)
    assert ok and unc < 1e-3 * (90.0 - theta)  # resolved by the engine
    assert nv["delta_star_deg"] == pytest.approx(90.0 - theta, rel=rel)


def test_linear_rate_is_exponential():
    betas = np.geomspace(10.0, 1000.0, 9)  # the asymptotic regime
    d = asy.law_data(1.0, betas)
    law = asy.strong_drag_law(1.0, d["beta"], d["theta_deg"], d["E"])
    assert abs(law["gamma"] - 1.0) < max(3 * law["gamma_err"], 0.02)
    assert law["a"] > 0


def test_limit_below_vertical_predicts_engine():
    # p = 4: fit theta_inf - A beta^-gamma on beta <= 300, predict the engine at 1000.
    betas = np.logspace(1, math.log10(300), 9)
    d = asy.law_data(4.0, betas)
    law = asy.strong_drag_law(4.0, d["beta"], d["theta_deg"])
    assert law["theta_inf_deg"] < 80.0
    predicted = law["theta_inf_deg"] - law["A"] * 1000.0 ** (-law["gamma"])
    exact = theta_max(4.0, 1000.0)[0]
    assert abs(predicted - exact) < 0.05


def test_strong_drag_figure_draws_each_regime_with_its_law(monkeypatch):
    # Findings' asymptotics.png: p < 2 as 90 - theta* on log axes with the near-vertical law,
    # p >= 2 as theta* itself with the fitted law (and, for p > 2, its limit dashed: that of
    # the fit with the theory's exponent).
    import matplotlib.pyplot as plt

    from arcmax.science import findings_strong as findings

    saved = []
    monkeypatch.setattr(findings, "_save_png", lambda fig, path: saved.append(fig))
    beta = np.geomspace(10.0, 1e6, 5)
    data, laws = {}, []
    for p in findings.ASYMPTOTIC_P:
        theta = 90.0 - 10.0 / beta ** (0.1 * p)
        data[p] = {
            "beta": beta,
            "theta_deg": theta,
            "uncertainty_deg": np.full(beta.size, 1e-9),
            "nv_delta_deg": np.where(beta > 100, 90.0 - theta, np.nan),
        }
        if p < 2:
            laws.append({"p": p})
        elif p == 2:
            laws.append({"p": p, "k": 0.25, "b": -0.6})
        else:
            laws.append(
                {
                    "p": p,
                    "theta_inf_deg": 60.0 + p,
                    "A": 9.0,
                    "gamma": 1 - 2 / p,
                    "theta_inf_fixed_deg": 60.5 + p,
                }
            )
    findings._asymptotics_figure(data, laws, None, plt)
    (fig,) = saved
    low, high = fig.axes
    assert [t.get_text() for t in low.get_legend().get_texts()] == [
        f"p = {p:g}" for p in findings.ASYMPTOTIC_P if p < 2
    ]
    assert [t.get_text() for t in high.get_legend().get_texts()] == ["p = 2", "p = 3", "p = 4"]
    assert low.get_yscale() == "log" and high.get_yscale() == "linear"
    curves = [line for line in high.get_lines() if line.get_linestyle() == "-"]
    assert len(curves) == 3
    for line, law in zip(curves, laws[-3:], strict=True):
        x, y = line.get_xdata(), line.get_ydata()
        assert x[0] == pytest.approx(10.0) and x[-1] == pytest.approx(1e6)
        if "k" in law:
            expected = 90.0 - np.degrees(np.exp(law["b"]) * x ** -law["k"])
        else:
            expected = law["theta_inf_deg"] - law["A"] * x ** -law["gamma"]
        np.testing.assert_allclose(y, expected, rtol=1e-12)
    limits = sorted(
        line.get_ydata()[0] for line in high.get_lines() if line.get_linestyle() == "--"
    )
    assert limits == [63.5, 64.5]  # the limit: the fit with the theory's exponent


@pytest.mark.parametrize(
    "f, x, truth, start",
    [
        (asy._stretched, np.geomspace(2.0, 12.0, 20), (0.45, 0.19, 2.92), (0.3, 0.0, 3.0)),
        (asy._to_limit, np.geomspace(10.0, 1e6, 21), (70.45, 9.36, 0.377), (75.0, 30.0, 1 / 3)),
    ],
)
def test_least_squares_recovers_exact_parameters(f, x, truth, start):
    # Noise-free data: the fit returns the parameters that made it, to rounding.
    q, cov = asy._curve_fit(f, x, f(x, *truth), start)
    np.testing.assert_allclose(q, truth, rtol=1e-10)
    assert np.all(np.abs(np.diag(cov)) < 1e-20)


@pytest.mark.parametrize("p", [0.5, 1.5, 4.0])
def test_least_squares_matches_scipy_curve_fit(p):
    # The fit that replaced scipy.optimize.curve_fit in the Findings: on the Findings' own
    # data it reaches a sum of squares no larger, parameters within 1e-4 of their standard
    # errors, and the same covariance.
    from scipy.optimize import curve_fit

    from arcmax.science import findings_strong as findings

    if p < 2:
        d = asy.law_data(p, findings._BETAS_FAST if p < 1 else findings._BETAS_MID)
        sel = np.isfinite(d["E"]) & (d["E"] < math.log(asy.NEAR_VERTICAL_MAX_RAD))
        x, y, f = d["beta"][sel], d["E"][sel], asy._stretched
        g0 = 2 / p - 1
        a0 = (y[0] - y[-1]) / (x[-1] ** g0 - x[0] ** g0)
        start = [a0, y[0] + a0 * x[0] ** g0, g0]
    else:
        d = asy.law_data(p, findings._BETAS_SLOW)
        x, y, f = d["beta"], d["theta_deg"], asy._to_limit
        start = [y[-1] + 5.0, 30.0, 1 - 2 / p]
    ours, our_cov = asy._curve_fit(f, x, y, start)
    theirs, their_cov = curve_fit(f, x, y, p0=start, maxfev=20000)
    assert np.sum((f(x, *ours) - y) ** 2) <= np.sum((f(x, *theirs) - y) ** 2) * (1 + 1e-12)
    assert np.all(np.abs(ours - theirs) <= 1e-4 * np.sqrt(np.diag(their_cov)))
    np.testing.assert_allclose(our_cov, their_cov, rtol=1e-4)


def test_least_squares_refuses_to_stop_short():
    x = np.geomspace(10.0, 1e6, 21)
    with pytest.raises(RuntimeError, match="no convergence in 2 steps"):
        asy._curve_fit(
            asy._to_limit, x, asy._to_limit(x, 70.0, 9.0, 0.4), (90.0, 1.0, 1.0), max_steps=2
        )


@pytest.mark.parametrize(("p", "bracket"), [(3.0, (70.3, 70.6)), (4.0, (65.7, 65.8))])
def test_limit_below_vertical_against_an_independent_reference(p, bracket):
    """The limit theta_inf(p > 2) of the Findings (fitted on the engine's betas 10 to 1e6)
    covers the limit of an independent solver's optima at beta = 1e10, 1e12, 1e14
    (Aitken).  The fit with gamma free had put p = 3 at 70.450 +- 0.040, 0.042 below it."""
    from references.variational_reference import aitken, theta_max_deg

    from arcmax.science import findings_strong as findings

    d = asy.law_data(p, findings._BETAS_SLOW)
    law = asy.strong_drag_law(p, d["beta"], d["theta_deg"])
    reference = aitken(np.array([theta_max_deg(p, b, *bracket) for b in (1e10, 1e12, 1e14)]))
    limit, err = law["theta_inf_fixed_deg"], law["theta_inf_fixed_deg_err"]
    assert abs(limit - reference) <= err, (limit, err, reference)
    assert err < 0.05  # and says something: 0.034 deg at p = 3, 0.0085 at p = 4
    # Within the fitted betas the reference agrees with the engine (1e-8 deg).
    assert abs(theta_max_deg(p, 1e6, *bracket) - d["theta_deg"][-1]) < 1e-7
