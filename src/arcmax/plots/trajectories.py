"""Trajectories in each medium against vacuum: the paper's Figures 2 and 3 (one per medium,
power-law media alike) and Figure 4 (side by side), and the sampled paths they draw."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.figures import medium_title
from arcmax.plots.labels import fixed_stem, medium_name, point_caption, set_title
from arcmax.plots.style import MODEL_COLOURS, grid_shape
from arcmax.study import GridPoint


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
            Line2D([], [], ls="-", color=colour, lw=1.6, label=medium_name(point.model, point.p)),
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
    set_title(fig, stem, f"{point_caption(point, g)}; launch angles labelled", axes=ax)
    return fig


def figure_trajectories_side_by_side(
    media: Sequence[tuple[GridPoint, pd.DataFrame, Any]], vacuum: pd.DataFrame, g: float
) -> Figure:
    """Fig. 4: one panel per medium, each against vacuum, on shared axes (<= 3 a row)."""
    rows, cols = grid_shape(len(media))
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
    set_title(fig, fixed_stem("fig4"), point_caption(media[0][0], g))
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
