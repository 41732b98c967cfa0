"""Figures that stay readable: many exponents, degenerate grids, axes in degrees, and the
unit of n in titles.  Each test inspects what the figure drew (its legend, colour bar,
axes and data), not the pixels."""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np
import pandas as pd
import pytest

from arcmax.models import MODEL_COLOURS
from arcmax.plots import (
    figure_arc_length,
    figure_arc_length_together,
    figure_fits,
    map_refusal,
    media_caption,
    n_unit,
    point_caption,
    summary_figures,
)
from arcmax.plots.theta_vs_beta import figure_theta_max_vs_beta
from arcmax.study import make_point


@pytest.fixture(autouse=True)
def _close_figures():
    """Every figure of a test is closed after it (pyplot keeps them open)."""
    import matplotlib.pyplot as plt

    yield
    plt.close("all")


def _maxima(points: list[tuple[str, float, float]], v0: float = 1.0, g: float = 1.0):
    """A maxima table of (model, p, beta) points; theta* a smooth stand-in rising with beta."""
    rows = pd.DataFrame(points, columns=["model", "p", "beta"])
    rows["v0"], rows["g"] = v0, g
    rows["n"] = rows["beta"] * g / v0 ** rows["p"]
    rows["theta_max_deg"] = 56.4658 + 30 * rows["beta"] / (1 + rows["beta"]) / rows["p"]
    rows["range_theta_max_deg"] = 45.0 - 20 * rows["beta"] / (1 + rows["beta"])
    return rows


def _legend_texts(ax) -> list[str]:
    return [t.get_text() for t in ax.get_legend().get_texts()]


def _exponent_study(ps, betas=(0.5, 1.0, 2.0, 5.0, 10.0)):
    """linear and quadratic, and power at each of ``ps``, each at the same five betas (no
    engine reference curves: five betas are enough to join the study's own points)."""
    points = [(m, p, b) for m, p in (("linear", 1.0), ("quadratic", 2.0)) for b in betas]
    points += [("power", p, b) for p in ps for b in betas]
    return _maxima(points)


def test_fig10_with_many_exponents_takes_a_colour_scale_and_keeps_named_models():
    """Nine exponents: a colour bar of p, the legend names vacuum, linear and quadratic only,
    and linear and quadratic keep their own colours, drawn above the exponents."""
    ps = [1.25, 1.5, 1.75, 2.25, 2.5, 2.75, 3.0, 3.5, 4.0]
    fig = figure_theta_max_vs_beta(_exponent_study(ps))
    ax, bar = fig.axes
    assert bar.get_ylabel() == "velocity exponent p of power-law drag"
    assert bar.get_ylim() == pytest.approx((1.25, 4.0))
    texts = _legend_texts(ax)
    assert texts[1:] == ["linear", "quadratic", "θ∞(p), β → ∞"], texts
    assert not any("power" in t for t in texts)
    markers = [line for line in ax.get_lines() if line.get_marker() == "o"]
    named_hex = {MODEL_COLOURS["linear"], MODEL_COLOURS["quadratic"]}
    named = [m for m in markers if mcolors.to_hex(m.get_markeredgecolor()) in named_hex]
    power = [m for m in markers if m not in named]
    assert {mcolors.to_hex(m.get_markeredgecolor()) for m in named} == named_hex
    assert min(m.get_zorder() for m in named) > max(m.get_zorder() for m in power)
    power_colours = {mcolors.to_hex(m.get_markeredgecolor()) for m in power}
    assert len(power_colours) == len(ps)  # one colour per exponent, from the scale


def test_fig10_with_a_handful_of_exponents_names_each_in_the_legend():
    fig = figure_theta_max_vs_beta(_exponent_study([1.5, 2.5, 3.0]))
    assert len(fig.axes) == 1  # no colour bar
    texts = _legend_texts(fig.axes[0])
    assert texts[1:] == [
        "linear",
        "quadratic",
        "power p = 1.5",
        "power p = 2.5",
        "power p = 3",
        "θ∞(p), β → ∞",
    ]


def _diagonal_grid():
    """The user's grid: n = 0.004-0.006 at v0 = 40 m/s, g = 9.81, crossed with p = 1..3:
    every exponent has three betas of its own, a short stroke on the (p, log beta) plane."""
    rows = []
    for p in np.arange(1.0, 3.01, 0.25):
        model = {1.0: "linear", 2.0: "quadratic"}.get(float(p), "power")
        for n in (0.004, 0.005, 0.006):
            rows.append((model, float(p), n * 40.0**p / 9.81))
    return _maxima(rows, v0=40.0, g=9.81)


def test_fig11_refuses_a_grid_that_does_not_cover_the_plane(capsys):
    maxima = _diagonal_grid()
    reason = map_refusal(maxima)
    assert reason is not None and "do not overlap" in reason and "grid given in beta" in reason
    ((stem, fig),) = summary_figures(maxima, ["fig11_theta_max_map"])
    assert stem == "fig11_theta_max_map"
    texts = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    assert "Not drawn for this study" in texts and "do not overlap" in texts
    assert all(ax.get_legend() is None for ax in fig.axes)  # nothing drawn, no legend
    assert "fig11_theta_max_map: not drawn: the exponents' drag numbers" in capsys.readouterr().out
    # The same exponents on shared betas make the map.
    shared = _maxima(
        [
            (m, p, b)
            for m, p in zip(_diagonal_grid()["model"], _diagonal_grid()["p"], strict=True)
            for b in (0.1, 1.0, 10.0)
        ]
    )
    assert map_refusal(shared) is None


