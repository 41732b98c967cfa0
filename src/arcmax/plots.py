"""The study's figures: the paper's Figures 2-9, theta* against beta, the theta*(p, beta) map
and the arc-length optimum beside the range optimum.

Each ``figure_*`` function takes tables and returns a :class:`matplotlib.figure.Figure`;
:func:`save_figure` writes it as PNG and PDF, atomically and byte-reproducibly (fixed PDF
creation date and producer, fixed PNG software tag, fixed SVG hash salt).  Titles come from
the figure table, :mod:`arcmax.figures`, which also gives the report its labels and captions.
One colour per model throughout (:data:`MODEL_COLOURS`); the exponents of model ``power`` are
shades of its green.  Multi-panel figures wrap into at most :data:`MAX_COLUMNS` columns.
Summary figures stay readable and fast at 10^5 grid points: no per-point legends, dense
scatters rasterized, at most :data:`MAX_CURVES` curves.  Matplotlib runs on the Agg backend,
set per figure (no global state is changed at import beyond the style of
:data:`RC_PARAMS`); this module is imported only by plotting jobs.
"""

from __future__ import annotations

import math
import os
import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm, Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.figures import figure_label, medium_title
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
#: Most panels in one row of a multi-panel figure.
MAX_COLUMNS = 3
#: Most curves (fixed-beta lines in Fig. 8, exponents in Figs. 10 and 12) drawn one by one;
#: more and they become a colour scale.
MAX_CURVES = 12
#: Above this many points a scatter is rasterized inside the PDF (vector files stay small).
RASTERIZE_ABOVE = 2000
#: The vacuum optimum, degrees: the root of dL/dtheta = 0 for L = sin + cos^2 artanh sin
#: (the paper's 56.4658; arcmax.optimum("vacuum") gives 56.46580...).
THETA_VACUUM_DEG = 56.465797
#: The vacuum range optimum, degrees.
THETA_RANGE_VACUUM_DEG = 45.0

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


def _wrap(text: str, width_in: float, fontsize: float = 10.0) -> str:
    """Wrap each line of ``text`` to fit ``width_in`` inches at ``fontsize`` points."""
    chars = max(24, int(width_in * 72 / (0.52 * fontsize)))
    out = []
    for line in text.split("\n"):
        # Mathtext ($...$) must not be split; keep each $...$ run in one word.
        out.append(
            "\n".join(textwrap.wrap(line, chars, break_long_words=False, break_on_hyphens=False))
        )
    return "\n".join(out)


def _set_title(fig: Figure, stem: str, detail: str = "", axes: Any = None) -> None:
    """The table's label as the title (wrapped to the figure's width), ``detail`` below it."""
    text = figure_label(stem) + (f"\n({detail})" if detail else "")
    width = fig.get_figwidth()
    if axes is not None:
        axes.set_title(_wrap(text, width * 0.9))
    else:
        fig.suptitle(_wrap(text, width * 0.95), fontsize=10)


