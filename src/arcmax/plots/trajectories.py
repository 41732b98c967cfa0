"""Trajectories in each medium against vacuum: the paper's Figures 2 and 3 (one per medium,
power-law media alike) and Figure 4 (side by side), and the sampled paths they draw.

The paths are :class:`Paths`, long-format arrays; the figures take those or the tables of
:func:`arcmax.trajectory`.  The trajectory job (:func:`trajectory_frames` and these figures)
imports no pandas.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arcmax.figures import medium_title
from arcmax.plots.labels import (
    fixed_stem,
    media_caption,
    medium_name,
    point_caption,
    set_title,
)
from arcmax.plots.style import MODEL_COLOURS, grid_shape, trim_height
from arcmax.study import GridPoint

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd


class Paths(NamedTuple):
    """Sampled paths in long format, one sample per element (as the columns of the same
    names of :func:`arcmax.trajectory`): launch angle in degrees, ``x`` and ``y`` in metres."""

    theta_deg: np.ndarray
    x: np.ndarray
    y: np.ndarray


def as_paths(frame: Paths | pd.DataFrame) -> Paths:
    """``frame`` as :class:`Paths`: a table of :func:`arcmax.trajectory` is converted."""
    if isinstance(frame, Paths):
        return frame
    return Paths(*(np.asarray(frame[c], dtype=float) for c in ("theta_deg", "x", "y")))


def _by_angle(paths: Paths) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """``(theta_deg, x, y)`` of each launch angle, in increasing angle, samples in order."""
    out = []
    for theta in np.unique(paths.theta_deg):
        rows = paths.theta_deg == theta
        out.append((theta, paths.x[rows], paths.y[rows]))
    return out


def _max(values: np.ndarray) -> float:
    """The largest value that is not NaN (NaN if there is none)."""
    values = values[~np.isnan(values)]
    return float(values.max()) if values.size else float("nan")


def _draw_trajectories(
    ax: Any, medium: Paths, vacuum: Paths, point: GridPoint, colour: Any
) -> None:
    for theta, x, y in _by_angle(vacuum):
        ax.plot(x, y, "--", color=MODEL_COLOURS["vacuum"], lw=1.0)
        top = int(np.argmax(y))
        ax.annotate(
            f"{theta:g}°",
            (x[top], y[top]),
            xytext=(0, 3),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=8,
            color=MODEL_COLOURS["vacuum"],
        )
    for _, x, y in _by_angle(medium):
        ax.plot(x, y, "-", color=colour, lw=1.6)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="box", anchor="N")  # blank of the slot below: trim_height
    ax.set_xlim(left=0)
    ax.set_ylim(0, 1.12 * max(_max(vacuum.y), _max(medium.y)))
    ax.legend(
        handles=[
            Line2D([], [], ls="--", color=MODEL_COLOURS["vacuum"], label="vacuum"),
            Line2D([], [], ls="-", color=colour, lw=1.6, label=medium_name(point.model, point.p)),
        ],
        loc="upper right",
    )


def figure_trajectories(
    medium: Paths | pd.DataFrame,
    vacuum: Paths | pd.DataFrame,
    point: GridPoint,
    g: float,
    stem: str,
    colour: Any = None,
) -> Figure:
    """Trajectories in a medium (solid) and in vacuum (dashed) at the same launch angles.

    Parameters
    ----------
    medium, vacuum : Paths or pandas.DataFrame
        Long-format paths (:func:`trajectory_frames`, or the tables of
        :func:`arcmax.trajectory`: ``theta_deg``, ``x``, ``y``).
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
    _draw_trajectories(
        ax, as_paths(medium), as_paths(vacuum), point, colour or MODEL_COLOURS[point.model]
    )
    set_title(fig, stem, f"{point_caption(point, g)}; launch angles labelled", axes=ax)
    trim_height(fig)
    return fig


def figure_trajectories_side_by_side(
    media: Sequence[tuple[GridPoint, Paths | pd.DataFrame, Any]],
    vacuum: Paths | pd.DataFrame,
    g: float,
) -> Figure:
    """Fig. 4: one panel per medium, each against vacuum, on shared axes (<= 3 a row)."""
    vacuum = as_paths(vacuum)
    media = [(point, as_paths(frame), colour) for point, frame, colour in media]
    rows, cols = grid_shape(len(media))
    frames = [vacuum, *(frame for _, frame, _ in media)]
    ymax = 1.12 * max(_max(f.y) for f in frames)
    xmax = max(_max(f.x) for f in frames)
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
        else:  # the lowest in its column, if not in the bottom row: its own tick labels
            ax.tick_params(axis="x", labelbottom=True)
        if i % cols:
            ax.set_ylabel("")
    set_title(fig, fixed_stem("fig4"), media_caption([pt for pt, _, _ in media], g))
    trim_height(fig)
    return fig


def trajectory_frames(
    points: Sequence[GridPoint], g: float, angles_deg: Sequence[float], samples: int = 200
) -> tuple[Paths, dict[GridPoint, Paths]]:
    """Sampled paths at ``angles_deg`` in vacuum and in each medium of ``points``."""
    from arcmax.flight_paths import sample_paths
    from arcmax.study import make_point

    angles = np.asarray(angles_deg, dtype=float)
    theta = np.radians(angles)

    def sampled(point: GridPoint) -> Paths:
        _, _, x, y = sample_paths(theta_rad=theta, samples=samples, **point.engine_kwargs(g))
        return Paths(angles.repeat(samples), x.ravel(), y.ravel())

    v0 = points[0].v0 if points else 1.0
    vacuum = sampled(make_point("vacuum", 0.0, v0, None))
    media = {}
    for pt in points:
        try:
            media[pt] = sampled(pt)
        except RuntimeError as err:  # a path too stiff to sample: drawn empty, and said
            print(f"arcmax: warning: trajectories of {pt.partition} not drawn: {err}")
            media[pt] = vacuum._replace(
                x=np.full_like(vacuum.x, np.nan), y=np.full_like(vacuum.y, np.nan)
            )
    return vacuum, media
