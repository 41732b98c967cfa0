"""Fig. 10: the maximising angle theta* against the drag number beta = n v0^p / g, one colour
per model (and exponent), with the strong-drag limit theta_inf(p) where it is below 90°."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.core.limit import P_MIN as LIMIT_P_MIN
from arcmax.models import FREE_EXPONENT_MODELS
from arcmax.plots.labels import fixed_stem, medium_name, set_title
from arcmax.plots.maxima_points import (
    exponent_bar,
    group_colours,
    pick_evenly,
    rounded,
    vacuum_theta,
    with_drag,
)
from arcmax.plots.reference import REFERENCE_BELOW, reference_theta_max
from arcmax.plots.style import MAX_CURVES, MODEL_COLOURS, RASTERIZE_ABOVE, V0_MARKERS

#: The exponents ``p`` for which Fig. 10 draws the strong-drag limit: those of the limit
#: problem (:mod:`arcmax.core.limit`), at most :data:`MAX_CURVES` of them (~0.1 s each).
LIMIT_P_RANGE = (LIMIT_P_MIN, 4.0)


def figure_theta_max_vs_beta(maxima: pd.DataFrame) -> Figure:
    """Fig. 10: theta* against beta = n v0^p / g on a log axis, one colour per model (and p).

    Every (n, v0) of a model falls on one curve: theta* depends on beta alone.  Markers are
    the study's points (shape: launch speed).  Where a (model, p) has fewer than
    ``REFERENCE_BELOW`` betas, a thin line shows the engine's theta*(beta) over 1e-3..1e3 so
    that the points have their context (for at most :data:`MAX_CURVES` groups); with more,
    the study's own points are joined.  With more than :data:`MAX_NAMED_EXPONENTS`
    exponents of model ``power`` their colour is a scale of p (colour bar) and the legend
    names only the other models, which keep their colours and are drawn above the scale's
    curves and markers.  For ``p > 2`` a dotted line marks the limit ``theta_inf(p)`` that
    ``theta*`` tends to as ``beta -> inf`` (:func:`_draw_limits`).
    """
    fig, ax = plt.subplots(figsize=(7.6, 4.8), layout="constrained")
    media = with_drag(maxima)
    theta0 = vacuum_theta(maxima)
    handles = [
        Line2D(
            [], [], ls="--", color=MODEL_COLOURS["vacuum"], label=f"vacuum (β = 0): {theta0:.4f}°"
        )
    ]
    ax.axhline(theta0, color=MODEL_COLOURS["vacuum"], ls="--", lw=1.0)
    groups = list(dict.fromkeys(zip(media["model"], media["p"], strict=True)))
    colours, norm = group_colours(groups)
    v0s = sorted(set(media["v0"]))
    shaped = 1 < len(v0s) <= len(V0_MARKERS)
    dense = len(media) > RASTERIZE_ABOVE
    referenced = False
    joined = set(pick_evenly(range(len(groups)), MAX_CURVES))
    for k, ((model, p), rows) in enumerate(media.groupby(["model", "p"], sort=False)):
        colour = colours[(model, p)]
        # A named model stays legible among many exponents: above them, and a little larger.
        named = model not in FREE_EXPONENT_MODELS
        referenced |= _draw_group(
            ax, model, p, rows, colour, named, len(groups), k in joined, v0s, shaped, dense
        )
        if norm is None or named:
            handles.append(
                Line2D(
                    [],
                    [],
                    ls="",
                    marker="o",
                    mfc="none",
                    color=colour,
                    label=medium_name(model, p, "{:g}".format),
                )
            )
    if referenced:
        handles.append(Line2D([], [], ls="-", lw=0.9, color="#777777", label="engine θ*(β)"))
    if _draw_limits(ax, groups, colours):
        handles.append(Line2D([], [], ls=":", lw=1.2, color="#777777", label="θ∞(p), β → ∞"))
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
        exponent_bar(fig, ax, norm)
    if len(media) or referenced:
        ax.set_xscale("log")
    ax.legend(handles=handles, loc="upper left", fontsize=8, ncols=1 + len(handles) // 9)
    ax.set_xlabel("drag number β = n v$_0^p$ / g (dimensionless, log scale)")
    ax.set_ylabel("maximising angle θ* (degrees)")
    set_title(fig, fixed_stem("fig10"), "every (n, v$_0$) of a model on one curve", axes=ax)
    return fig


def _draw_group(
    ax: Any,
    model: str,
    p: float,
    rows: pd.DataFrame,
    colour: Any,
    named: bool,
    n_groups: int,
    joined: bool,
    v0s: Sequence[float],
    shaped: bool,
    dense: bool,
) -> bool:
    """One (model, p): the engine's curve (few betas) or the points joined, then the
    markers; returns whether the engine's curve was drawn."""
    layer = 1.0 if named else 0.0
    rows = rows.sort_values("beta")
    few = rows["beta"].nunique() < REFERENCE_BELOW
    referenced = False
    if few and n_groups <= MAX_CURVES:
        curve = reference_theta_max(model, p)
        ax.plot(
            curve["beta"],
            curve["theta_max_deg"],
            "-",
            color=colour,
            lw=1.3 if named else 0.9,
            alpha=0.9 if named else 0.7,
            zorder=2 + layer,
        )
        referenced = True
    elif not few and joined:
        line = rows.groupby("beta", sort=True)["theta_max_deg"].mean()
        ax.plot(line.index, line.to_numpy(), "-", color=colour, lw=1.0, alpha=0.8, zorder=2)
    for i, v0 in enumerate(v0s if shaped else [None]):
        part = rows if v0 is None else rows[rows["v0"] == v0]
        if dense:  # one marker per distinct (beta, theta*), drawn as a fast marker line
            part = part.assign(key=rounded(part["beta"])).drop_duplicates("key")
        ax.plot(
            part["beta"],
            part["theta_max_deg"],
            ls="",
            marker=V0_MARKERS[i] if shaped else "o",
            mfc="none",
            mec=colour,
            ms=(3.5 if dense else 6.5) + 1.0 * layer,
            mew=(0.8 if dense else 1.1) + 0.4 * layer,
            zorder=4 + layer,
            rasterized=dense,
        )
    return referenced


def _draw_limits(ax: Any, groups: Sequence[tuple[str, float]], colours: dict) -> bool:
    """Dotted lines at ``theta_inf(p)``, the optimum from infinite launch speed, for the
    groups with ``p`` in :data:`LIMIT_P_RANGE` (``p > 2``: there ``theta*`` tends to a limit
    below 90 degrees).  Returns whether any was drawn."""
    from arcmax.core.limit import limit_curve

    ps = sorted({p for _, p in groups if LIMIT_P_RANGE[0] <= p <= LIMIT_P_RANGE[1]})
    ps = pick_evenly(ps, MAX_CURVES)
    if not ps:
        return False
    theta_inf, _ = limit_curve(np.array(ps))
    by_p = dict(zip(ps, theta_inf, strict=True))
    for model, p in groups:
        if p in by_p:
            ax.axhline(by_p[p], ls=":", lw=1.2, color=colours[(model, p)], zorder=1)
    return True
