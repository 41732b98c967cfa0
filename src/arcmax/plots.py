"""The study's figures: the paper's Figures 2-9 and theta* against beta.

Each ``figure_*`` function takes tables and returns a :class:`matplotlib.figure.Figure`;
:func:`save_figure` writes it as PNG and PDF, atomically and byte-reproducibly (fixed PDF
creation date and producer, fixed PNG software tag, fixed SVG hash salt).  One colour per
model throughout (:data:`MODEL_COLOURS`); the exponents of model ``power`` are shades of its
green.  Matplotlib runs on the Agg backend; this module is imported only by plotting jobs.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.io import atomic_output
from arcmax.study import GridPoint, canonical_number

#: One colour per model, in every figure (the paper draws linear red and quadratic purple).
MODEL_COLOURS = {
    "vacuum": "#222222",
    "linear": "#d62728",
    "quadratic": "#7b3294",
    "power": "#1a9850",
}
#: Markers that tell launch speeds apart where several share a figure.
V0_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")

#: Matplotlib settings of every figure; ``svg.hashsalt`` makes SVG ids reproducible too.
RC_PARAMS = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "legend.framealpha": 0.9,
    "svg.hashsalt": "arcmax",
    "pdf.compression": 6,
}
#: Metadata that keeps PNG and PDF bytes identical between runs.
PNG_METADATA = {"Software": "arcmax (matplotlib)"}
PDF_METADATA = {"Creator": "arcmax", "Producer": "arcmax (matplotlib)", "CreationDate": None}

plt.rcParams.update(RC_PARAMS)


def model_colour(model: str, p: float | None = None, ps: Sequence[float] = ()) -> str | tuple:
    """The colour of a model; for ``power``, a shade of green set by ``p``'s rank in ``ps``."""
    if model != "power" or p is None or len(ps) <= 1:
        return MODEL_COLOURS[model]
    ranks = sorted(ps)
    shade = 0.45 + 0.5 * ranks.index(p) / (len(ranks) - 1)
    return plt.get_cmap("Greens")(shade)


def medium_name(point: GridPoint) -> str:
    """``linear``, ``quadratic``, ``power p = 1.5`` or ``vacuum``."""
    if point.model == "power":
        return f"power p = {canonical_number(point.p)}"
    return point.model


def point_caption(point: GridPoint, g: float) -> str:
    """``n = 1, v0 = 1 m/s, g = 1 m/s²`` for titles."""
    return f"n = {point.n:g}, v$_0$ = {point.v0:g} m/s, g = {g:g} m/s$^2$"


def save_figure(fig: Figure, paths: Sequence[str | os.PathLike[str]]) -> None:
    """Save ``fig`` to each path (format from the suffix), atomically and reproducibly."""
    for path in paths:
        fmt = Path(path).suffix.lstrip(".")
        metadata = {"png": PNG_METADATA, "pdf": PDF_METADATA}.get(fmt)
        with atomic_output(path) as tmp:
            fig.savefig(tmp, format=fmt, metadata=metadata)
        # The first save has laid the figure out; keep that layout for the other formats
        # rather than solving it again (a quarter of a plot job's time).
        fig.set_layout_engine("none")
    plt.close(fig)


# --- trajectories: Figs. 2, 3, 4 ---------------------------------------------------------------


def _draw_trajectories(
    ax: Any, medium: pd.DataFrame, vacuum: pd.DataFrame, point: GridPoint, colour: Any
) -> None:
    for theta, path in vacuum.groupby("theta_deg", sort=True):
        ax.plot(path["x"], path["y"], "--", color=MODEL_COLOURS["vacuum"], lw=1.0)
        top = path.loc[path["y"].idxmax()]
        ax.annotate(
            f"{theta:g}°",
            (top["x"], top["y"]),
            xytext=(0, 3),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=8,
            color=MODEL_COLOURS["vacuum"],
        )
    for _, path in medium.groupby("theta_deg", sort=True):
        ax.plot(path["x"], path["y"], "-", color=colour, lw=1.6)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlim(left=0)
    ax.set_ylim(0, 1.12 * max(float(vacuum["y"].max()), float(medium["y"].max())))
    ax.legend(
        handles=[
            Line2D([], [], ls="--", color=MODEL_COLOURS["vacuum"], label="vacuum"),
            Line2D([], [], ls="-", color=colour, lw=1.6, label=medium_name(point)),
        ],
        loc="upper right",
    )


