"""The weak-drag law: perturbative c1(p) against the engine's exact theta* and arc length."""

from __future__ import annotations

import math

import numpy as np
import pytest

import arcmax
from arcmax.science import weak_drag as wd
from arcmax.science.engine_map import model_args


def test_theta0_is_the_vacuum_optimum():
    assert wd.THETA0_DEG == pytest.approx(arcmax.optimum("vacuum")["theta_max_deg"], abs=1e-9)
    assert round(wd.THETA0_DEG, 4) == 56.4658  # the paper's value


@pytest.mark.parametrize("p", [0.25, 1.0, 2.0, 4.0])
def test_quadrature_is_converged(p):
    assert wd.c1(p) == pytest.approx(wd.c1(p, nodes=128), rel=1e-12)


@pytest.mark.parametrize("p", [0.3, 1.0, 2.0, 3.7])
@pytest.mark.parametrize("theta_deg", [20.0, 56.0, 80.0])
def test_first_order_arc_length_matches_engine(p, theta_deg):
    # (L(beta) - L(0)) / beta at beta = h / 2^k, Richardson-extrapolated, is L1(theta).
    theta = math.radians(theta_deg)
    args = model_args(p)
    betas = 1e-3 / 2.0 ** np.arange(4)
    l0 = arcmax.sweep_arrays("vacuum", [theta])["arc_length"][0]
    quotients = [
        (arcmax.sweep_arrays(theta_rad=[theta], n=b, **args)["arc_length"][0] - l0) / b
        for b in betas
    ]
    l1, _ = wd.first_order_arc_length(p, theta)
    assert wd._richardson(np.array(quotients))[-1] == pytest.approx(l1, rel=1e-7)


def test_linear_first_order_closed_form():
    # p = 1: L1 = -2 s (c^2 artanh s + s/3); its slope by a central difference.
    def l1(t):
        s, c = math.sin(t), math.cos(t)
        return -2 * s * (c * c * math.atanh(s) + s / 3)

    h = 1e-5
    t0 = wd.THETA0_RAD
    slope = (l1(t0 - 2 * h) - 8 * l1(t0 - h) + 8 * l1(t0 + h) - l1(t0 + 2 * h)) / (12 * h)
    assert wd.c1(1.0) == pytest.approx(math.degrees(0.5 * math.sin(t0) * slope), rel=1e-9)


@pytest.mark.parametrize("p", [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0])
def test_c1_matches_richardson_of_engine_theta(p):
    res = arcmax.weak_drag(p, second_order=True)
    assert res["c1_fd_deg"] == pytest.approx(res["c1_deg"], rel=1e-6)
    assert res["c1_fd_error_deg"] < 1e-6 * abs(res["c1_deg"])


@pytest.mark.parametrize("p", [0.5, 2.0])
def test_second_order_law_predicts_engine(p):
    # theta0 + c1 b + c2 b^2 must predict the engine at a beta outside the Richardson ladder
    # to O(b^3), and c2 from a different ladder must agree within the stated error.
    res = arcmax.weak_drag(p, second_order=True)
    b = 0.003
    exact = wd.engine_theta_max_deg(p, np.array([b]))[0]
    law = wd.THETA0_DEG + res["c1_deg"] * b + res["c2_deg"] * b * b
    assert abs(exact - law) < 50 * b**3
    other = wd.engine_coefficients(p, beta_start=0.16, levels=6)
    assert other["c2_deg"] == pytest.approx(res["c2_deg"], abs=10 * max(res["c2_error_deg"], 1e-6))


def test_critical_exponent():
    roots = wd.critical_exponents()
    assert len(roots) == 1
    pc = roots[0]
    assert 1.0 < pc < 2.0
    # the sign change is real: c1 < 0 below p_c and > 0 above, by 1e-6 in p
    assert wd.c1(pc - 1e-6) < 0 < wd.c1(pc + 1e-6)
    # and the engine agrees: at beta = 1e-3, theta* is below vacuum just below p_c and above
    # it just above (c1 ~ 0.06 deg per 0.01 in p, far above the engine's 1e-10 deg noise)
    below, above = (
        wd.engine_theta_max_deg(p, np.array([1e-3]))[0] for p in (pc - 0.01, pc + 0.01)
    )
    assert below < wd.THETA0_DEG < above


@pytest.mark.parametrize("bad", [0.1, 5.0, "1", True, float("nan")])
def test_bad_p_refused(bad):
    with pytest.raises(ValueError, match="p must"):
        arcmax.weak_drag(bad)


def test_readme_block_is_the_computed_table():
    # The weak-drag table of the docs' Findings page is the output of `python -m
    # arcmax.science.findings --readme`, not typed in: c1, the printed error of c2 and p_c
    # must match, c2 within its error, and the engine's c1 within 1e-8 (its last digit is
    # the engine's noise).
    from pathlib import Path

    text = (Path(__file__).parents[1] / "docs" / "explanation" / "findings.md").read_text()
    block = text.split("<!-- weak-drag:start -->")[1].split("<!-- weak-drag:end -->")[0]
    rows = [
        line.strip("|").split("|")
        for line in block.splitlines()
        if line.startswith("| 0")
        or line.startswith("| 1")
        or line.startswith("| 2")
        or line.startswith("| 3")
        or line.startswith("| 4")
    ]
    assert len(rows) == 7
    for cells in rows:
        p, c1, c1_engine, c2, _ = (float(c) for c in cells)
        res = arcmax.weak_drag(p, second_order=True)
        assert c1 == pytest.approx(res["c1_deg"], abs=1e-9)
        assert c1_engine == pytest.approx(res["c1_fd_deg"], abs=1e-8)
        assert c2 == pytest.approx(res["c2_deg"], abs=max(10 * res["c2_error_deg"], 2e-6))
        assert cells[4].strip() == f"{res['c2_error_deg']:.1e}"
    (pc,) = wd.critical_exponents()
    assert f"p_c = {pc:.7f}" in block


def test_cached_rule_is_the_fresh_one():
    x, w = np.polynomial.legendre.leggauss(wd.GAUSS_NODES)
    cx, cw = wd._unit_gauss(wd.GAUSS_NODES)
    assert np.array_equal(cx, 0.5 * (x + 1.0)) and np.array_equal(cw, 0.5 * w)
    assert not cx.flags.writeable and not cw.flags.writeable
