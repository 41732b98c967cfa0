"""approx_theta_max against fresh engine optima at random off-grid points."""

from __future__ import annotations

import json

import numpy as np
import pytest

import arcmax
from arcmax.science import approx
from arcmax.science.engine_map import theta_max

META = json.loads(approx.COEFFICIENTS_FILE.read_text())


def _random_points(k, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(0.25, 4.0, k), 10.0 ** rng.uniform(-3, 3, k)


def test_recorded_fit_is_a_map():
    assert META["p_values"] >= 40 and META["beta_values"] >= 100
    assert META["heldout_points"] > 1000


def test_heldout_error_bound_holds_on_fresh_points():
    # Independent check of the recorded held-out error: engine optima at points that are on
    # no grid (random, seeded).
    p, beta = _random_points(8, seed=9)
    exact = np.array([theta_max(float(a), float(b))[0] for a, b in zip(p, beta, strict=True)])
    err = np.abs(arcmax.approx_theta_max(p, beta) - exact)
    assert err.max() <= min(META["max_error_heldout_deg"], 0.1)  # the target


def test_target_accuracy_recorded():
    assert META["max_error_heldout_deg"] <= 0.1
    assert META["max_error_map_deg"] <= 0.1


def test_steep_corner_against_engine():
    # Where theta* climbs to 90 fastest (small p, beta ~ 1-2), off the fitted grid.
    p = np.array([0.27, 0.31, 0.36, 0.45])
    beta = np.array([1.3, 1.5, 1.7, 2.1])
    exact = np.array([theta_max(float(a), float(b))[0] for a, b in zip(p, beta, strict=True)])
    assert np.abs(arcmax.approx_theta_max(p, beta) - exact).max() <= 0.1


@pytest.mark.parametrize(
    ("where", "ps", "log_betas"),
    [
        # The climb of small p at its knee, within hundredths of the vertical.
        ("small-p knee", [0.25, 0.26, 0.27, 0.28, 0.3], np.linspace(0.0, 0.25, 26)),
        # Just below the split at p = 1.5, which the low piece had extrapolated to.
        ("below the split", [1.46, 1.48, 1.49, 1.495, 1.4999], np.linspace(2.0, 3.0, 26)),
        # The weak-drag edge, between the map's betas 1e-3 and 1.12e-3.
        ("weak-drag edge", [0.29, 0.41, 0.52, 0.63, 0.7, 1.2, 1.4999], np.linspace(-3, -2.9, 21)),
    ],
)
def test_bound_holds_where_the_formula_was_off(where, ps, log_betas):
    """An independent review found the shipped formula 0.39-0.46 deg off in the first two
    places and 0.13-0.26 deg in the third, between the fitted map's points; every engine
    optimum of a dense scan there must be within the 0.1 deg target."""
    from arcmax.science.engine_map import optima_pairs

    p, lb = (a.ravel() for a in np.meshgrid(ps, log_betas, indexing="ij"))
    exact = optima_pairs(p, 10.0**lb)["theta_max_deg"]
    err = np.abs(arcmax.approx_theta_max(p, 10.0**lb) - exact)
    k = int(np.argmax(err))
    assert err[k] <= 0.1, (where, p[k], 10 ** lb[k], err[k])


def test_scalar_and_vacuum_limit():
    # At beta = 1e-3 the optimum is within 0.02 deg of the vacuum value for every p.
    value = arcmax.approx_theta_max(1.0, 1e-3)
    assert isinstance(value, float)
    assert abs(value - 56.4658) < 0.1


@pytest.mark.parametrize(
    "p, beta, match",
    [(0.1, 1.0, "p must"), (1.0, 1e4, "beta must"), ("1", 1.0, "p must"), (1.0, np.nan, "beta")],
)
def test_bad_input(p, beta, match):
    with pytest.raises(ValueError, match=match):
        arcmax.approx_theta_max(p, beta)


def test_findings_degrade_without_map_or_range(tmp_path):
    # The Findings section says what it cannot compute, and why.
    import pandas as pd

    from arcmax.science import findings

    assert "no maxima table" in findings.approx_section(tmp_path, None)
    paper_like = pd.DataFrame(
        {
            "model": ["vacuum", "linear"],
            "p": [0.0, 1.0],
            "beta": [0.0, 1.0],
            "theta_max_deg": [56.4658, 60.2995],
        }
    )
    text = findings.approx_section(tmp_path, paper_like)
    assert "not a map" in text and "1 point:" in text
    assert "no `range_theta_max_deg`" in findings.range_section(tmp_path, paper_like)
    err = pd.read_csv(tmp_path / "approx_errors.csv")["error_deg"]
    assert err.max() <= META["max_error_heldout_deg"]
    # Two launch speeds share each (p, beta): the rows say which point they are.
    two_speeds = pd.DataFrame(
        {
            "model": ["linear", "linear"],
            "n": [1.0, 0.05],
            "v0": [1.0, 20.0],
            "p": [1.0, 1.0],
            "beta": [1.0, 1.0],
            "theta_max_deg": [60.2995, 60.2995],
        }
    )
    assert "2 points:" in findings.approx_section(tmp_path, two_speeds)
    rows = pd.read_csv(tmp_path / "approx_errors.csv")
    assert list(rows.columns[:5]) == ["model", "n", "v0", "p", "beta"]
    assert rows[["n", "v0"]].values.tolist() == [[1.0, 1.0], [0.05, 20.0]]
    rst = findings.markdown_to_rst("### T\n\n| a | b |\n|---:|---:|\n| 1 | 2 |\n\n![x](f.png)")
    assert ".. list-table::" in rst and ".. image:: f.png" in rst


def test_findings_range_table(tmp_path):
    import pandas as pd

    from arcmax.science import findings

    maxima = pd.DataFrame(
        {
            "model": ["linear", "linear"],
            "p": [1.0, 1.0],
            "beta": [0.1, 10.0],
            "theta_max_deg": [56.3, 89.4],
            "range_theta_max_deg": [44.0, 30.0],
        }
    )
    text = findings.range_section(tmp_path, maxima)
    assert "θ*_range" in text and "| linear | 1 | 10 | 89.4000 | 30.0000 |" in text
    assert len(pd.read_csv(tmp_path / "range.csv")) == 2


def test_refit_writes_only_where_it_is_told(tmp_path, capsys):
    # `python -m arcmax.science.approx MAP` once overwrote the shipped coefficients with a
    # fit on that one map; the output file is now required.
    shipped = approx.COEFFICIENTS_FILE.read_bytes()
    with pytest.raises(SystemExit) as stop:
        approx.main([str(tmp_path / "map.parquet")])
    assert stop.value.code == 2
    assert "-o/--out" in capsys.readouterr().err
    assert approx.COEFFICIENTS_FILE.read_bytes() == shipped