def _grid_shape(k: int, max_cols: int = MAX_COLUMNS) -> tuple[int, int]:
    """Rows and columns for ``k`` panels, at most ``max_cols`` a row."""
    cols = min(max(k, 1), max_cols)
    return math.ceil(max(k, 1) / cols), cols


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
    stem: str,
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
    stem : str
        The figure's stem, which gives its title (:mod:`arcmax.figures`).
    colour : colour, optional
        Defaults to the model's colour.
    """
    fig, ax = plt.subplots(figsize=(6.4, 4.4), layout="constrained")
    _draw_trajectories(ax, medium, vacuum, point, colour or MODEL_COLOURS[point.model])
    _set_title(fig, stem, f"{point_caption(point, g)}; launch angles labelled", axes=ax)
    return fig


def figure_trajectories_side_by_side(
    media: Sequence[tuple[GridPoint, pd.DataFrame, Any]], vacuum: pd.DataFrame, g: float
) -> Figure:
    """Fig. 4: one panel per medium, each against vacuum, on shared axes (<= 3 a row)."""
    rows, cols = _grid_shape(len(media))
    frames = [vacuum, *(frame for _, frame, _ in media)]
    ymax = 1.12 * max(float(f["y"].max()) for f in frames)
    xmax = max(float(f["x"].max()) for f in frames)
    aspect = min(max(ymax / xmax, 0.3), 1.5) if xmax > 0 else 0.75  # equal axes: panel shape
    width = max(4.4 * cols, 6.0)
    panel = (width / cols - 0.75) * aspect  # an equal-aspect panel's height, inches
    fig, axes = plt.subplots(
        rows,
        cols,
        figsize=(width, (panel + 0.95) * rows + 0.65),
        sharex=True,
        sharey=True,
        layout="constrained",
        squeeze=False,
    )
    flat = axes.ravel()
    for ax, (point, frame, colour) in zip(flat, media, strict=False):
        _draw_trajectories(ax, frame, vacuum, point, colour)
        ax.set_title(medium_title(point.medium_label))
    for ax in flat[len(media) :]:
        ax.set_visible(False)
    for i, ax in enumerate(flat[: len(media)]):
        below = i + cols < len(media)  # another panel under this one: no x label here
        if below:
            ax.set_xlabel("")
        if i % cols:
            ax.set_ylabel("")
    _set_title(fig, "fig4_trajectories_side_by_side", point_caption(media[0][0], g))
    return fig


# --- arc length against angle: Figs. 5, 6, 7, 9 -------------------------------------------------


def _inset_table(ax: Any, frame: pd.DataFrame, rows_each_side: int = 2) -> None:
    """The rows around the grid maximum, as the paper's inset (theta in rad, arc length)."""
    k = int(frame["arc_length"].to_numpy().argmax())
    lo, hi = max(k - rows_each_side, 0), min(k + rows_each_side + 1, len(frame))
    part = frame.iloc[lo:hi]
    cells = [
        [f"{r.theta_rad:.5f}", f"{r.theta_deg:.2f}", f"{r.arc_length:.6g}"]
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
    stem: str,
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
    stem, colour
        The figure's stem (its title) and colour (default: the model's).
    """
    colour = colour or MODEL_COLOURS[point.model]
    fig, ax = plt.subplots(figsize=(6.4, 4.6), layout="constrained")
    ax.plot(
        frame["theta_rad"],
        frame["arc_length"],
        "o",
        ms=3.5,
        color=colour,
        label=f"{medium_name(point)} drag, sweep",
        rasterized=len(frame) > RASTERIZE_ABOVE,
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
    _set_title(fig, stem, point_caption(point, g), axes=ax)
    return fig


def figure_arc_length_together(
    curves: Sequence[tuple[GridPoint, pd.DataFrame, Any]], g: float
) -> Figure:
    """Fig. 7: the arc length of every medium against launch angle on one axes."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4), layout="constrained")
    for point, frame, colour in curves:
        ax.plot(
            frame["theta_rad"],
            frame["arc_length"],
            "o",
            ms=3.0,
            color=colour,
            label=f"{medium_name(point)} drag",
            rasterized=len(frame) > RASTERIZE_ABOVE,
        )
    ax.set_xlabel("launch angle θ (rad)")
    ax.set_ylabel(r"arc length $\ell$ (m)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower right", ncols=1 + len(curves) // 6)
    _set_title(fig, "fig7_arc_length_together", point_caption(curves[0][0], g), axes=ax)
    return fig


#: Line style and colour of each fitted degree, in order (the paper draws its cubic black dashed).
_FIT_STYLES = (("--", "black"), ("-.", "#2b6cb0"), ("-", "#dd8a0b"), (":", "#555555"))

#: Length units for residuals: (name, metres).
_LENGTH_UNITS = (("km", 1e3), ("m", 1.0), ("mm", 1e-3), ("µm", 1e-6), ("nm", 1e-9), ("pm", 1e-12))


def length_unit(value_m: float) -> tuple[str, float]:
    """The unit in which ``value_m`` (metres) reads as 1 to 1000: ``("mm", 1e-3)`` for 0.03."""
    value = abs(float(value_m))
    for name, size in _LENGTH_UNITS:
        if value >= size:
            return name, size
    return _LENGTH_UNITS[-1]


def format_length(value_m: float) -> str:
    """``0.31 m``, ``4.2 mm``, ``17 µm``: a length in the unit that suits it, no e-notation."""
    if value_m == 0.0:
        return "0 m"
    name, size = length_unit(value_m)
    scaled = value_m / size
    text = f"{scaled:.0f}" if abs(scaled) >= 100 else f"{scaled:.2g}"
    return f"{text} {name}"


def figure_fits(
    panels: Sequence[tuple[GridPoint, pd.DataFrame, Sequence[Any], Any]], g: float
) -> Figure:
    """Fig. 9: each sweep with each fitted polynomial, and the residuals below it.

    One panel pair per medium, at most :data:`MAX_COLUMNS` a row.  The residual axis is
    logarithmic, its unit (m, mm, µm, ...) and range set by the data: from the largest
    residual down to the smallest non-zero one (no lower than 1e-13 of the largest, where
    double precision ends).

    Parameters
    ----------
    panels : sequence of (GridPoint, DataFrame, fits, colour)
        A medium, its sweep, its :class:`arcmax.fit.PolynomialFit` objects and its colour.
    g : float
        Gravity, m/s^2.
    """
    rows, cols = _grid_shape(len(panels))
    residuals = []
    for _, frame, fits, _ in panels:
        theta = frame["theta_rad"].to_numpy()
        data = frame["arc_length"].to_numpy()
        residuals.append([np.abs(data - fit(theta)) for fit in fits])
    largest = max((float(r.max()) for rs in residuals for r in rs), default=1.0) or 1.0
    positive = [float(r[r > 0].min()) for rs in residuals for r in rs if np.any(r > 0)]
    floor = max(min(positive, default=largest * 1e-13), largest * 1e-13)
    unit, size = length_unit(largest)

    fig = plt.figure(figsize=(max(5.0 * cols, 6.4), 5.2 * rows + 0.8), layout="constrained")
    grid = fig.add_gridspec(2 * rows, cols, height_ratios=[3, 1.6] * rows)
    for i, (point, frame, fits, colour) in enumerate(panels):
        r, c = divmod(i, cols)
        top = fig.add_subplot(grid[2 * r, c])
        bottom = fig.add_subplot(grid[2 * r + 1, c], sharex=top)
        theta = frame["theta_rad"].to_numpy()
        data = frame["arc_length"].to_numpy()
        fine = np.linspace(theta.min(), theta.max(), 400)
        top.plot(theta, data, "o", ms=3.0, color=colour, label="sweep", zorder=3)
        for j, fit in enumerate(fits):
            style, line_colour = _FIT_STYLES[j % len(_FIT_STYLES)]
            top.plot(
                fine,
                fit(fine),
                style,
                color=line_colour,
                lw=1.2,
                zorder=2,
                label=f"degree {fit.degree}: θ* = {fit.theta_max_deg:.2f}°, "
                f"RMS {format_length(fit.rms_residual)}",
            )
            shown = np.maximum(residuals[i][j], floor) / size
            bottom.plot(theta, shown, style, color=line_colour, lw=1.0)
        top.set_ylabel(r"arc length $\ell$ (m)")
        top.set_ylim(bottom=0)
        top.legend(loc="lower right")
        top.set_title(medium_title(point.medium_label))
        top.tick_params(labelbottom=False)
        bottom.set_xlabel("launch angle θ (rad)")
        bottom.set_ylabel(f"|data - fit| ({unit})")
        bottom.set_yscale("log")
        bottom.set_ylim(floor / size / 2, largest / size * 3)
    _set_title(
        fig,
        "fig9_fits",
        f"top: sweeps and fits; bottom: |residual|, log scale; {point_caption(panels[0][0], g)}",
    )
    return fig


# --- summaries: Figs. 8, 10, 11, 12 -------------------------------------------------------------


def _rounded(values: Any, digits: int = 12) -> np.ndarray:
    """Values rounded to ``digits`` significant digits, to group equal betas (12, as
    :func:`arcmax.study.canonical_number` spells grid values)."""
    arr = np.asarray(values, dtype=float)
    with np.errstate(divide="ignore"):
        scale = np.where(arr > 0, 10.0 ** (digits - 1 - np.floor(np.log10(np.abs(arr)))), 1.0)
    return np.round(arr * scale) / scale


def _pick_evenly(values: Sequence[float], k: int) -> list[float]:
    """At most ``k`` of the sorted ``values``, evenly spread by rank, the ends included."""
    values = sorted(values)
    if len(values) <= k:
        return values
    idx = np.unique(np.round(np.linspace(0, len(values) - 1, k)).astype(int))
    return [values[i] for i in idx]


def _beta_norm(betas: Any) -> Normalize:
    positive = np.asarray(betas, dtype=float)
    positive = positive[positive > 0]
    if positive.size == 0:
        return LogNorm(1e-3, 1e3)
    lo, hi = float(positive.min()), float(positive.max())
    if lo == hi:
        lo, hi = lo / 10, hi * 10
    return LogNorm(lo, hi)


def _vacuum_theta(maxima: pd.DataFrame) -> float:
    vacuum = maxima[maxima["model"] == "vacuum"]
    return float(vacuum["theta_max_deg"].iloc[0]) if len(vacuum) else THETA_VACUUM_DEG


def figure_theta_max_vs_exponent(maxima: pd.DataFrame) -> Figure:
    """Fig. 8: the maximising angle against the velocity exponent p, one dot per grid point.

    Dots are coloured by ``log10 beta`` (colour bar), shaped by launch speed (a legend, when
    the grid has 2 to 8 speeds).  Lines join only points of one beta held at three or more
    exponents (the study's curves of theta* against p at fixed beta; at most
    :data:`MAX_CURVES` of them, evenly spread in beta); nothing joins points of different
    beta.  Vacuum (p = 0) is a black star and the dashed reference line.
    """
    fig, ax = plt.subplots(figsize=(7.6, 4.8), layout="constrained")
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)].copy()
    theta0 = _vacuum_theta(maxima)
    ax.axhline(theta0, color=MODEL_COLOURS["vacuum"], ls="--", lw=0.9, zorder=1)
    norm = _beta_norm(media["beta"])
    cmap = plt.get_cmap("viridis")
    handles: list[Line2D] = [
        Line2D(
            [],
            [],
            ls="--",
            marker="*",
            ms=10,
            color=MODEL_COLOURS["vacuum"],
            label=f"vacuum (p = 0): {theta0:.4f}°",
        )
    ]
    if len(media):
        media["beta_key"] = _rounded(media["beta"])
        per_beta = media.groupby("beta_key")["p"].nunique()
        curve_betas = _pick_evenly(list(per_beta[per_beta >= 3].index), MAX_CURVES)
        for beta in curve_betas:
            rows = media[media["beta_key"] == beta].groupby("p", sort=True)["theta_max_deg"]
            line = rows.mean()
            ax.plot(line.index, line.to_numpy(), "-", color=cmap(norm(beta)), lw=1.0, zorder=2)
        if curve_betas:
            handles.append(Line2D([], [], ls="-", color="#555555", label="fixed β (colour)"))
        v0s = sorted(set(media["v0"]))
        shaped = 1 < len(v0s) <= len(V0_MARKERS)
        dense = len(media) > RASTERIZE_ABOVE
        for i, v0 in enumerate(v0s if shaped else [None]):
            part = media if v0 is None else media[media["v0"] == v0]
            # Points that coincide on the plot (same p, beta, hence theta*) are drawn once.
            part = part.drop_duplicates(["p", "beta_key"]) if dense else part
            marker = V0_MARKERS[i] if shaped else "o"
            ax.scatter(
                part["p"],
                part["theta_max_deg"],
                c=part["beta"],
                cmap=cmap,
                norm=norm,
                marker=marker,
                s=10 if dense else 36,
                edgecolors="none" if dense else "white",
                linewidths=0.5,
                zorder=3,
                rasterized=dense,
            )
            if shaped:
                handles.append(
                    Line2D(
                        [], [], ls="", marker=marker, color="#555555", label=f"v$_0$ = {v0:g} m/s"
                    )
                )
        single = media["beta_key"].nunique() == 1
        if single:  # one beta: a legend entry, not a colour bar
            beta = float(media["beta"].iloc[0])
            handles.append(
                Line2D([], [], ls="", marker="o", color=cmap(norm(beta)), label=f"β = {beta:g}")
            )
        else:
            bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, pad=0.01)
            bar.set_label("drag number β = n v$_0^p$ / g (log scale)")
        named = media.groupby(["model", "p"]).ngroups == len(media) <= MAX_CURVES
        if named:  # one point per medium: name each, as the paper does (room on the right)
            ax.set_xlim(-0.15, float(media["p"].max()) * 1.12 + 0.2)
            for r in media.itertuples():
                ax.annotate(
                    _group_name(r.model, r.p),
                    (r.p, r.theta_max_deg),
                    xytext=(6, 0),
                    textcoords="offset points",
                    va="center",
                    fontsize=8,
                )
    vacuum = maxima[maxima["model"] == "vacuum"]
    if len(vacuum):
        ax.plot(
            np.zeros(len(vacuum)),
            vacuum["theta_max_deg"],
            "*",
            color=MODEL_COLOURS["vacuum"],
            ms=10,
            zorder=4,
        )
    ax.legend(handles=handles, loc="best", fontsize=8)
    ax.set_xlabel("velocity exponent p of the drag (0 = vacuum, 1 = linear, 2 = quadratic)")
    ax.set_ylabel("maximising angle θ* (degrees)")
    g = float(maxima["g"].iloc[0])
    _set_title(fig, "fig8_theta_max_vs_exponent", f"g = {g:g} m/s$^2$", axes=ax)
    return fig


