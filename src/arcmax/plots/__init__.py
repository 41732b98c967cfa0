"""The study's figures: the paper's Figures 2-9, theta* against beta, the theta*(p, beta) map
and the arc-length optimum beside the range optimum; and the maxima table for the report.

One module per job:

- :mod:`~arcmax.plots.style`: Matplotlib settings, colours, markers, size limits, the panel
  grid, and :func:`save_figure` (reproducible PNG and PDF);
- :mod:`~arcmax.plots.labels`: titles (from the figure table, :mod:`arcmax.figures`), names of
  media, captions of a grid point, the stems of the figures drawn once per study;
- :mod:`~arcmax.plots.trajectories`: Figs. 2-4, trajectories against vacuum;
- :mod:`~arcmax.plots.arc_lengths`: Figs. 5-7, arc length against angle, and Fig. 9, the fits;
- :mod:`~arcmax.plots.reference`: the engine's reference curves theta*(beta) and vacuum values;
- :mod:`~arcmax.plots.maxima_points`: grouping and colouring the maxima table's points;
- :mod:`~arcmax.plots.theta_vs_exponent`, :mod:`~arcmax.plots.theta_vs_beta`,
  :mod:`~arcmax.plots.theta_map`, :mod:`~arcmax.plots.arc_vs_range`: Figs. 8, 10, 11 and 12,
  from the maxima table; :mod:`~arcmax.plots.summary`: the four by stem, and the placeholder;
- :mod:`~arcmax.plots.maxima_page`: the maxima table as HTML;
- :mod:`~arcmax.plots.jobs`: the figures of each plotting job and :func:`save_all`, what the
  workflow's scripts call.

Each ``figure_*`` function takes tables and returns a :class:`matplotlib.figure.Figure`.
Importing this package selects Matplotlib's Agg backend (before any of its modules imports
``pyplot``) and applies the style of :data:`RC_PARAMS` to Matplotlib's global settings
(:mod:`arcmax.plots.style` says why at import).  Only plotting jobs and the findings import
it.  The names below are re-exported so that ``from arcmax.plots import X`` keeps working;
each is imported from its module on first use, so that a job loads only the modules it uses
(the trajectory job no pandas, none of them SciPy).  :mod:`~arcmax.plots.style` is imported
with the package, for its settings.
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")

import arcmax.plots.style  # noqa: F401  (Matplotlib's settings, at import)

#: The module of each name re-exported here.
_LAZY = {
    "figure_arc_length": "arcmax.plots.arc_lengths",
    "figure_arc_length_together": "arcmax.plots.arc_lengths",
    "figure_fits": "arcmax.plots.arc_lengths",
    "format_length": "arcmax.plots.arc_lengths",
    "length_unit": "arcmax.plots.arc_lengths",
    "arc_length_figures": "arcmax.plots.jobs",
    "save_all": "arcmax.plots.jobs",
    "summary_figures": "arcmax.plots.jobs",
    "trajectory_figures": "arcmax.plots.jobs",
    "fixed_stem": "arcmax.plots.labels",
    "media_caption": "arcmax.plots.labels",
    "medium_name": "arcmax.plots.labels",
    "n_unit": "arcmax.plots.labels",
    "point_caption": "arcmax.plots.labels",
    "THETA_RANGE_VACUUM_DEG": "arcmax.plots.reference",
    "THETA_VACUUM_DEG": "arcmax.plots.reference",
    "reference_theta_max": "arcmax.plots.reference",
    "MAX_COLUMNS": "arcmax.plots.style",
    "EXPONENT_CMAP": "arcmax.plots.style",
    "MAX_CURVES": "arcmax.plots.style",
    "MAX_NAMED_EXPONENTS": "arcmax.plots.style",
    "MODEL_COLOURS": "arcmax.plots.style",
    "PDF_METADATA": "arcmax.plots.style",
    "PNG_METADATA": "arcmax.plots.style",
    "RASTERIZE_ABOVE": "arcmax.plots.style",
    "RC_PARAMS": "arcmax.plots.style",
    "V0_MARKERS": "arcmax.plots.style",
    "colours_for": "arcmax.plots.style",
    "model_colour": "arcmax.plots.style",
    "save_figure": "arcmax.plots.style",
    "RANGE_COLUMNS": "arcmax.plots.arc_vs_range",
    "SUMMARY_FIGURES": "arcmax.plots.summary",
    "figure_arc_vs_range": "arcmax.plots.arc_vs_range",
    "figure_placeholder": "arcmax.plots.summary",
    "figure_theta_max_map": "arcmax.plots.theta_map",
    "figure_theta_max_vs_beta": "arcmax.plots.theta_vs_beta",
    "figure_theta_max_vs_exponent": "arcmax.plots.theta_vs_exponent",
    "map_applicable": "arcmax.plots.theta_map",
    "map_refusal": "arcmax.plots.theta_map",
    "HTML_MAX_ROWS": "arcmax.plots.maxima_page",
    "column_unit": "arcmax.plots.maxima_page",
    "maxima_html": "arcmax.plots.maxima_page",
    "figure_trajectories": "arcmax.plots.trajectories",
    "figure_trajectories_side_by_side": "arcmax.plots.trajectories",
    "trajectory_frames": "arcmax.plots.trajectories",
}

if TYPE_CHECKING:  # pragma: no cover
    from arcmax.plots.arc_lengths import (
        figure_arc_length,
        figure_arc_length_together,
        figure_fits,
        format_length,
        length_unit,
    )
    from arcmax.plots.arc_vs_range import RANGE_COLUMNS, figure_arc_vs_range
    from arcmax.plots.jobs import (
        arc_length_figures,
        save_all,
        summary_figures,
        trajectory_figures,
    )
    from arcmax.plots.labels import (
        fixed_stem,
        media_caption,
        medium_name,
        n_unit,
        point_caption,
    )
    from arcmax.plots.maxima_page import (
        HTML_MAX_ROWS,
        column_unit,
        maxima_html,
    )
    from arcmax.plots.reference import (
        THETA_RANGE_VACUUM_DEG,
        THETA_VACUUM_DEG,
        reference_theta_max,
    )
    from arcmax.plots.style import (
        EXPONENT_CMAP,
        MAX_COLUMNS,
        MAX_CURVES,
        MAX_NAMED_EXPONENTS,
        MODEL_COLOURS,
        PDF_METADATA,
        PNG_METADATA,
        RASTERIZE_ABOVE,
        RC_PARAMS,
        V0_MARKERS,
        colours_for,
        model_colour,
        save_figure,
    )
    from arcmax.plots.summary import SUMMARY_FIGURES, figure_placeholder
    from arcmax.plots.theta_map import figure_theta_max_map, map_applicable, map_refusal
    from arcmax.plots.theta_vs_beta import figure_theta_max_vs_beta
    from arcmax.plots.theta_vs_exponent import figure_theta_max_vs_exponent
    from arcmax.plots.trajectories import (
        figure_trajectories,
        figure_trajectories_side_by_side,
        trajectory_frames,
    )

__all__ = [
    "EXPONENT_CMAP",
    "HTML_MAX_ROWS",
    "MAX_COLUMNS",
    "MAX_CURVES",
    "MAX_NAMED_EXPONENTS",
    "MODEL_COLOURS",
    "PDF_METADATA",
    "PNG_METADATA",
    "RANGE_COLUMNS",
    "RASTERIZE_ABOVE",
    "RC_PARAMS",
    "SUMMARY_FIGURES",
    "THETA_RANGE_VACUUM_DEG",
    "THETA_VACUUM_DEG",
    "V0_MARKERS",
    "arc_length_figures",
    "colours_for",
    "column_unit",
    "figure_arc_length",
    "figure_arc_length_together",
    "figure_arc_vs_range",
    "figure_fits",
    "figure_placeholder",
    "figure_theta_max_map",
    "figure_theta_max_vs_beta",
    "figure_theta_max_vs_exponent",
    "figure_trajectories",
    "figure_trajectories_side_by_side",
    "fixed_stem",
    "format_length",
    "length_unit",
    "map_applicable",
    "map_refusal",
    "maxima_html",
    "media_caption",
    "medium_name",
    "model_colour",
    "n_unit",
    "point_caption",
    "reference_theta_max",
    "save_all",
    "save_figure",
    "summary_figures",
    "trajectory_figures",
    "trajectory_frames",
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'arcmax.plots' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