def test_fig11_needs_three_betas_at_each_of_three_exponents():
    two_betas = _maxima([("power", p, b) for p in (1.0, 2.0, 3.0, 4.0) for b in (0.1, 1.0)])
    assert "at least 3 distinct drag numbers beta at each of at least 3" in map_refusal(two_betas)
    # 3 betas at 2 exponents, 1 beta at 4 more: 6 p and 5 beta in all, still no map.
    sparse = _maxima(
        [("power", p, b) for p in (1.0, 2.0) for b in (0.1, 1.0, 10.0)]
        + [("power", p, 3.0) for p in (2.5, 3.0, 3.5, 4.0)]
    )
    assert "this study has 2 such exponent(s)" in map_refusal(sparse)


def test_fig11_legend_lists_only_what_is_drawn():
    """A map wholly above the vacuum value has no vacuum contour and no hatching: no legend."""
    from arcmax.plots.theta_map import figure_theta_max_map

    above = _maxima([("power", p, b) for p in (2.0, 3.0, 4.0) for b in (1.0, 3.0, 10.0, 30.0)])
    assert above["theta_max_deg"].min() > 57
    ax = figure_theta_max_map(above).axes[0]
    assert ax.get_legend() is None


def _sweep(theta_max_deg: float = 60.0) -> pd.DataFrame:
    deg = np.arange(1.0, 90.5, 1.0)
    arc = np.cos(np.radians(deg - theta_max_deg)) + 1.0
    return pd.DataFrame({"theta_deg": deg, "theta_rad": np.radians(deg), "arc_length": arc})


def test_arc_length_figures_are_drawn_against_degrees():
    linear = make_point("linear", 1.0, 1.0, None)
    quadratic = make_point("quadratic", 1.0, 1.0, None)
    frame = _sweep()
    single = figure_arc_length(frame, linear, 1.0, 60.0, "fig5_arc_length_linear")
    together = figure_arc_length_together(
        [(linear, frame, "red"), (quadratic, frame, "purple")], 1.0
    )
    from arcmax.fit import fit_polynomial

    fits = [fit_polynomial(frame["theta_rad"], frame["arc_length"], d) for d in (3, 5)]
    fitted = figure_fits([(linear, frame, fits, "red")], 1.0)
    for fig in (single, together, fitted):
        axes = [ax for ax in fig.axes if ax.get_xlabel()]
        assert axes
        for ax in axes:
            assert ax.get_xlabel() == "launch angle θ (degrees)"
            assert ax.get_xlim()[1] >= 90
            for line in ax.get_lines():
                x = np.asarray(line.get_xdata(), dtype=float)
                if x.size > 2:  # the data, not a reference line
                    assert x.max() == pytest.approx(90.0)
    (refined,) = [line for line in single.axes[0].get_lines() if line.get_linestyle() == ":"]
    assert np.asarray(refined.get_xdata(), dtype=float)[0] == pytest.approx(60.0)
    # A fit is evaluated in radians, where it was fitted: it passes through the data.
    top = fitted.axes[0]
    curve = next(line for line in top.get_lines() if len(line.get_xdata()) == 400)
    x, y = np.asarray(curve.get_xdata()), np.asarray(curve.get_ydata())
    assert np.interp(60.0, x, y) == pytest.approx(2.0, abs=2e-2)


@pytest.mark.parametrize(
    ("p", "math", "plain"),
    [
        (1.0, "1/s", "1/s"),
        (2.0, "1/m", "1/m"),
        (1.5, "m$^{-0.5}$ s$^{-0.5}$", "m^-0.5 s^-0.5"),
        (3.0, "m$^{-2}$ s", "m^-2 s"),
        (0.5, "m$^{0.5}$ s$^{-1.5}$", "m^0.5 s^-1.5"),
        (0.0, "", ""),
    ],
)
def test_n_unit_is_m_to_the_1_minus_p_s_to_the_p_minus_2(p, math, plain):
    """Kind 1: F/m = -n |v|^(p-1) v is an acceleration (m s^-2), |v|^p is m^p s^-p, so n
    is m^(1-p) s^(p-2): 1/s for linear and 1/m for quadratic drag."""
    assert n_unit(p) == math
    assert n_unit(p, math=False) == plain


def test_titles_give_n_with_its_unit():
    quadratic = make_point("quadratic", 0.004, 40.0, None)
    assert point_caption(quadratic, 9.81).startswith("n = 0.004 1/m, v$_0$ = 40 m/s")
    linear = make_point("linear", 0.004, 40.0, None)
    assert point_caption(linear, 9.81).startswith("n = 0.004 1/s,")
    power = make_point("power", 0.004, 40.0, 1.5)
    assert "n = 0.004 m$^{-0.5}$ s$^{-0.5}$," in point_caption(power, 9.81)
    # Several exponents in one figure: the general unit, which names none of them wrongly.
    assert media_caption([linear, quadratic], 9.81).startswith("n = 0.004 m$^{1-p}$ s$^{p-2}$")
    assert media_caption([quadratic], 9.81) == point_caption(quadratic, 9.81)
    fig = figure_arc_length(_sweep(), quadratic, 9.81, 60.0, "fig6_arc_length_quadratic")
    assert "n = 0.004 1/m" in fig.axes[0].get_title()
