"""Fig. 12: the arc-length optimum theta*_arc beside the range optimum theta*_range against
the drag number beta, one panel per model."""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.models import FREE_EXPONENT_MODELS
from arcmax.plots.labels import fixed_stem, set_title
from arcmax.plots.maxima_points import exponent_bar, group_colours, pick_evenly, with_drag
from arcmax.plots.reference import (
    REFERENCE_BELOW,
    THETA_RANGE_VACUUM_DEG,
    THETA_VACUUM_DEG,
    reference_theta_max,
)
from arcmax.plots.style import MAX_CURVES, MODEL_COLOURS, RASTERIZE_ABOVE, grid_shape

#: Columns of the range optimum in the maxima table (from the pipeline).
RANGE_COLUMNS = ("range_theta_max_deg",)


def figure_arc_vs_range(maxima: pd.DataFrame) -> Figure:
    """Fig. 12: theta*_arc (solid) and theta*_range (dashed) against beta, a panel per model.

    Power's exponents are one colour each (a colour scale of p when there are more than
    :data:`MAX_CURVES`).  Without the range columns only the arc-length optimum is drawn, and
    the panel says so.
    """
    media = with_drag(maxima)
    has_range = all(c in maxima.columns for c in RANGE_COLUMNS)
    models = [m for m in MODEL_COLOURS if m in set(media["model"])] or ["linear"]
    rows, cols = grid_shape(len(models))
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
    # Once a panel has the engine's curves, every later panel's legend explains the dots.
    referenced = False
    for ax, model in zip(flat, models, strict=False):
        part = media[media["model"] == model]
        groups = list(dict.fromkeys(zip(part["model"], part["p"], strict=True)))
        colours, norm = group_colours(groups)
        ax.axhline(THETA_VACUUM_DEG, color="#444444", ls=":", lw=0.9)
        ax.axhline(THETA_RANGE_VACUUM_DEG, color="#444444", ls=":", lw=0.9)
        referenced = _draw_curves(ax, part, groups, colours, has_range, dense, referenced)
        _panel_legend(fig, ax, model, groups, colours, norm, has_range, referenced)
        ax.set_xscale("log")
        ax.set_title(f"{model} drag" if model != "power" else "power-law drag")
        ax.set_xlabel("drag number β (log scale)")
        ax.set_ylabel("optimal launch angle (degrees)")
        ax.set_ylim(0, 92)
        if media.empty:
            ax.text(
                0.5, 0.5, "no point with drag in this study", ha="center", transform=ax.transAxes
            )
    for ax in flat[len(models) :]:
        ax.set_visible(False)
    set_title(
        fig,
        fixed_stem("fig12"),
        "dotted: vacuum values 56.47° (arc length) and 45° (range)",
    )
    return fig


def _draw_curves(
    ax: Any,
    part: pd.DataFrame,
    groups: list[tuple[str, float]],
    colours: dict,
    has_range: bool,
    dense: bool,
    referenced: bool,
) -> bool:
    """One panel's curves, one (model, p) each: with few betas the engine's curves behind
    the study's dots.  Returns ``referenced``, or True when the engine's curves were drawn."""
    drawn = set(pick_evenly([p for _, p in groups], MAX_CURVES))
    for (m, p), rows_p in part.groupby(["model", "p"], sort=True):
        if p not in drawn:
            continue
        colour = colours[(m, p)]
        line = rows_p.groupby("beta", sort=True)
        if line.ngroups < REFERENCE_BELOW and len(groups) <= MAX_CURVES:
            # Few betas: the engine's curves give the study's points their context.
            for objective, ls in (("arc_length", "-"), ("range", "--")):
                if objective == "range" and not has_range:
                    continue
                curve = reference_theta_max(m, p, objective=objective)
                ax.plot(curve["beta"], curve["theta_max_deg"], ls, color=colour, lw=0.9, alpha=0.6)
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
    return referenced


def _panel_legend(
    fig: Figure,
    ax: Any,
    model: str,
    groups: list[tuple[str, float]],
    colours: dict,
    norm: Normalize | None,
    has_range: bool,
    referenced: bool,
) -> None:
    """A panel's legend (what the lines and dots are, the exponents) or its colour bar of p."""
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
    if model in FREE_EXPONENT_MODELS and norm is None:
        handles += [
            Line2D([], [], ls="-", color=colours[g], label=f"p = {g[1]:g}") for g in groups
        ]
    elif norm is not None:
        exponent_bar(fig, ax, norm)
    ax.legend(handles=handles, loc="best", fontsize=7)
