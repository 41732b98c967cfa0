"""Summaries of a study's maxima table: the paper's Figure 8 (theta* against the exponent p),
Figure 10 (theta* against beta), Figure 11 (the theta*(p, beta) map), Figure 12 (the
arc-length optimum beside the range optimum), and the placeholder drawn for a figure that a
study cannot support.

They stay readable and fast at 10^5 grid points: no per-point legends, dense scatters
rasterized, at most :data:`~arcmax.plots.style.MAX_CURVES` curves.  :data:`SUMMARY_FIGURES`
lists them, by file stem, with the test of whether a table supports each.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm, Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patheffects import withStroke

from arcmax.core.limit import P_MIN as LIMIT_P_MIN
from arcmax.models import FREE_EXPONENT_MODELS
from arcmax.plots.labels import fixed_stem, medium_name, set_title, wrap
from arcmax.plots.reference import (
    REFERENCE_BELOW,
    THETA_RANGE_VACUUM_DEG,
    THETA_VACUUM_DEG,
    reference_theta_max,
)
from arcmax.plots.style import (
    EXPONENT_CMAP,
    MAX_CURVES,
    MAX_NAMED_EXPONENTS,
    MODEL_COLOURS,
    RASTERIZE_ABOVE,
    V0_MARKERS,
    grid_shape,
    model_colour,
)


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
    beta.  Vacuum is the dashed reference line, and a black star at p = 0 when the study
    has vacuum points.  Points of several launch speeds at one (p, beta) coincide, since
    theta* depends on beta alone: each later speed is drawn smaller, inside the earlier.
    """
    fig, ax = plt.subplots(figsize=(7.6, 4.8), layout="constrained")
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)].copy()
    vacuum = maxima[maxima["model"] == "vacuum"]
    theta0 = _vacuum_theta(maxima)
    ax.axhline(theta0, color=MODEL_COLOURS["vacuum"], ls="--", lw=0.9, zorder=1)
    norm = _beta_norm(media["beta"])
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
                s=10 if dense else (90 / (1 + 1.5 * i) if shaped else 36),
                edgecolors="none" if dense else "white",
                linewidths=0.5,
                zorder=3 + 0.01 * i,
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
                    medium_name(r.model, r.p, "{:g}".format),
                    (r.p, r.theta_max_deg),
                    xytext=(6, 0),
                    textcoords="offset points",
                    va="center",
                    fontsize=8,
                )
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


def _group_colours(groups: Sequence[tuple[str, float]]) -> tuple[dict, Normalize | None]:
    """Colours of (model, p) groups, and the norm of the colour bar of p if there is one.

    The named models (linear, quadratic) keep their own colours.  The exponents of model
    ``power`` are shades of its green while there are at most :data:`MAX_NAMED_EXPONENTS`;
    with more they take :data:`EXPONENT_CMAP` over their range of p, and the norm returned
    is that of its colour bar (``None`` otherwise).
    """
    ps = sorted({p for m, p in groups if m in FREE_EXPONENT_MODELS})
    if len(ps) <= MAX_NAMED_EXPONENTS:
        return {(m, p): model_colour(m, p, ps) for m, p in groups}, None
    norm = Normalize(ps[0], ps[-1])
    return {
        (m, p): EXPONENT_CMAP(norm(p)) if m in FREE_EXPONENT_MODELS else MODEL_COLOURS[m]
        for m, p in groups
    }, norm


def _exponent_bar(fig: Figure, ax: Any, norm: Normalize) -> Any:
    """The colour bar of the exponents of model ``power``."""
    bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=EXPONENT_CMAP), ax=ax, pad=0.01)
    bar.set_label("velocity exponent p of power-law drag")
    return bar


#: The exponents ``p`` for which Fig. 10 draws the strong-drag limit: those of the limit
#: problem (:mod:`arcmax.core.limit`), at most :data:`MAX_CURVES` of them (~0.1 s each).
LIMIT_P_RANGE = (LIMIT_P_MIN, 4.0)