def figure_trajectories(
    medium: pd.DataFrame,
    vacuum: pd.DataFrame,
    point: GridPoint,
    g: float,
    number: str = "",
    colour: Any = None,
) -> Figure:
    """Trajectories in a medium (solid) and in vacuum (dashed) at the same launch angles.

    Parameters
    ----------
    medium, vacuum : pandas.DataFrame
        Long-format paths of :func:`arcmax.trajectory` (``theta_deg``, ``x``, ``y``).
    point : GridPoint
        The medium.
    g : float
        Gravity, m/s^2.
    number : str
        ``"Figure 2"`` etc., for the title.
    colour : colour, optional
        Defaults to the model's colour.
    """
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    _draw_trajectories(ax, medium, vacuum, point, colour or MODEL_COLOURS[point.model])
    prefix = f"{number}: " if number else ""
    ax.set_title(
        f"{prefix}trajectories, {medium_name(point)} drag vs vacuum\n"
        f"({point_caption(point, g)}; launch angles labelled)"
    )
    return fig


def figure_trajectories_side_by_side(
    media: Sequence[tuple[GridPoint, pd.DataFrame, Any]], vacuum: pd.DataFrame, g: float
) -> Figure:
    """Fig. 4: the media side by side, each against vacuum, on shared axes."""
    k = len(media)
    fig, axes = plt.subplots(
        1, k, figsize=(4.6 * k, 3.5), sharex=True, sharey=True, layout="constrained", squeeze=False
    )
    for ax, (point, frame, colour) in zip(axes[0], media, strict=True):
        _draw_trajectories(ax, frame, vacuum, point, colour)
        ax.set_title(f"{medium_name(point)} drag")
    first = media[0][0]
    fig.suptitle(
        f"Figure 4: trajectories in each medium (solid) and in vacuum (dashed); "
        f"{point_caption(first, g)}",
        fontsize=10,
    )
    return fig


# --- arc length against angle: Figs. 5, 6, 7, 9 -------------------------------------------------


def _inset_table(ax: Any, frame: pd.DataFrame, rows_each_side: int = 2) -> None:
    """The rows around the grid maximum, as the paper's inset (theta in rad, arc length)."""
    k = int(frame["arc_length"].to_numpy().argmax())
    lo, hi = max(k - rows_each_side, 0), min(k + rows_each_side + 1, len(frame))
    part = frame.iloc[lo:hi]
    cells = [
        [f"{r.theta_rad:.5f}", f"{r.theta_deg:.2f}", f"{r.arc_length:.6f}"]
        for r in part.itertuples()
    ]
    table = ax.table(
        cellText=cells,
        colLabels=["θ (rad)", "θ (deg)", r"$\ell$ (m)"],
        bbox=[0.42, 0.05, 0.54, 0.06 * (len(cells) + 1)],
        cellLoc="center",
    )
    table.set_zorder(5)  # above the grid and the line of the refined maximum
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    for (row, _col), cell in table.get_celld().items():
        cell.set_edgecolor("#999999")
        if row == k - lo + 1:
            cell.set_facecolor("#fff2b3")
            cell.get_text().set_fontweight("bold")


def figure_arc_length(
    frame: pd.DataFrame,
    point: GridPoint,
    g: float,
    theta_max_deg: float,
    number: str = "",
    colour: Any = None,
) -> Figure:
    """Figs. 5 and 6: arc length against launch angle, with an inset table around the maximum.

    Parameters
    ----------
    frame : pandas.DataFrame
        A sweep (``theta_rad``, ``theta_deg``, ``arc_length``).
    point : GridPoint
        Its grid point.
    g : float
        Gravity, m/s^2.
    theta_max_deg : float
        The refined maximising angle, drawn as a vertical line.
    number, colour
        Title prefix and colour (default: the model's).
    """
    colour = colour or MODEL_COLOURS[point.model]
    fig, ax = plt.subplots(figsize=(6.4, 4.4), layout="constrained")
    ax.plot(
        frame["theta_rad"],
        frame["arc_length"],
        "o",
        ms=3.5,
        color=colour,
        label=f"{medium_name(point)} drag, sweep",
    )
    ax.axvline(
        np.radians(theta_max_deg),
        color="#555555",
        ls=":",
        lw=1.0,
        label=f"refined maximum θ* = {theta_max_deg:.4f}°",
    )
    ax.set_xlabel("launch angle θ (rad)")
    ax.set_ylabel(r"arc length $\ell$ (m)")
    ax.set_xlim(0, max(1.6, float(frame["theta_rad"].max()) + 0.05))
    ax.set_ylim(0, float(frame["arc_length"].max()) * 1.12)
    ax.legend(loc="upper left")
    _inset_table(ax, frame)
    prefix = f"{number}: " if number else ""
    ax.set_title(
        f"{prefix}arc length against launch angle, {medium_name(point)} drag\n"
        f"({point_caption(point, g)})"
    )
    return fig


