"""File stems of a study's figures: which figures a grid point's medium gets."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from arcmax.figures import medium_figure_stem


class GridPoint(Protocol):
    """What the stems need of a grid point (:class:`arcmax.study.grid.GridPoint`): the
    label of its medium."""

    @property
    def medium_label(self) -> str: ...


def trajectory_figure_stem(point: GridPoint) -> str:
    """``fig2_trajectories_linear``, ``fig3_trajectories_quadratic`` or ``trajectories_<m>``
    (:func:`arcmax.figures.medium_figure_stem`)."""
    return medium_figure_stem("trajectories", point.medium_label)


def arc_length_figure_stem(point: GridPoint) -> str:
    """``fig5_arc_length_linear``, ``fig6_arc_length_quadratic`` or ``arc_length_<m>``
    (:func:`arcmax.figures.medium_figure_stem`)."""
    return medium_figure_stem("arc_length", point.medium_label)


def medium_figures(point: GridPoint) -> list[str]:
    """The figures drawn of one featured medium alone."""
    return [trajectory_figure_stem(point), arc_length_figure_stem(point)]


def figure_stems(
    media: Sequence[GridPoint],
    distinct_p: Sequence[float],
    distinct_beta: Sequence[float],
    objectives: Sequence[str],
) -> dict[str, list[str]]:
    """Figure file stems (no extension) by plotting rule.

    One trajectory and one arc-length figure per featured medium (``media``), the figures of
    all media together if there is one, the summary figures; the map (Fig. 11) only over at
    least three exponents and three drag numbers, Fig. 12 only when the range is an
    optimised objective.
    """
    trajectories, arc_lengths = [], []
    for pt in media:
        trajectories.append(trajectory_figure_stem(pt))
        arc_lengths.append(arc_length_figure_stem(pt))
    if media:
        trajectories.append("fig4_trajectories_side_by_side")
        arc_lengths += ["fig7_arc_length_together", "fig9_fits"]
    summary = ["fig8_theta_max_vs_exponent", "fig10_theta_max_vs_beta"]
    if len(distinct_p) >= 3 and len(distinct_beta) >= 3:
        summary.append("fig11_theta_max_map")
    if "range" in objectives:
        summary.append("fig12_arc_vs_range")
    return {
        "plot_trajectories": trajectories,
        "plot_arc_lengths": arc_lengths,
        "plot_summary": summary,
    }