#: Betas of the engine's reference curves in Fig. 10: 1e-3 to 1e3, 8 a decade.
_REFERENCE_BETAS = 10.0 ** np.linspace(-3.0, 3.0, 49)
#: Studies with at most this many betas per (model, p) get the engine's reference curves.
_REFERENCE_BELOW = 5


def reference_theta_max(
    model: str, p: float, betas: Any = _REFERENCE_BETAS, objective: str = "arc_length"
) -> pd.DataFrame:
    """The engine's theta*(beta) for one model at unit ``v0`` and ``g`` (``n = beta``).

    ``objective`` is ``"arc_length"`` or ``"range"`` (:func:`arcmax.api.optima`).  Returns a
    table with ``beta`` and ``theta_max_deg``; betas the engine refuses or cannot solve are
    left out (and printed), never filled in.
    """
    betas = np.asarray(betas, dtype=float)
    key = (model, float(p), objective, betas.tobytes())
    if key not in _REFERENCE_CACHE:  # Figs. 10 and 12 draw the same arc-length curves
        _REFERENCE_CACHE[key] = _reference_theta_max(model, p, betas, objective)
    return _REFERENCE_CACHE[key].copy()


#: The reference curves computed in this process, by (model, p, objective, betas).
_REFERENCE_CACHE: dict[tuple, pd.DataFrame] = {}