def figure_arc_length_together(
    curves: Sequence[tuple[GridPoint, pd.DataFrame, Any]], g: float
) -> Figure:
    """Fig. 7: the arc length of every medium against launch angle on one axes."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    for point, frame, colour in curves:
        ax.plot(
            frame["theta_rad"],
            frame["arc_length"],
            "o",
            ms=3.0,
            color=colour,
            label=f"{medium_name(point)} drag",
        )
    ax.set_xlabel("launch angle θ (rad)")
    ax.set_ylabel(r"arc length $\ell$ (m)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower right")
    ax.set_title(
        f"Figure 7: arc length against launch angle, all media\n({point_caption(curves[0][0], g)})"
    )
    return fig


#: Line style and colour of each fitted degree, in order (the paper draws its cubic black dashed).
_FIT_STYLES = (("--", "black"), ("-.", "#2b6cb0"), ("-", "#dd8a0b"), (":", "#555555"))


def figure_fits(
    panels: Sequence[tuple[GridPoint, pd.DataFrame, Sequence[Any], Any]], g: float
) -> Figure:
    """Fig. 9: each sweep with each fitted polynomial, and the residuals below.

    Parameters
    ----------
    panels : sequence of (GridPoint, DataFrame, fits, colour)
        A medium, its sweep, its :class:`arcmax.fit.PolynomialFit` objects and its colour.
    g : float
        Gravity, m/s^2.
    """
    k = len(panels)
    fig, axes = plt.subplots(
        2,
        k,
        figsize=(5.0 * k, 5.6),
        sharex=True,
        squeeze=False,
        layout="constrained",
        gridspec_kw={"height_ratios": [3, 1.6]},
    )
    for col, (point, frame, fits, colour) in enumerate(panels):
        top, bottom = axes[0, col], axes[1, col]
        theta = frame["theta_rad"].to_numpy()
        data = frame["arc_length"].to_numpy()
        fine = np.linspace(theta.min(), theta.max(), 400)
        top.plot(theta, data, "o", ms=3.0, color=colour, label="sweep", zorder=3)
        for i, fit in enumerate(fits):
            style, line_colour = _FIT_STYLES[i % len(_FIT_STYLES)]
            top.plot(
                fine,
                fit(fine),
                style,
                color=line_colour,
                lw=1.2,
                zorder=2,
                label=f"degree {fit.degree}: θ* = {fit.theta_max_deg:.2f}°, "
                f"RMS {fit.rms_residual * 1e3:.2g} mm",
            )
            residual = np.abs(data - fit(theta)) * 1e3
            bottom.plot(theta, np.maximum(residual, 1e-9), style, color=line_colour, lw=1.0)
        top.set_ylabel(r"arc length $\ell$ (m)")
        top.set_ylim(bottom=0)
        top.legend(loc="lower right")
        top.set_title(f"{medium_name(point)} drag")
        bottom.set_xlabel("launch angle θ (rad)")
        bottom.set_ylabel("|data - fit| (mm)")
        bottom.set_yscale("log")
        bottom.set_ylim(1e-5, 1e2)
    fig.suptitle(
        "Figure 9: polynomial fits of arc length against angle (top) and the size of their "
        f"residuals (bottom, log scale)\n({point_caption(panels[0][0], g)})",
        fontsize=10,
    )
    return fig


# --- summaries: Fig. 8 and theta* against beta --------------------------------------------------


def figure_theta_max_vs_exponent(maxima: pd.DataFrame) -> Figure:
    """Fig. 8: the maximising angle against the velocity exponent, one series per (n, v0).

    The vacuum point (exponent 0, n ignored) joins every series of its launch speed.
    """
    media = maxima[maxima["model"] != "vacuum"]
    series = sorted({(r.n, r.v0) for r in media.itertuples()})
    outside = len(series) > 3  # many series: their legend goes right of the axes
    fig, ax = plt.subplots(figsize=(9.0 if outside else 6.6, 4.6), layout="constrained")
    vacuum = maxima[maxima["model"] == "vacuum"]
    v0s = sorted(set(maxima["v0"]))
    cmap = plt.get_cmap("cividis")  # not a model colour: lines are (n, v0) series
    ps = sorted(set(media.loc[media["model"] == "power", "p"]))
    for i, (n, v0) in enumerate(series):
        rows = pd.concat(
            [vacuum[vacuum["v0"] == v0], media[(media["n"] == n) & (media["v0"] == v0)]]
        )
        rows = rows.sort_values("p")
        shade = "#777777" if len(series) == 1 else cmap(0.9 * i / (len(series) - 1))
        ax.plot(
            rows["p"],
            rows["theta_max_deg"],
            "-",
            color=shade,
            lw=1.0,
            alpha=0.8,
            label=f"n = {n:g}, v$_0$ = {v0:g} m/s",
        )
    for r in maxima.itertuples():
        ax.plot(
            r.p,
            r.theta_max_deg,
            V0_MARKERS[v0s.index(r.v0) % len(V0_MARKERS)],
            color=model_colour(r.model, r.p, ps),
            ms=6,
            mec="white",
            mew=0.6,
            zorder=3,
        )
    handles = [
        Line2D([], [], ls="", marker="o", color=MODEL_COLOURS[m], label=m)
        for m in MODEL_COLOURS
        if m in set(maxima["model"])
    ]
    legend = ax.legend(handles=handles, title="model", loc="upper left")
    ax.add_artist(legend)
    if outside:
        ax.legend(
            title="series (n, v$_0$)",
            loc="upper left",
            bbox_to_anchor=(1.01, 1.0),
            ncols=1 + len(series) // 16,
        )
    elif series:
        ax.legend(title="series (n, v$_0$)", loc="lower right")
    ax.set_xlabel("velocity exponent p of the drag (0 = vacuum, 1 = linear, 2 = quadratic)")
    ax.set_ylabel("maximising angle θ* (degrees)")
    g = float(maxima["g"].iloc[0])
    ax.set_title(
        f"Figure 8: maximising angle against the drag's velocity exponent (g = {g:g} m/s$^2$)"
    )
    return fig


def figure_theta_max_vs_beta(maxima: pd.DataFrame) -> Figure:
    """theta* against beta = n v0^p / g on a log axis, one curve per model (and p).

    Every (n, v0) of a model falls on one curve: theta* depends on beta alone.  Vacuum
    (beta = 0) is the dashed line.
    """
    fig, ax = plt.subplots(figsize=(6.6, 4.4), layout="constrained")
    v0s = sorted(set(maxima["v0"]))
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)]
    ps = sorted(set(media.loc[media["model"] == "power", "p"]))
    handles = []
    vacuum = maxima[maxima["model"] == "vacuum"]
    if len(vacuum):
        theta0 = float(vacuum["theta_max_deg"].iloc[0])
        ax.axhline(theta0, color=MODEL_COLOURS["vacuum"], ls="--", lw=1.0)
        handles.append(
            Line2D(
                [],
                [],
                ls="--",
                color=MODEL_COLOURS["vacuum"],
                label=f"vacuum (β = 0): {theta0:.4f}°",
            )
        )
    for (model, p), rows in media.groupby(["model", "p"], sort=False):
        rows = rows.sort_values("beta")
        colour = model_colour(model, p, ps)
        name = f"power p = {p:g}" if model == "power" else model
        ax.plot(rows["beta"], rows["theta_max_deg"], "-", color=colour, lw=1.2, alpha=0.8)
        for r in rows.itertuples():
            ax.plot(
                r.beta,
                r.theta_max_deg,
                V0_MARKERS[v0s.index(r.v0) % len(V0_MARKERS)],
                color=colour,
                ms=6,
                mfc="none",
                mew=1.2,
            )
        handles.append(Line2D([], [], ls="-", color=colour, label=name))
    if len(media):
        ax.set_xscale("log")
    legend = ax.legend(handles=handles, title="model", loc="upper left")
    if len(v0s) > 1:
        ax.add_artist(legend)
        ax.legend(
            handles=[
                Line2D(
                    [],
                    [],
                    ls="",
                    marker=V0_MARKERS[i % len(V0_MARKERS)],
                    color="#555555",
                    mfc="none",
                    label=f"v$_0$ = {v0:g} m/s",
                )
                for i, v0 in enumerate(v0s)
            ],
            title="launch speed",
            loc="lower right",
        )
    ax.set_xlabel("drag number β = n v$_0^p$ / g (dimensionless, log scale)")
    ax.set_ylabel("maximising angle θ* (degrees)")
    ax.set_title("θ* against the drag number β: every (n, v$_0$) of a model on one curve")
    return fig


def trajectory_frames(
    points: Sequence[GridPoint], g: float, angles_deg: Sequence[float], samples: int = 200
) -> tuple[pd.DataFrame, dict[GridPoint, pd.DataFrame]]:
    """Sampled paths at ``angles_deg`` in vacuum and in each medium of ``points``."""
    from arcmax.study import make_point
    from arcmax.trajectory import trajectory

    theta = np.radians(np.asarray(angles_deg, dtype=float))
    v0 = points[0].v0 if points else 1.0
    vacuum_point = make_point("vacuum", 0.0, v0, None)
    vacuum = trajectory(theta_rad=theta, samples=samples, **vacuum_point.engine_kwargs(g))
    vacuum["theta_deg"] = np.asarray(angles_deg, dtype=float).repeat(samples)
    media = {}
    for pt in points:
        frame = trajectory(theta_rad=theta, samples=samples, **pt.engine_kwargs(g))
        frame["theta_deg"] = np.asarray(angles_deg, dtype=float).repeat(samples)
        media[pt] = frame
    return vacuum, media


def colours_for(points: Sequence[GridPoint]) -> Mapping[GridPoint, Any]:
    """The colour of each point: its model's, power shaded by p."""
    ps = sorted({pt.p for pt in points if pt.model == "power"})
    return {pt: model_colour(pt.model, pt.p, ps) for pt in points}


