"""The summary figures of a study's maxima table, by file stem: the paper's Figure 8 (theta*
against the exponent p, :mod:`~arcmax.plots.theta_vs_exponent`), Figure 10 (theta* against
beta, :mod:`~arcmax.plots.theta_vs_beta`), Figure 11 (the theta*(p, beta) map,
:mod:`~arcmax.plots.theta_map`), Figure 12 (the arc-length optimum beside the range optimum,
:mod:`~arcmax.plots.arc_vs_range`), and the placeholder drawn for a figure that a study
cannot support.

They stay readable and fast at 10^5 grid points: no per-point legends, dense scatters
rasterized, at most :data:`~arcmax.plots.style.MAX_CURVES` curves.  :data:`SUMMARY_FIGURES`
lists them, by file stem, with the test of whether a table supports each.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure

from arcmax.plots.arc_vs_range import figure_arc_vs_range
from arcmax.plots.labels import fixed_stem, set_title, wrap
from arcmax.plots.theta_map import figure_theta_max_map, map_refusal
from arcmax.plots.theta_vs_beta import figure_theta_max_vs_beta
from arcmax.plots.theta_vs_exponent import figure_theta_max_vs_exponent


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
