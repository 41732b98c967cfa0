"""The paper's published numbers for linear drag at v0 = g = n = 1 (strength 2: published).

Source: ../shared/reference/paper.md, Code 3, its inset table and Figure 5 (theta* = 60.30
deg, L = 0.646849), each given to six significant figures.
"""

import math

import numpy as np
import pytest

import arcmax

# (angle in rad, arc length) from the paper's inset table; angles are 0.325pi .. 0.34pi.
# The table's entries are truncated, not rounded, to the digits shown (1.0210176 is printed
# 1.02101), so the test truncates too.  One entry is off in its last digit: at 0.33 pi the
# paper prints 0.646787 where the arc length is 0.64678802 (mpmath at 30 digits, from the
# closed-form trajectory, agrees with the engine and the DOP853 reference), an error of
# 1.0e-6 in Mathematica's default-precision NDSolve/NIntegrate chain.  That entry is held to
# the paper's demonstrated precision, 1.5e-6.
PAPER_SLIP = {1: 1.5e-6}
INSET = [(1.02101, 0.646601), (1.03672, 0.646787), (1.05243, 0.646849), (1.06814, 0.646789)]


def test_inset_table():
    theta = np.pi * np.array([0.325, 0.33, 0.335, 0.34])
    frame = arcmax.sweep("linear", theta, n=1.0, v0=1.0, g=1.0)
    rows = zip(INSET, theta, frame["arc_length"], strict=True)
    for i, ((angle, arc), t, got) in enumerate(rows):
        assert math.floor(t * 1e5) / 1e5 == pytest.approx(angle, abs=1e-12)
        if i in PAPER_SLIP:
            assert got == pytest.approx(arc, abs=PAPER_SLIP[i])
            assert got == pytest.approx(0.646788017780674, rel=1e-12)  # mpmath, 30 digits
        else:
            assert math.floor(got * 1e6) / 1e6 == pytest.approx(arc, abs=1e-12)


def test_grid_maximum_is_the_papers():
    theta = np.pi * (0.01 + 0.005 * np.arange(89))  # 0.01pi .. 0.45pi, the paper's grid
    frame = arcmax.sweep("linear", theta, n=1.0)
    best = frame.loc[frame["arc_length"].idxmax()]
    assert round(best["theta_deg"], 2) == 60.30
    assert round(best["arc_length"], 6) == 0.646849


def test_refined_optimum():
    best = arcmax.optimum("linear", n=1.0, v0=1.0, g=1.0)
    assert round(best["theta_max_deg"], 2) == 60.30
    assert best["theta_max_deg"] == pytest.approx(60.2995, abs=5e-5)
    assert round(best["arc_length_max"], 6) == 0.646849
    assert best["beta"] == 1.0


def test_media_order_as_in_figure_7():
    # The paper: the quadratic medium "is less resistive" at n = 1, so its arcs are longer.
    theta = np.radians(np.arange(5.0, 86.0, 5.0))
    lin = arcmax.sweep("linear", theta, n=1.0)["arc_length"]
    quad = arcmax.sweep("quadratic", theta, n=1.0)["arc_length"]
    assert (quad.to_numpy() > lin.to_numpy()).all()