# --- the figures of each plotting job -----------------------------------------------------------


def save_all(
    figures: Sequence[tuple[str, Figure]], paths: Sequence[str | os.PathLike[str]]
) -> None:
    """Save each ``(stem, figure)`` to the paths whose file stem is ``stem``.

    Raises
    ------
    ValueError
        If a path has no figure or a figure has no path.
    """
    by_stem: dict[str, list[str | os.PathLike[str]]] = {}
    for path in paths:
        by_stem.setdefault(Path(path).stem, []).append(path)
    made = {stem for stem, _ in figures}
    if made != set(by_stem):
        raise ValueError(f"figures {sorted(made)} do not match outputs {sorted(by_stem)}")
    for stem, fig in figures:
        save_figure(fig, by_stem[stem])


def trajectory_figures(
    media: Sequence[GridPoint], g: float, angles_deg: Sequence[float]
) -> list[tuple[str, Figure]]:
    """Figs. 2, 3 (one per medium) and 4 (side by side), with their file stems."""
    from arcmax.study import trajectory_figure_stem

    if not media:
        return []
    vacuum, paths = trajectory_frames(media, g, angles_deg)
    colours = colours_for(media)
    out = []
    for pt in media:
        stem = trajectory_figure_stem(pt)
        number = {"fig2": "Figure 2", "fig3": "Figure 3"}.get(stem[:4], "")
        out.append((stem, figure_trajectories(paths[pt], vacuum, pt, g, number, colours[pt])))
    side = [(pt, paths[pt], colours[pt]) for pt in media]
    out.append(
        ("fig4_trajectories_side_by_side", figure_trajectories_side_by_side(side, vacuum, g))
    )
    return out


