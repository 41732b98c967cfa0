"""Fig. 11: the map of theta*(p, beta) over the velocity exponent p and log10 beta, with
labelled contours and the contour of the vacuum optimum; and whether a study's points can
make it (:func:`map_refusal`)."""

from __future__ import annotations

import math
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patheffects import withStroke

from arcmax.plots.labels import fixed_stem, set_title
from arcmax.plots.maxima_points import rounded, vacuum_theta, with_drag
from arcmax.plots.style import RASTERIZE_ABOVE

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
    media = with_drag(maxima)
    if media.empty:
        return "the study has no point with drag"
    spans = []  # (p, lowest, highest beta) of the exponents with enough betas
    counts = []
    for p, rows in media.groupby("p", sort=True):
        betas = np.unique(rounded(rows["beta"]))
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
    media = with_drag(maxima).copy()
    media["beta_key"] = rounded(media["beta"])
    cell = media.groupby(["p", "beta_key"], sort=True)["theta_max_deg"].mean().reset_index()
    ps, betas = np.unique(cell["p"]), np.unique(cell["beta_key"])
    x, y, z = cell["p"].to_numpy(), np.log10(cell["beta_key"].to_numpy()), cell["theta_max_deg"]
    theta0 = vacuum_theta(maxima)
    fig, ax = plt.subplots(figsize=(7.6, 5.2), layout="constrained")
    levels = _levels(float(z.min()), float(z.max()))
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
    _legend_and_labels(ax, vac, below, lines, theta0)
    _mark_named_exponents(ax, ps)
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


def _levels(lo: float, hi: float) -> np.ndarray:
    """Contour levels over ``[lo, hi]``: a round step giving at most 20 of them."""
    step = next(s for s in (0.25, 0.5, 1, 2, 5, 10) if (hi - lo) / s <= 20)
    levels = np.arange(math.floor(lo / step) * step, hi + step, step)
    if len(levels) < 2:
        levels = np.linspace(lo - 0.5, hi + 0.5, 3)
    return levels


def _legend_and_labels(ax: Any, vac: Any, below: Any, lines: Any, theta0: float) -> None:
    """The legend (the vacuum contour and the region below it, when drawn) and the
    contours' labels."""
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


def _mark_named_exponents(ax: Any, ps: np.ndarray) -> None:
    """Dashed lines at p = 1 and p = 2 (linear and quadratic drag), where the map reaches."""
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