def _reference_theta_max(model: str, p: float, betas: np.ndarray, objective: str) -> pd.DataFrame:
    from arcmax.api import optima

    kwargs: dict[str, Any] = {"p": p} if model == "power" else {}
    try:
        out = optima(model, n=betas, v0=1.0, g=1.0, objective=objective, **kwargs)
        return pd.DataFrame({"beta": betas, "theta_max_deg": out["theta_max_deg"]})
    except (ValueError, RuntimeError):  # one bad beta: solve them one by one
        rows = []
        for beta in betas:
            try:
                one = optima(model, n=[beta], v0=1.0, g=1.0, objective=objective, **kwargs)
                rows.append((beta, float(one["theta_max_deg"][0])))
            except (ValueError, RuntimeError) as err:
                print(f"reference curve {model} p = {p:g}: beta = {beta:.3g} left out: {err}")
        return pd.DataFrame(rows, columns=["beta", "theta_max_deg"])


def _group_colours(groups: Sequence[tuple[str, float]]) -> tuple[dict, Normalize | None]:
    """Colours of (model, p) groups: model colours, or a colour scale of p when many."""
    if len(groups) <= MAX_CURVES:
        ps = sorted({p for m, p in groups if m == "power"})
        return {(m, p): model_colour(m, p, ps) for m, p in groups}, None
    norm = Normalize(min(p for _, p in groups), max(p for _, p in groups))
    cmap = plt.get_cmap("plasma")
    return {(m, p): cmap(norm(p)) for m, p in groups}, norm


