"""Fig. 8 of the paper: the maximising angle theta* against the velocity exponent p, one dot
per grid point, coloured by the drag number beta and shaped by the launch speed."""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.plots.labels import fixed_stem, medium_name, set_title
from arcmax.plots.maxima_points import beta_norm, pick_evenly, rounded, vacuum_theta, with_drag
from arcmax.plots.style import MAX_CURVES, MODEL_COLOURS, RASTERIZE_ABOVE, V0_MARKERS


def figure_theta_max_vs_exponent(maxima: pd.DataFrame) -> Figure:
    """Fig. 8: the maximising angle against the velocity exponent p, one dot per grid point.

    Dots are coloured by ``log10 beta`` (colour bar), shaped by launch speed (a legend, when
    the grid has 2 to 8 speeds).  Lines join only points of one beta held at three or more
    exponents (the study's curves of theta* against p at fixed beta; at most
    :data:`MAX_CURVES` of them, evenly spread in beta); nothing joins points of different
    beta.  Vacuum is the dashed reference line, and a black star at p = 0 when the study
    has vacuum points.  Points of several launch speeds at one (p, beta) coincide, since
    theta* depends on beta alone: each later speed is drawn smaller, inside the earlier.
    """
    fig, ax = plt.subplots(figsize=(7.6, 4.8), layout="constrained")
    media = with_drag(maxima).copy()
    vacuum = maxima[maxima["model"] == "vacuum"]
    theta0 = vacuum_theta(maxima)
    ax.axhline(theta0, color=MODEL_COLOURS["vacuum"], ls="--", lw=0.9, zorder=1)
    norm = beta_norm(media["beta"])
    cmap = plt.get_cmap("viridis")
    handles: list[Line2D] = [
        Line2D(
            [],
            [],
            ls="--",
            marker="*" if len(vacuum) else "",
            ms=10,
            color=MODEL_COLOURS["vacuum"],
            label=f"vacuum (p = 0): {theta0:.4f}°" if len(vacuum) else f"vacuum: {theta0:.4f}°",
        )
    ]
    if len(media):
        _draw_media(fig, ax, media, cmap, norm, handles)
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
    ax.set_xlabel(
        "velocity exponent p of the drag ("
        + ("0 = vacuum, " if len(vacuum) else "")
        + "1 = linear, 2 = quadratic)"
    )
    ax.set_ylabel("maximising angle θ* (degrees)")
    g = float(maxima["g"].iloc[0])
    set_title(fig, fixed_stem("fig8"), f"g = {g:g} m/s$^2$", axes=ax)
    return fig


def _draw_media(
    fig: Figure, ax: Any, media: pd.DataFrame, cmap: Any, norm: Normalize, handles: list
) -> None:
    """The curves of fixed beta, the dots, the colour bar (or beta's legend entry) and the
    media's names; legend entries are appended to ``handles``."""
    media["beta_key"] = rounded(media["beta"])
    per_beta = media.groupby("beta_key")["p"].nunique()
    curve_betas = pick_evenly(list(per_beta[per_beta >= 3].index), MAX_CURVES)
    for beta in curve_betas:
        rows = media[media["beta_key"] == beta].groupby("p", sort=True)["theta_max_deg"]
        line = rows.mean()
        ax.plot(line.index, line.to_numpy(), "-", color=cmap(norm(beta)), lw=1.0, zorder=2)
    if curve_betas:
        handles.append(Line2D([], [], ls="-", color="#555555", label="fixed β (colour)"))
    _scatter_by_speed(ax, media, cmap, norm, handles)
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
                medium_name(r.model, r.p, "{:g}".format),
                (r.p, r.theta_max_deg),
                xytext=(6, 0),
                textcoords="offset points",
                va="center",
                fontsize=8,
            )


def _scatter_by_speed(
    ax: Any, media: pd.DataFrame, cmap: Any, norm: Normalize, handles: list
) -> None:
    """The dots, one marker shape per launch speed when there are 2 to 8 of them."""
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
            s=10 if dense else (90 / (1 + 1.5 * i) if shaped else 36),
            edgecolors="none" if dense else "white",
            linewidths=0.5,
            zorder=3 + 0.01 * i,
            rasterized=dense,
        )
        if shaped:
            handles.append(
                Line2D([], [], ls="", marker=marker, color="#555555", label=f"v$_0$ = {v0:g} m/s")
            )
