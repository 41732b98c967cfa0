"""Figures: the figure table, layouts that wrap, axes that follow the data, and summary
figures that stay readable and fast at 10^5 grid points."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from workflow_helpers import run_fresh_python

from arcmax import figures
from arcmax.plots import (
    HTML_MAX_ROWS,
    MAX_COLUMNS,
    figure_fits,
    figure_trajectories_side_by_side,
    format_length,
    length_unit,
    maxima_html,
    n_unit,
    save_all,
    summary_figures,
)
from arcmax.study import make_point

REPORT = Path(__file__).resolve().parents[1] / "workflow" / "report"


def test_caption_files_are_generated_from_the_table():
    for fig in figures.FIGURES:
        path = REPORT / figures.caption_file_for_key(fig.key)
        assert path.read_text(encoding="utf-8") == figures.caption_text(fig.key), (
            f"{path} is stale: run `uv run python -m arcmax.figures workflow/report/figures`"
        )
    listed = {f"{fig.key}.rst" for fig in figures.FIGURES}
    assert {p.name for p in (REPORT / "figures").glob("*.rst")} == listed


@pytest.mark.parametrize(
    ("stem", "label"),
    [
        ("fig5_arc_length_linear", "Figure 5: arc length against launch angle, linear drag"),
        ("fig3_trajectories_quadratic", "Figure 3: trajectories against vacuum, quadratic drag"),
        ("arc_length_power_p1.5", "Arc length against launch angle, power-law drag, p = 1.5"),
        (
            "fig9_fits",
            "Figure 9: polynomial fits of arc length against angle, and their residuals",
        ),
        (
            "fig11_theta_max_map",
            "Figure 11: maximising angle over the drag exponent and the drag number",
        ),
    ],
)
def test_labels_read_like_sentences(stem, label):
    assert figures.figure_label(stem) == label


def test_every_stem_of_a_study_is_in_the_table():
    from arcmax.study import Study

    points = tuple(
        make_point(m, 1.0, 1.0, p)
        for m, p in (("vacuum", None), ("linear", None), ("quadratic", None), ("power", 1.5))
    )
    media = tuple(pt for pt in points if pt.model != "vacuum")
    study = Study("t", 1.0, points, (30.0, 60.0), (1,), (45.0,), media, {})
    for stems in study.figure_stems().values():
        for stem in stems:
            assert figures.figure_def(stem).rule in {
                "plot_trajectories",
                "plot_arc_lengths",
                "plot_summary",
            }
    with pytest.raises(KeyError, match=r"not in arcmax\.figures"):
        figures.figure_def("fig99_nothing")


def _visible_columns(fig):
    return len({round(ax.get_position().x0, 3) for ax in fig.axes if ax.get_visible()})


def _title_inside(fig):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    box = fig.bbox
    for text in [fig._suptitle, *(ax.title for ax in fig.axes)]:
        if text is None or not text.get_text():
            continue
        extent = text.get_window_extent(renderer)
        assert extent.x0 >= box.x0 - 1 and extent.x1 <= box.x1 + 1, text.get_text()


def test_fig4_wraps_into_at_most_three_columns_and_keeps_its_title():
    from arcmax.plots import trajectory_frames

    media = [make_point("linear", n, 1.0, None) for n in (0.5, 1.0, 1.5, 2.0, 2.5)]
    vacuum, paths = trajectory_frames(media, 1.0, [30.0, 60.0], samples=40)
    fig = figure_trajectories_side_by_side([(pt, paths[pt], "r") for pt in media], vacuum, 1.0)
    assert _visible_columns(fig) <= MAX_COLUMNS
    fig.draw_without_rendering()
    # Five panels, three columns: the third has none below it, so it shows its x axis.
    shown = [
        ax.get_xlabel() != "" and any(t.get_visible() for t in ax.get_xticklabels())
        for ax in fig.axes[:5]
    ]
    assert shown == [False, False, True, True, True]
    width, height = fig.get_size_inches() * 150  # savefig dpi
    assert width <= 2100 and height <= 1400
    _title_inside(fig)
    single = figure_trajectories_side_by_side([(media[0], paths[media[0]], "r")], vacuum, 1.0)
    _title_inside(single)  # one medium: the title is wrapped, not cut at both edges


def _blank_bands_px(png: Path) -> tuple[int, int, int]:
    """Blank rows of a saved PNG: above the content, below it, and the widest band within."""
    from PIL import Image

    inked = (np.asarray(Image.open(png).convert("L")) < 250).any(axis=1)
    rows = np.flatnonzero(inked)
    return int(rows[0]), int(inked.size - 1 - rows[-1]), int(np.diff(rows).max() - 1)


@pytest.mark.parametrize("count", [1, 2, 4])
def test_trajectory_figures_have_no_blank_bands_and_keep_their_panels(
    tmp_path, count, monkeypatch
):
    """Equal-aspect panels left blank bands under the title and above the bottom edge (0.4
    in under Fig. 4's title); the panels now sit at the top of their slots and
    :func:`trim_height` takes the blank off, without narrowing a panel or cutting a label,
    in the files as saved."""
    from arcmax.plots import save_figure, trajectory_figures
    from arcmax.plots import trajectories as module

    media = [
        make_point("linear", 0.2, 30.0, None),
        make_point("quadratic", 0.05, 30.0, None),
        make_point("power", 0.1, 30.0, 0.5),
        make_point("power", 0.01, 30.0, 3.0),
    ][:count]

    def draw(trim: bool) -> dict:
        if not trim:
            monkeypatch.setattr(module, "trim_height", lambda fig: None)
        figs = trajectory_figures(media, 9.81, [30.0, 48.0, 66.0, 84.0])
        monkeypatch.undo()
        return dict(figs)

    trimmed, untrimmed = draw(True), draw(False)
    dpi = 150  # savefig.dpi
    for stem, fig in trimmed.items():
        old = untrimmed[stem]
        assert fig.get_figheight() < old.get_figheight() - 0.1, stem
        bands, widths = [], []
        for f, path in ((old, tmp_path / f"{stem}.old.png"), (fig, tmp_path / f"{stem}.png")):
            save_figure(f, [path])
            bands.append(_blank_bands_px(path))
            widths.append([ax.get_window_extent().width / f.dpi for ax in f.axes])
        np.testing.assert_allclose(widths[1], widths[0], rtol=1e-3)  # no panel narrowed
        top, bottom, inside = bands[1]
        assert max(top, bottom) <= 0.1 * dpi, (stem, bands)
        assert inside <= 0.2 * dpi, (stem, bands)  # between rows: x labels, then titles
        assert sum(bands[0]) - sum(bands[1]) >= 0.2 * dpi, (stem, bands)


def test_fig9_residual_axis_and_units_follow_the_data():
    from arcmax.api import sweep
    from arcmax.fit import fit_polynomial

    point = make_point("linear", 0.1, 20.0, None)  # SI: v0 = 20 m/s, g = 9.81
    frame = sweep("linear", theta_deg=np.arange(2.0, 88.1, 2.0), n=0.1, v0=20.0, g=9.81)
    fits = [fit_polynomial(frame["theta_rad"], frame["arc_length"], d) for d in (3, 5, 8)]
    fig = figure_fits([(point, frame, fits, "r")], 9.81)
    bottom = next(ax for ax in fig.axes if ax.get_yscale() == "log")
    lo, hi = bottom.get_ylim()
    unit = bottom.get_ylabel().split("(")[-1].rstrip(")")
    size = dict((("m", 1.0), ("mm", 1e-3), ("µm", 1e-6)))[unit]
    residuals = [np.abs(frame["arc_length"] - f(frame["theta_rad"])).to_numpy() for f in fits]
    largest = max(r.max() for r in residuals) / size
    smallest = min(r[r > 0].min() for r in residuals) / size
    assert lo <= smallest and largest <= hi  # nothing clipped
    assert hi < 100 * largest  # and no decades of empty axis above the data
    legend = " ".join(
        t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()
    )
    assert "e+" not in legend and "e-" not in legend, legend
    _title_inside(fig)


def test_length_units():
    assert length_unit(0.3) == ("mm", 1e-3)
    assert length_unit(3.0) == ("m", 1.0)
    assert format_length(0.325) == "325 mm"
    assert format_length(6.1e-6) == "6.1 µm"
    assert format_length(2.5e-3) == "2.5 mm"


def _synthetic_maxima(n_p: int, n_beta: int, copies: int = 1) -> pd.DataFrame:
    """A maxima table on a (p, beta) grid; theta* is a smooth stand-in (figures only)."""
    ps = np.linspace(0.5, 4.0, n_p)
    betas = 10.0 ** np.linspace(-3, 3, n_beta)
    pp, bb = np.meshgrid(ps, betas)
    theta = 56.4658 + (33.5 / pp) / (1 + np.exp(-1.5 * np.log(bb)))
    rows = pd.DataFrame(
        {"model": "power", "p": pp.ravel(), "beta": bb.ravel(), "theta_max_deg": theta.ravel()}
    )
    rows = pd.concat([rows.assign(v0=1.0 + k) for k in range(copies)], ignore_index=True)
    rows["n"] = rows["beta"] / rows["v0"] ** rows["p"]
    rows["g"] = 1.0
    rows["range_theta_max_deg"] = 45.0 - (rows["theta_max_deg"] - 56.4658) * 0.9
    vacuum = pd.DataFrame(
        {
            "model": ["vacuum"],
            "p": [0.0],
            "beta": [0.0],
            "v0": [1.0],
            "n": [0.0],
            "g": [1.0],
            "theta_max_deg": [56.4658],
            "range_theta_max_deg": [45.0],
        }
    )
    return pd.concat([vacuum, rows], ignore_index=True)


def test_fig8_marks_vacuum_only_where_the_study_has_it_and_shows_every_speed():
    """Without vacuum points there is no star at p = 0, in the plot or in the legend; the
    points of two speeds coincide (theta* depends on beta alone), the second drawn smaller."""
    from arcmax.plots.theta_vs_exponent import figure_theta_max_vs_exponent

    with_vacuum = _synthetic_maxima(3, 4, copies=2)
    without = with_vacuum[with_vacuum["model"] != "vacuum"]
    for maxima, has in ((with_vacuum, True), (without, False)):
        ax = figure_theta_max_vs_exponent(maxima).axes[0]
        first = ax.get_legend().legend_handles[0]
        assert (first.get_marker() == "*") is has
        assert ("0 = vacuum" in ax.get_xlabel()) is has
        stars = [line for line in ax.get_lines() if line.get_marker() == "*"]
        assert len(stars) == int(has)
        sizes = [c.get_sizes()[0] for c in ax.collections if len(c.get_offsets()) == 12]
        assert len(sizes) == 2 and sizes[1] < 0.5 * sizes[0], sizes


def test_fig11_keeps_the_vacuum_contour_whole_and_names_it_in_the_legend():
    """The inline label "vacuum 56.4658°" had cut the white contour by p = 1; it is named in
    the legend, the contour labels are outlined over the hatching, and the colour bar's
    ticks reach the top level."""
    from matplotlib.contour import ContourSet
    from matplotlib.path import Path as MplPath

    from arcmax.plots.theta_map import figure_theta_max_map

    ps, logb = np.linspace(0.25, 4.0, 16), np.linspace(-3.0, 3.0, 25)
    pp, ll = np.meshgrid(ps, logb)
    # Below vacuum for p < 1.2 at weak drag, rising to 90 under strong drag, as the engine's.
    theta = 56.4658 + (pp - 1.2) * (1 - np.tanh(ll)) + 16.0 * (1 + np.tanh(ll - 1 + pp / 2))
    maxima = pd.DataFrame(
        {"model": "power", "p": pp.ravel(), "beta": 10.0 ** ll.ravel(), "v0": 1.0, "g": 1.0}
    ).assign(theta_max_deg=theta.ravel(), n=lambda d: d["beta"])
    fig = figure_theta_max_map(maxima)
    ax = fig.axes[0]
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts == ["θ* = vacuum value 56.4658°", "θ* below vacuum"]
    (vacuum,) = [c for c in ax.collections if isinstance(c, ContourSet) and c.colors == "white"]
    starts = [sum(code == MplPath.MOVETO for code in path.codes) for path in vacuum.get_paths()]
    assert starts == [1], starts  # one line, not cut by a label
    assert ax.texts and all(t.get_path_effects() for t in ax.texts if t.get_text()[-1] == "°")
    bar = fig.axes[1]
    filled = next(c for c in ax.collections if isinstance(c, ContourSet) and c.filled)
    assert bar.get_yticks()[-1] == pytest.approx(filled.levels[-1])


def test_summary_figures_draw_exactly_the_stems_asked_for():
    maxima = _synthetic_maxima(4, 5)
    assert [s for s, _ in summary_figures(maxima)] == [
        "fig8_theta_max_vs_exponent",
        "fig10_theta_max_vs_beta",
        "fig11_theta_max_map",
        "fig12_arc_vs_range",
    ]
    assert [s for s, _ in summary_figures(maxima, ["fig11_theta_max_map"])] == [
        "fig11_theta_max_map"
    ]
    small = _synthetic_maxima(2, 5)
    assert "fig11_theta_max_map" not in [s for s, _ in summary_figures(small)]
    ((stem, placeholder),) = summary_figures(small, ["fig11_theta_max_map"])  # asked anyway
    texts = " ".join(t.get_text() for ax in placeholder.axes for t in ax.texts)
    assert stem == "fig11_theta_max_map" and "at least 3 distinct" in texts
    with pytest.raises(ValueError, match="unknown"):
        summary_figures(small, ["fig99"])


def test_summary_figures_at_1e5_points_are_fast_and_legible(tmp_path):
    maxima = _synthetic_maxima(40, 250, copies=10)  # 100,001 rows
    assert len(maxima) > 100_000
    start = time.perf_counter()
    made = summary_figures(maxima)
    paths = [tmp_path / f"{stem}.{ext}" for stem, _ in made for ext in ("png", "pdf")]
    for stem, fig in made:
        for ax in fig.axes:
            legend = ax.get_legend()
            assert legend is None or len(legend.get_texts()) <= 20, stem
        assert sum(len(ax.lines) for ax in fig.axes) <= 80, stem
    save_all(made, paths)
    elapsed = time.perf_counter() - start
    assert elapsed < 60, elapsed  # a generous bound for a shared 2-core machine
    for path in paths:
        assert path.stat().st_size < 3_000_000, path  # dense scatters are rasterized


def test_maxima_html_shows_units_and_caps_rows():
    maxima = _synthetic_maxima(3, 3)
    page = maxima_html(maxima, "Maxima")
    assert "<table id='maxima'>" in page and "degrees" in page
    # n carries each row's own unit, m^(1-p) s^(p-2) at the row's p; the units row says so.
    assert "m^(1-p) s^(p-2) in general" not in page and "per row" in page
    for p in sorted(set(maxima["p"]) - {0.0}):
        span = f"<span class='u'>{n_unit(p, math=False)}</span>"
        assert page.count(span) == int((maxima["p"] == p).sum()), (p, span)
    big = _synthetic_maxima(40, 40)
    page = maxima_html(big)
    assert page.count("<tr>") == HTML_MAX_ROWS + 2 and f"of {len(big)} rows" in page


def test_save_figure_lays_out_once_and_draws_each_later_format_once(tmp_path):
    """The first format solves the constrained layout (a layout pass, then the drawing);
    the later ones reuse it, drawn once each: no engine is left to ask for a layout pass."""
    import matplotlib.pyplot as plt

    from arcmax.plots import save_figure

    fig, ax = plt.subplots(layout="constrained")
    ax.plot([0, 1], [0, 1])
    ax.set_title("a title")
    draws: list[int] = []
    fig.canvas.mpl_connect("draw_event", lambda _event: draws.append(1))
    save_figure(fig, [tmp_path / "a.png", tmp_path / "a.pdf", tmp_path / "b.png"])
    assert fig.get_layout_engine() is None
    assert len(draws) == 2 + 1 + 1
    assert (tmp_path / "a.pdf").stat().st_size > 0


def test_trajectory_frames_leave_arcmax_trajectory_the_function():
    """Sampling the figures' paths imports :mod:`arcmax.flight_paths`; ``arcmax.trajectory`` stays
    the function, whichever is imported first (it was once a module of the same name, which
    replaced the function on the package when the plots imported it first)."""
    code = (
        "from arcmax.plots import trajectory_frames\n"
        "from arcmax.study import make_point\n"
        "trajectory_frames([make_point('quadratic', 1.0, 1.0, None)], 1.0, [45.0], samples=5)\n"
        "import arcmax, arcmax.flight_paths\n"
        "from arcmax.flight_paths import sample_paths\n"
        "print(len(arcmax.trajectory('linear', [0.5], n=1.0, samples=3)))\n"
    )
    assert run_fresh_python(code).split() == ["3"]


def test_map_columns_interpolate_each_exponent_within_its_own_betas():
    # Fig. 11 on a grid whose exponents have different betas (n x v0): each exponent's
    # theta* is interpolated in log10 beta onto one grid, masked outside its own betas.
    import pandas as pd

    from arcmax.plots.theta_map import MAP_ROWS, _columns_on_one_grid

    rows = []
    for p, (lo, hi) in {0.5: (-2.0, 1.0), 2.0: (-1.0, 2.0), 3.0: (-1.5, 2.5)}.items():
        for log_beta in np.linspace(lo, hi, 7):
            rows.append({"p": p, "beta_key": 10.0**log_beta, "theta_max_deg": 60 + p * log_beta})
    ps, logs, values = _columns_on_one_grid(pd.DataFrame(rows))
    assert list(ps) == [0.5, 2.0, 3.0] and values.shape == (MAP_ROWS, 3)
    assert logs[0] == pytest.approx(-2.0) and logs[-1] == pytest.approx(2.5)
    for j, (p, lo, hi) in enumerate([(0.5, -2.0, 1.0), (2.0, -1.0, 2.0), (3.0, -1.5, 2.5)]):
        inside = (logs >= lo - 1e-12) & (logs <= hi + 1e-12)
        np.testing.assert_allclose(values[inside, j], 60 + p * logs[inside], rtol=1e-13)
        assert values.mask[~inside, j].all() and not values.mask[inside, j].any()
    one = pd.DataFrame([*rows[:7], {"p": 4.0, "beta_key": 1.0, "theta_max_deg": 65.0}])
    assert _columns_on_one_grid(one) is None  # an exponent with one beta: triangulated


def test_fig10_marks_the_strong_drag_limit_for_p_above_2():
    """A dotted line at theta_inf(p) for p = 3 and 4, at the values an independent solver
    gives (DOP853 with the variational equation, extrapolated from beta = 1e10-1e14:
    70.4917 and 65.7572 degrees, docs' Findings page); none for p = 1.5 and quadratic drag,
    whose optimum goes to 90 degrees."""
    from arcmax.plots.theta_vs_beta import figure_theta_max_vs_beta

    rows = [("vacuum", 0.0, 0.0, 56.4658)]
    for model, p, theta in (
        ("quadratic", 2.0, 83.0),
        ("power", 1.5, 85.0),
        ("power", 3.0, 69.0),
        ("power", 4.0, 65.0),
    ):
        rows += [(model, p, beta, theta) for beta in (1.0, 10.0, 100.0)]
    maxima = pd.DataFrame(rows, columns=["model", "p", "beta", "theta_max_deg"])
    maxima["n"], maxima["v0"] = maxima["beta"], 1.0
    ax = figure_theta_max_vs_beta(maxima).axes[0]
    dotted = sorted(
        line.get_ydata()[0]
        for line in ax.get_lines()
        if line.get_linestyle() == ":" and len(set(line.get_ydata())) == 1
    )
    assert dotted == pytest.approx([65.7572, 70.4917], abs=1e-4)
    assert "θ∞(p), β → ∞" in [t.get_text() for t in ax.get_legend().get_texts()]