def _group_name(model: str, p: float) -> str:
    return f"power p = {p:g}" if model == "power" else model


def figure_theta_max_vs_beta(maxima: pd.DataFrame) -> Figure:
    """Fig. 10: theta* against beta = n v0^p / g on a log axis, one colour per model (and p).

    Every (n, v0) of a model falls on one curve: theta* depends on beta alone.  Markers are
    the study's points (shape: launch speed).  Where a (model, p) has fewer than
    ``_REFERENCE_BELOW`` betas, a thin line shows the engine's theta*(beta) over 1e-3..1e3 so
    that the points have their context; with more, the study's own points are joined.
    With more than :data:`MAX_CURVES` groups the colour is a scale of p (colour bar).
    """
    fig, ax = plt.subplots(figsize=(7.6, 4.8), layout="constrained")
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)]
    theta0 = _vacuum_theta(maxima)
    handles = [
        Line2D(
            [], [], ls="--", color=MODEL_COLOURS["vacuum"], label=f"vacuum (β = 0): {theta0:.4f}°"
        )
    ]
    ax.axhline(theta0, color=MODEL_COLOURS["vacuum"], ls="--", lw=1.0)
    groups = list(dict.fromkeys(zip(media["model"], media["p"], strict=True)))
    colours, norm = _group_colours(groups)
    v0s = sorted(set(media["v0"]))
    shaped = 1 < len(v0s) <= len(V0_MARKERS)
    dense = len(media) > RASTERIZE_ABOVE
    referenced = False
    joined = set(_pick_evenly(range(len(groups)), MAX_CURVES))
    for k, ((model, p), rows) in enumerate(media.groupby(["model", "p"], sort=False)):
        colour = colours[(model, p)]
        rows = rows.sort_values("beta")
        few = rows["beta"].nunique() < _REFERENCE_BELOW
        if few and len(groups) <= MAX_CURVES:
            curve = reference_theta_max(model, p)
            ax.plot(curve["beta"], curve["theta_max_deg"], "-", color=colour, lw=0.9, alpha=0.7)
            referenced = True
        elif not few and k in joined:
            line = rows.groupby("beta", sort=True)["theta_max_deg"].mean()
            ax.plot(line.index, line.to_numpy(), "-", color=colour, lw=1.0, alpha=0.8)
        for i, v0 in enumerate(v0s if shaped else [None]):
            part = rows if v0 is None else rows[rows["v0"] == v0]
            if dense:  # one marker per distinct (beta, theta*), drawn as a fast marker line
                part = part.assign(key=_rounded(part["beta"])).drop_duplicates("key")
            ax.plot(
                part["beta"],
                part["theta_max_deg"],
                ls="",
                marker=V0_MARKERS[i] if shaped else "o",
                mfc="none",
                mec=colour,
                ms=3.5 if dense else 6.5,
                mew=0.8 if dense else 1.1,
                zorder=3,
                rasterized=dense,
            )
        if norm is None:
            handles.append(
                Line2D(
                    [],
                    [],
                    ls="",
                    marker="o",
                    mfc="none",
                    color=colour,
                    label=_group_name(model, p),
                )
            )
    if referenced:
        handles.append(Line2D([], [], ls="-", lw=0.9, color="#777777", label="engine θ*(β)"))
    if shaped:
        handles += [
            Line2D(
                [],
                [],
                ls="",
                marker=V0_MARKERS[i],
                mfc="none",
                color="#555555",
                label=f"v$_0$ = {v0:g} m/s",
            )
            for i, v0 in enumerate(v0s)
        ]
    if norm is not None:
        bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="plasma"), ax=ax, pad=0.01)
        bar.set_label("velocity exponent p")
    if len(media) or referenced:
        ax.set_xscale("log")
    ax.legend(handles=handles, loc="upper left", fontsize=8, ncols=1 + len(handles) // 9)
    ax.set_xlabel("drag number β = n v$_0^p$ / g (dimensionless, log scale)")
    ax.set_ylabel("maximising angle θ* (degrees)")
    _set_title(fig, "fig10_theta_max_vs_beta", "every (n, v$_0$) of a model on one curve", axes=ax)
    return fig


def map_applicable(maxima: pd.DataFrame) -> bool:
    """Fig. 11 needs at least 3 distinct p and 3 distinct beta > 0 among the points with drag."""
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)]
    return (
        media["p"].nunique() >= 3
        and _rounded(media["beta"]).size
        and (np.unique(_rounded(media["beta"])).size >= 3)
    )