def arc_length_figures(
    media: Sequence[GridPoint],
    g: float,
    sweeps: Sequence[pd.DataFrame],
    optima: Sequence[Mapping[str, Any]],
    degrees: Sequence[int],
) -> list[tuple[str, Figure]]:
    """Figs. 5, 6 (one per medium), 7 (together) and 9 (fits), with their file stems."""
    from arcmax.fit import fit_polynomial
    from arcmax.study import arc_length_figure_stem

    if not media:
        return []
    colours = colours_for(media)
    out = []
    for pt, frame, best in zip(media, sweeps, optima, strict=True):
        stem = arc_length_figure_stem(pt)
        number = {"fig5": "Figure 5", "fig6": "Figure 6"}.get(stem[:4], "")
        fig = figure_arc_length(frame, pt, g, float(best["theta_max_deg"]), number, colours[pt])
        out.append((stem, fig))
    curves = [(pt, frame, colours[pt]) for pt, frame in zip(media, sweeps, strict=True)]
    out.append(("fig7_arc_length_together", figure_arc_length_together(curves, g)))
    panels = [
        (
            pt,
            frame,
            [fit_polynomial(frame["theta_rad"], frame["arc_length"], d) for d in degrees],
            colours[pt],
        )
        for pt, frame in zip(media, sweeps, strict=True)
    ]
    out.append(("fig9_fits", figure_fits(panels, g)))
    return out


def summary_figures(maxima: pd.DataFrame) -> list[tuple[str, Figure]]:
    """Fig. 8 and theta* against beta, with their file stems."""
    return [
        ("fig8_theta_max_vs_exponent", figure_theta_max_vs_exponent(maxima)),
        ("fig10_theta_max_vs_beta", figure_theta_max_vs_beta(maxima)),
    ]
