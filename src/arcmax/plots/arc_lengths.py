"""Arc length against launch angle: the paper's Figures 5 and 6 (one per medium, with the
inset table around the maximum), Figure 7 (every medium together) and Figure 9 (the
polynomial fits and their residuals, in a length unit that suits them)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.ticker import MultipleLocator

from arcmax.figures import medium_title
from arcmax.plots.labels import (
    fixed_stem,
    media_caption,
    medium_name,
    point_caption,
    set_title,
)
from arcmax.plots.style import MODEL_COLOURS, RASTERIZE_ABOVE, grid_shape
from arcmax.study import GridPoint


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
        frame["theta_deg"],
        frame["arc_length"],
        "o",
        ms=3.5,
        color=colour,
        label=f"{medium_name(point.model, point.p)} drag, sweep",
        rasterized=len(frame) > RASTERIZE_ABOVE,
    )
    ax.axvline(
        theta_max_deg,
        color="#555555",
        ls=":",
        lw=1.0,
        label=f"refined maximum θ* = {theta_max_deg:.4f}°",
    )
    ax.set_xlabel("launch angle θ (degrees)")
    ax.set_ylabel(r"arc length $\ell$ (m)")
    ax.set_xlim(0, max(92.0, float(frame["theta_deg"].max()) + 3.0))
    ax.xaxis.set_major_locator(MultipleLocator(15))
    ax.set_ylim(0, float(frame["arc_length"].max()) * 1.12)
    ax.legend(loc="upper left")
    _inset_table(ax, frame)
    set_title(fig, stem, point_caption(point, g), axes=ax)
    return fig


def figure_arc_length_together(
    curves: Sequence[tuple[GridPoint, pd.DataFrame, Any]], g: float
) -> Figure:
    """Fig. 7: the arc length of every medium against launch angle on one axes."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4), layout="constrained")
    for point, frame, colour in curves:
        ax.plot(
            frame["theta_deg"],
            frame["arc_length"],
            "o",
            ms=3.0,
            color=colour,
            label=f"{medium_name(point.model, point.p)} drag",
            rasterized=len(frame) > RASTERIZE_ABOVE,
        )
    ax.set_xlabel("launch angle θ (degrees)")
    ax.set_ylabel(r"arc length $\ell$ (m)")
    ax.set_xlim(left=0)
    ax.xaxis.set_major_locator(MultipleLocator(15))
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower right", ncols=1 + len(curves) // 6)
    set_title(fig, fixed_stem("fig7"), media_caption([pt for pt, _, _ in curves], g), axes=ax)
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
    rows, cols = grid_shape(len(panels))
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
        # The polynomials are fitted in radians (as the paper's); drawn against degrees.
        top.plot(np.degrees(theta), data, "o", ms=3.0, color=colour, label="sweep", zorder=3)
        for j, fit in enumerate(fits):
            style, line_colour = _FIT_STYLES[j % len(_FIT_STYLES)]
            top.plot(
                np.degrees(fine),
                fit(fine),
                style,
                color=line_colour,
                lw=1.2,
                zorder=2,
                label=f"degree {fit.degree}: θ* = {fit.theta_max_deg:.2f}°, "
                f"RMS {format_length(fit.rms_residual)}",
            )
            shown = np.maximum(residuals[i][j], floor) / size
            bottom.plot(np.degrees(theta), shown, style, color=line_colour, lw=1.0)
        top.set_ylabel(r"arc length $\ell$ (m)")
        top.set_ylim(bottom=0)
        top.legend(loc="lower right")
        top.set_title(medium_title(point.medium_label))
        top.tick_params(labelbottom=False)
        bottom.set_xlabel("launch angle θ (degrees)")
        bottom.xaxis.set_major_locator(MultipleLocator(15))
        bottom.set_ylabel(f"|data - fit| ({unit})")
        bottom.set_yscale("log")
        bottom.set_ylim(floor / size / 2, largest / size * 3)
    set_title(
        fig,
        fixed_stem("fig9"),
        "top: sweeps and fits; bottom: |residual|, log scale; "
        + media_caption([pt for pt, *_ in panels], g),
    )
    return fig