def figure_theta_max_map(maxima: pd.DataFrame) -> Figure:
    """Fig. 11: theta* over (p, log10 beta) as a colour map with labelled contours.

    The points with drag are averaged per (p, beta) (theta* depends on nothing else); on a
    full rectangular grid the map is drawn with :func:`~matplotlib.axes.Axes.contourf`,
    otherwise by linear interpolation on a Delaunay triangulation.  The contour at the vacuum
    optimum (56.4658 degrees) is drawn bold and labelled; dashed lines mark p = 1 and p = 2.
    """
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)].copy()
    media["beta_key"] = _rounded(media["beta"])
    cell = media.groupby(["p", "beta_key"], sort=True)["theta_max_deg"].mean().reset_index()
    ps, betas = np.unique(cell["p"]), np.unique(cell["beta_key"])
    x, y, z = cell["p"].to_numpy(), np.log10(cell["beta_key"].to_numpy()), cell["theta_max_deg"]
    theta0 = _vacuum_theta(maxima)
    fig, ax = plt.subplots(figsize=(7.6, 5.2), layout="constrained")
    lo, hi = float(z.min()), float(z.max())
    step = next(s for s in (0.25, 0.5, 1, 2, 5, 10) if (hi - lo) / s <= 20)
    levels = np.arange(math.floor(lo / step) * step, hi + step, step)
    if len(levels) < 2:
        levels = np.linspace(lo - 0.5, hi + 0.5, 3)
    regular = len(cell) == len(ps) * len(betas)
    if regular:
        grid = cell.pivot(index="beta_key", columns="p", values="theta_max_deg")
        gx, gy = np.meshgrid(grid.columns.to_numpy(), np.log10(grid.index.to_numpy()))
        filled = ax.contourf(gx, gy, grid.to_numpy(), levels=levels, cmap="viridis")
        lines = ax.contour(gx, gy, grid.to_numpy(), levels=levels, colors="k", linewidths=0.4)
        vac = ax.contour(gx, gy, grid.to_numpy(), levels=[theta0], colors="white", linewidths=2.0)
        below = ax.contourf(
            gx, gy, grid.to_numpy(), levels=[-1.0, theta0], colors="none", hatches=["////"]
        )
    else:
        filled = ax.tricontourf(x, y, z, levels=levels, cmap="viridis")
        lines = ax.tricontour(x, y, z, levels=levels, colors="k", linewidths=0.4)
        vac = ax.tricontour(x, y, z, levels=[theta0], colors="white", linewidths=2.0)
        below = ax.tricontourf(x, y, z, levels=[-1.0, theta0], colors="none", hatches=["////"])
    if not regular or len(cell) <= 400:
        ax.plot(x, y, ".", color="k", ms=2, alpha=0.5, rasterized=len(cell) > RASTERIZE_ABOVE)
    filled.set_rasterized(True)
    if below.allsegs and any(len(seg) for seg in below.allsegs):
        from matplotlib.patches import Patch

        ax.legend(
            handles=[
                Patch(facecolor="none", edgecolor="k", hatch="////", label="θ* below vacuum")
            ],
            loc="lower right",
            fontsize=8,
        )
    ax.clabel(lines, lines.levels[:: max(1, len(lines.levels) // 8)], fmt="%g°", fontsize=7)
    if vac.allsegs and any(len(s) for s in vac.allsegs):
        ax.clabel(vac, fmt=f"vacuum {theta0:.4f}°", fontsize=8, colors="white")
    for p_line, name in ((1.0, "linear, p = 1"), (2.0, "quadratic, p = 2")):
        if ps.min() <= p_line <= ps.max():
            ax.axvline(p_line, color="white", ls="--", lw=1.0)
            ax.annotate(
                name,
                (p_line, 1.0),
                xycoords=("data", "axes fraction"),
                xytext=(3, -3),
                textcoords="offset points",
                ha="left",
                va="top",
                fontsize=8,
                color="white",
                rotation=90,
            )
    bar = fig.colorbar(filled, ax=ax, pad=0.01)
    bar.set_label("maximising angle θ* (degrees)")
    bar.ax.axhline(theta0, color="white", lw=2.0)
    ax.set_xlabel("velocity exponent p of the drag")
    ax.set_ylabel("log$_{10}$ β  (β = n v$_0^p$ / g)")
    ax.grid(False)
    _set_title(
        fig,
        "fig11_theta_max_map",
        f"{len(cell)} (p, β) points; white: the vacuum value {theta0:.4f}°",
        axes=ax,
    )
    return fig


#: Columns of the range optimum in the maxima table (from the pipeline).
RANGE_COLUMNS = ("range_theta_max_deg",)


def figure_arc_vs_range(maxima: pd.DataFrame) -> Figure:
    """Fig. 12: theta*_arc (solid) and theta*_range (dashed) against beta, a panel per model.

    Power's exponents are one colour each (a colour scale of p when there are more than
    :data:`MAX_CURVES`).  Without the range columns only the arc-length optimum is drawn, and
    the panel says so.
    """
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)]
    has_range = all(c in maxima.columns for c in RANGE_COLUMNS)
    models = [m for m in MODEL_COLOURS if m in set(media["model"])] or ["linear"]
    empty = media.empty
    rows, cols = _grid_shape(len(models))
    fig, axes = plt.subplots(
        rows,
        cols,
        figsize=(max(4.8 * cols, 6.4), 3.9 * rows + 0.8),
        sharey=True,
        layout="constrained",
        squeeze=False,
    )
    flat = axes.ravel()
    dense = len(media) > RASTERIZE_ABOVE
    referenced = False
    for ax, model in zip(flat, models, strict=False):
        part = media[media["model"] == model]
        groups = list(dict.fromkeys(zip(part["model"], part["p"], strict=True)))
        colours, norm = _group_colours(groups)
        ax.axhline(THETA_VACUUM_DEG, color="#444444", ls=":", lw=0.9)
        ax.axhline(THETA_RANGE_VACUUM_DEG, color="#444444", ls=":", lw=0.9)
        drawn = set(_pick_evenly([p for _, p in groups], MAX_CURVES))
        for (m, p), rows_p in part.groupby(["model", "p"], sort=True):
            if p not in drawn:
                continue
            colour = colours[(m, p)]
            line = rows_p.groupby("beta", sort=True)
            if line.ngroups < _REFERENCE_BELOW and len(groups) <= MAX_CURVES:
                # Few betas: the engine's curves give the study's points their context.
                for objective, ls in (("arc_length", "-"), ("range", "--")):
                    if objective == "range" and not has_range:
                        continue
                    curve = reference_theta_max(m, p, objective=objective)
                    ax.plot(
                        curve["beta"], curve["theta_max_deg"], ls, color=colour, lw=0.9, alpha=0.6
                    )
                referenced = True
                style = "o"
            else:
                style = "-o" if line.ngroups < 30 else "-"
            arc = line["theta_max_deg"].mean()
            ax.plot(arc.index, arc.to_numpy(), style, color=colour, ms=3, lw=1.2, rasterized=dense)
            if has_range:
                rng = line["range_theta_max_deg"].mean()
                ax.plot(
                    rng.index,
                    rng.to_numpy(),
                    style.replace("-", "--"),
                    color=colour,
                    ms=3,
                    lw=1.2,
                    mfc="none",
                    rasterized=dense,
                )
        dots = "o" if referenced else None
        handles = [
            Line2D(
                [], [], ls="-", marker=dots, color="#333333", label="arc-length optimum θ*$_{arc}$"
            ),
        ]
        if has_range:
            handles.append(
                Line2D(
                    [],
                    [],
                    ls="--",
                    marker=dots,
                    mfc="none",
                    color="#333333",
                    label="range optimum θ*$_{range}$",
                )
            )
        if referenced:
            handles.append(Line2D([], [], ls="", label="dots: this study; lines: the engine"))
        if not has_range:
            handles.append(Line2D([], [], ls="", label="(no range optimum in this table)"))
        if model == "power" and norm is None:
            handles += [
                Line2D([], [], ls="-", color=colours[g], label=f"p = {g[1]:g}") for g in groups
            ]
        elif norm is not None:
            bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="plasma"), ax=ax, pad=0.01)
            bar.set_label("velocity exponent p")
        ax.legend(handles=handles, loc="best", fontsize=7)
        ax.set_xscale("log")
        ax.set_title(f"{model} drag" if model != "power" else "power-law drag")
        ax.set_xlabel("drag number β (log scale)")
        ax.set_ylabel("optimal launch angle (degrees)")
        ax.set_ylim(0, 92)
        if empty:
            ax.text(
                0.5, 0.5, "no point with drag in this study", ha="center", transform=ax.transAxes
            )
    for ax in flat[len(models) :]:
        ax.set_visible(False)
    _set_title(
        fig,
        "fig12_arc_vs_range",
        "dotted: vacuum values 56.47° (arc length) and 45° (range)",
    )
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
        try:
            frame = trajectory(theta_rad=theta, samples=samples, **pt.engine_kwargs(g))
        except RuntimeError as err:  # a path too stiff to sample: drawn empty, and said
            print(f"arcmax: warning: trajectories of {pt.partition} not drawn: {err}")
            frame = vacuum.assign(x=np.nan, y=np.nan)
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
        out.append((stem, figure_trajectories(paths[pt], vacuum, pt, g, stem, colours[pt])))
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
        fig = figure_arc_length(frame, pt, g, float(best["theta_max_deg"]), stem, colours[pt])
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