def _draw_limits(ax: Any, groups: Sequence[tuple[str, float]], colours: dict) -> bool:
    """Dotted lines at ``theta_inf(p)``, the optimum from infinite launch speed, for the
    groups with ``p`` in :data:`LIMIT_P_RANGE` (``p > 2``: there ``theta*`` tends to a limit
    below 90 degrees).  Returns whether any was drawn."""
    from arcmax.core.limit import limit_curve

    ps = sorted({p for _, p in groups if LIMIT_P_RANGE[0] <= p <= LIMIT_P_RANGE[1]})
    ps = _pick_evenly(ps, MAX_CURVES)
    if not ps:
        return False
    theta_inf, _ = limit_curve(np.array(ps))
    by_p = dict(zip(ps, theta_inf, strict=True))
    for model, p in groups:
        if p in by_p:
            ax.axhline(by_p[p], ls=":", lw=1.2, color=colours[(model, p)], zorder=1)
    return True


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
        # A named model stays legible among many exponents: above them, and a little larger.
        named = model not in FREE_EXPONENT_MODELS
        layer = 1.0 if named else 0.0
        rows = rows.sort_values("beta")
        few = rows["beta"].nunique() < REFERENCE_BELOW
        if few and len(groups) <= MAX_CURVES:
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
        elif not few and k in joined:
            line = rows.groupby("beta", sort=True)["theta_max_deg"].mean()
            ax.plot(line.index, line.to_numpy(), "-", color=colour, lw=1.0, alpha=0.8, zorder=2)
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
                ms=(3.5 if dense else 6.5) + 1.0 * layer,
                mew=(0.8 if dense else 1.1) + 0.4 * layer,
                zorder=4 + layer,
                rasterized=dense,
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
        _exponent_bar(fig, ax, norm)
    if len(media) or referenced:
        ax.set_xscale("log")
    ax.legend(handles=handles, loc="upper left", fontsize=8, ncols=1 + len(handles) // 9)
    ax.set_xlabel("drag number β = n v$_0^p$ / g (dimensionless, log scale)")
    ax.set_ylabel("maximising angle θ* (degrees)")
    set_title(fig, fixed_stem("fig10"), "every (n, v$_0$) of a model on one curve", axes=ax)
    return fig


#: Fewest exponents, and fewest distinct betas at each of them, for the map (Fig. 11).
MAP_MIN_EXPONENTS = 3
MAP_MIN_BETAS = 3


def map_refusal(maxima: pd.DataFrame) -> str | None:
    """Why the points cannot make the map of Fig. 11, or ``None`` when they can.

    The map interpolates each exponent's theta* along ``log10 beta`` within that exponent's
    own betas, and between neighbouring exponents; it covers the (p, log10 beta) plane only
    where at least :data:`MAP_MIN_EXPONENTS` exponents, neighbours in p among those with at
    least :data:`MAP_MIN_BETAS` distinct betas each, share a range of beta.  A grid of fixed
    ``n`` (or ``v0``) crossed with several ``p`` gives each exponent betas of its own, a
    diagonal of short strokes that share no range: such a map would be blank, so it is
    refused, with this reason.
    """
    media = maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)]
    if media.empty:
        return "the study has no point with drag"
    spans = []  # (p, lowest, highest beta) of the exponents with enough betas
    counts = []
    for p, rows in media.groupby("p", sort=True):
        betas = np.unique(_rounded(rows["beta"]))
        counts.append(f"{p:g}: {betas.size}")
        if betas.size >= MAP_MIN_BETAS:
            spans.append((float(p), float(betas[0]), float(betas[-1])))
    if len(spans) < MAP_MIN_EXPONENTS:
        return (
            f"the map needs at least {MAP_MIN_BETAS} distinct drag numbers beta at each of at "
            f"least {MAP_MIN_EXPONENTS} exponents p; this study has {len(spans)} such "
            f"exponent(s) (distinct betas per p: {'; '.join(counts)})"
        )
    k = MAP_MIN_EXPONENTS
    for i in range(len(spans) - k + 1):
        window = spans[i : i + k]
        if max(lo for _, lo, _ in window) < min(hi for _, _, hi in window):
            return None
    return (
        f"the exponents' drag numbers do not overlap: no {k} neighbouring exponents share a "
        "range of beta (each p has its betas "
        + ", ".join(f"{lo:.3g}-{hi:.3g} at p = {p:g}" for p, lo, hi in spans[:4])
        + (", ..." if len(spans) > 4 else "")
        + "), so the map would be blank between them; a grid given in beta (grid: beta) "
        "puts every exponent on the same betas"
    )