#: The summary figures: stem -> (builder, applicable to a maxima table?).
SUMMARY_FIGURES = {
    "fig8_theta_max_vs_exponent": (figure_theta_max_vs_exponent, lambda m: True),
    "fig10_theta_max_vs_beta": (figure_theta_max_vs_beta, lambda m: True),
    "fig11_theta_max_map": (figure_theta_max_map, map_applicable),
    "fig12_arc_vs_range": (figure_arc_vs_range, lambda m: True),
}

#: Why a summary figure may not apply, for the placeholder drawn when one is asked for anyway.
_NOT_APPLICABLE = {
    "fig11_theta_max_map": "the map needs at least 3 distinct exponents p and 3 distinct "
    "drag numbers beta > 0 among the points with drag",
}


def figure_placeholder(stem: str, reason: str) -> Figure:
    """A figure that says, under its title, why it has nothing to draw for this study."""
    fig, ax = plt.subplots(figsize=(6.4, 2.6), layout="constrained")
    ax.axis("off")
    ax.text(
        0.5,
        0.5,
        _wrap(f"Not drawn for this study: {reason}.", 5.5),
        ha="center",
        va="center",
        transform=ax.transAxes,
    )
    _set_title(fig, stem, axes=ax)
    return fig


def summary_figures(
    maxima: pd.DataFrame, stems: Sequence[str] | None = None
) -> list[tuple[str, Figure]]:
    """The summary figures of a maxima table, with their file stems.

    Parameters
    ----------
    maxima : pandas.DataFrame
        The maxima table (``model, n, v0, g, p, beta, theta_max_deg, ...``; the range
        columns ``range_theta_max_deg`` etc. when the study has them).
    stems : sequence of str, optional
        Exactly the figures to draw (keys of :data:`SUMMARY_FIGURES`); ``None`` draws every
        one that applies to the table (Fig. 11 needs >= 3 distinct p and beta).

    Raises
    ------
    ValueError
        For an unknown stem.  A stem asked for that the table cannot support (Fig. 11 with
        fewer than 3 distinct p or beta) gives a placeholder figure saying why, and a log line.
    """
    if stems is None:
        chosen = [s for s, (_, ok) in SUMMARY_FIGURES.items() if ok(maxima)]
    else:
        chosen = list(stems)
        for stem in chosen:
            if stem not in SUMMARY_FIGURES:
                raise ValueError(
                    f"summary figure {stem!r} is unknown; known: {', '.join(SUMMARY_FIGURES)}"
                )
    out = []
    for stem in chosen:
        builder, applies = SUMMARY_FIGURES[stem]
        if applies(maxima):
            out.append((stem, builder(maxima)))
        else:  # asked for, but the table cannot support it: say so in the figure and the log
            reason = _NOT_APPLICABLE[stem]
            print(f"{stem}: not drawn: {reason}")
            out.append((stem, figure_placeholder(stem, reason)))
    return out