def map_applicable(maxima: pd.DataFrame) -> bool:
    """Whether the points make the map of Fig. 11 (:func:`map_refusal` gives no reason)."""
    return map_refusal(maxima) is None


def figure_theta_max_map(maxima: pd.DataFrame) -> Figure:
    """Fig. 11: theta* over (p, log10 beta) as a colour map with labelled contours.

    The points with drag are averaged per (p, beta) (theta* depends on nothing else).  On a
    full rectangular grid the map is drawn with :func:`~matplotlib.axes.Axes.contourf`.  Where
    each exponent has its own betas (a grid in ``n`` with several ``v0``), each exponent's
    theta* is interpolated linearly in ``log10 beta`` onto one grid of :data:`MAP_ROWS` values
    within that exponent's betas (:func:`_columns_on_one_grid`), and contoured as a grid:
    interpolating across exponents whose betas do not line up would zig-zag the contours.
    Otherwise (exponents with a single beta) the map is linear interpolation on a Delaunay
    triangulation.  The contour at the vacuum optimum (56.4658 degrees) is drawn bold in white
    and named in the legend, with the region below it hatched; dashed lines mark p = 1 and
    p = 2.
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
        gridded = grid.columns.to_numpy(), np.log10(grid.index.to_numpy()), grid.to_numpy()
    else:
        gridded = _columns_on_one_grid(cell)
    if gridded is not None:
        gp, glog, gz = gridded
        gx, gy = np.meshgrid(gp, glog)
        filled = ax.contourf(gx, gy, gz, levels=levels, cmap="viridis")
        lines = ax.contour(gx, gy, gz, levels=levels, colors="k", linewidths=0.4)
        vac = ax.contour(gx, gy, gz, levels=[theta0], colors="white", linewidths=2.0)
        below = ax.contourf(gx, gy, gz, levels=[-1.0, theta0], colors="none", hatches=["////"])
    else:
        filled = ax.tricontourf(x, y, z, levels=levels, cmap="viridis")
        lines = ax.tricontour(x, y, z, levels=levels, colors="k", linewidths=0.4)
        vac = ax.tricontour(x, y, z, levels=[theta0], colors="white", linewidths=2.0)
        below = ax.tricontourf(x, y, z, levels=[-1.0, theta0], colors="none", hatches=["////"])
    if not regular or len(cell) <= 400:
        ax.plot(x, y, ".", color="k", ms=2, alpha=0.5, rasterized=len(cell) > RASTERIZE_ABOVE)
    filled.set_rasterized(True)
    # The vacuum contour is named in the legend, not labelled on the map: an inline label
    # as long as "vacuum 56.4658°" cut the contour where it mattered, by p = 1.  The legend
    # names only what is drawn.
    handles = []
    if _drawn(vac):
        handles.append(
            Line2D(
                [],
                [],
                color="white",
                lw=2.0,
                path_effects=[withStroke(linewidth=3.5, foreground="0.2")],
                label=f"θ* = vacuum value {theta0:.4f}°",
            )
        )
    if _drawn(below):
        from matplotlib.patches import Patch

        handles.append(
            Patch(facecolor="none", edgecolor="k", hatch="////", label="θ* below vacuum")
        )
    if handles:
        ax.legend(handles=handles, loc="lower right", fontsize=8)
    labels = ax.clabel(
        lines, lines.levels[:: max(1, len(lines.levels) // 8)], fmt="%g°", fontsize=7
    )
    for text in labels:  # legible over the hatching too
        text.set_path_effects([withStroke(linewidth=2.0, foreground="white")])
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
                # Outlined: legible over the map's colours and over the blank beyond its data.
                path_effects=[withStroke(linewidth=2.0, foreground="0.2")],
            )
    bar = fig.colorbar(filled, ax=ax, pad=0.01)
    every = max(1, math.ceil((len(levels) - 1) / 8))
    bar.set_ticks(levels[(len(levels) - 1) % every :: every])  # ends at the top level
    bar.set_label("maximising angle θ* (degrees)")
    bar.ax.axhline(theta0, color="white", lw=2.0)
    ax.set_xlabel("velocity exponent p of the drag")
    ax.set_ylabel("log$_{10}$ β  (β = n v$_0^p$ / g)")
    ax.grid(False)
    set_title(
        fig,
        fixed_stem("fig11"),
        f"{len(cell)} (p, β) points; white: the vacuum value {theta0:.4f}°",
        axes=ax,
    )
    return fig


def _drawn(contours: Any) -> bool:
    """Whether a contour set drew anything: a path with vertices (a level that the data do
    not reach still has its, empty, path)."""
    return any(len(path.vertices) for path in contours.get_paths())


#: Rows of the common log10(beta) grid onto which Fig. 11 interpolates each exponent's betas.
MAP_ROWS = 241


def _columns_on_one_grid(cell: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, Any] | None:
    """Each exponent's theta* on one ``log10 beta`` grid, for Fig. 11's contours.

    ``cell`` holds ``p``, ``beta_key`` and ``theta_max_deg``, one row per (p, beta).  Each
    exponent's theta* is interpolated linearly in ``log10 beta`` onto :data:`MAP_ROWS` values
    spanning all betas, and masked outside that exponent's own betas (nothing is
    extrapolated).  Returns ``(ps, log10 betas, masked theta* [beta, p])``, or ``None`` when
    there are fewer than two exponents or one has fewer than two betas.
    """
    p_of, theta = cell["p"].to_numpy(), cell["theta_max_deg"].to_numpy()
    logs = np.log10(cell["beta_key"].to_numpy())
    ps = np.unique(p_of)
    if len(ps) < 2:
        return None
    grid = np.linspace(logs.min(), logs.max(), MAP_ROWS)
    values = np.full((MAP_ROWS, len(ps)), np.nan)
    for j, p in enumerate(ps):
        mine = p_of == p
        if mine.sum() < 2:
            return None
        order = np.argsort(logs[mine])
        x, z = logs[mine][order], theta[mine][order]
        inside = (grid >= x[0]) & (grid <= x[-1])
        values[inside, j] = np.interp(grid[inside], x, z)
    return ps, grid, np.ma.masked_invalid(values)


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
            if line.ngroups < REFERENCE_BELOW and len(groups) <= MAX_CURVES:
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
        if model in FREE_EXPONENT_MODELS and norm is None:
            handles += [
                Line2D([], [], ls="-", color=colours[g], label=f"p = {g[1]:g}") for g in groups
            ]
        elif norm is not None:
            _exponent_bar(fig, ax, norm)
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
    set_title(
        fig,
        fixed_stem("fig12"),
        "dotted: vacuum values 56.47° (arc length) and 45° (range)",
    )
    return fig


def _always(maxima: pd.DataFrame) -> None:
    return None


#: The summary figures: stem -> (builder, why a maxima table cannot support it or None).
SUMMARY_FIGURES = {
    fixed_stem("fig8"): (figure_theta_max_vs_exponent, _always),
    fixed_stem("fig10"): (figure_theta_max_vs_beta, _always),
    fixed_stem("fig11"): (figure_theta_max_map, map_refusal),
    fixed_stem("fig12"): (figure_arc_vs_range, _always),
}


def figure_placeholder(stem: str, reason: str) -> Figure:
    """A figure that says, under its title, why it has nothing to draw for this study."""
    fig, ax = plt.subplots(figsize=(6.4, 2.6), layout="constrained")
    ax.axis("off")
    ax.text(
        0.5,
        0.5,
        wrap(f"Not drawn for this study: {reason}.", 5.5),
        ha="center",
        va="center",
        transform=ax.transAxes,
    )
    set_title(fig, stem, axes=ax)
    return fig