# --- the maxima table for the report -------------------------------------------------------------

#: Most rows the report's HTML table shows; the full table is maxima.parquet / maxima.csv.
HTML_MAX_ROWS = 1000

#: Units of the maxima columns that :data:`arcmax.datasets.UNITS` does not list.
_EXTRA_UNITS = {
    "range_theta_max_deg": "degrees",
    "range_theta_max_uncertainty_deg": "degrees",
    "range_max": "m",
}


def column_unit(name: str) -> str:
    """The unit of a maxima column, short: ``degrees``, ``m``, ``s``, ``-``."""
    from arcmax.datasets import UNITS

    if name.startswith("fit_d") and name.endswith("_theta_max_deg"):
        return "degrees"
    unit = _EXTRA_UNITS.get(name) or UNITS.get(name, "-")
    if name == "n":
        return "SI (1/s linear, 1/m quadratic)"
    return unit.split(" (")[0]


def maxima_html(maxima: pd.DataFrame, title: str = "Maxima") -> str:
    """The maxima table as a standalone HTML page: one header row of names, one of units.

    Numbers keep 10 significant digits.  At most :data:`HTML_MAX_ROWS` rows are shown, and
    the page says so when the table is longer.
    """
    import html

    shown = maxima.head(HTML_MAX_ROWS)

    def cell(value: Any) -> str:
        if isinstance(value, float | np.floating):
            return "" if not np.isfinite(value) and np.isnan(value) else f"{float(value):.10g}"
        return html.escape(str(value))

    head = "".join(f"<th>{html.escape(c)}</th>" for c in shown.columns)
    units = "".join(f"<th class='unit'>{html.escape(column_unit(c))}</th>" for c in shown.columns)
    body = "\n".join(
        "<tr>" + "".join(f"<td>{cell(v)}</td>" for v in row) + "</tr>"
        for row in shown.itertuples(index=False)
    )
    note = (
        f"<p>The first {len(shown)} of {len(maxima)} rows; the whole table is "
        "<code>maxima.parquet</code> and <code>maxima.csv</code>.</p>"
        if len(shown) < len(maxima)
        else f"<p>{len(maxima)} rows, as in <code>maxima.parquet</code> and "
        "<code>maxima.csv</code>.</p>"
    )
    style = (
        "body{font-family:sans-serif;font-size:13px;margin:8px}"
        "table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:2px 6px;"
        "text-align:right;white-space:nowrap}th{background:#f0f0f0;position:sticky;top:0}"
        "th.unit{font-weight:normal;font-style:italic;top:1.6em}td:first-child{text-align:left}"
    )
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{style}</style></head><body>\n"
        f"<h3>{html.escape(title)}</h3>{note}\n<table id='maxima'>\n"
        f"<thead><tr>{head}</tr>\n<tr>{units}</tr></thead>\n<tbody>\n{body}\n</tbody></table>"
        "\n</body></html>\n"
    )
