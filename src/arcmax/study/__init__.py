"""A study: the validated config of one pipeline run, its grid of points and its paths.

This is the bookkeeping behind ``workflow/rules/common.smk``.  :func:`load_study` checks a
config and returns a :class:`Study`; every problem is one :class:`ConfigError` whose message
names the key, the value and what is allowed.  One job per module:

============================== ==============================================================
:mod:`~arcmax.study.canonical`  the one spelling of a parameter value in paths and tables
:mod:`~arcmax.study.angles`     the swept angle grid, closed on its stop
:mod:`~arcmax.study.grid`       grid points, their shards, the study and its paths
:mod:`~arcmax.study.yaml_read`  YAML read strictly, with file and line of an error
:mod:`~arcmax.study.config`     the JSON schema and its messages, the grid merge
:mod:`~arcmax.study.expand`     a grid's axes checked and expanded
:mod:`~arcmax.study.sheet`      a grid sheet checked and read
:mod:`~arcmax.study.featured`   the media of the single-point figures
:mod:`~arcmax.study.paths`      path lengths against the file system's limits
:mod:`~arcmax.study.validate`   :func:`load_study`: every check, in order
:mod:`~arcmax.study.overview`   the resolved config and the one-line summary
============================== ==============================================================

``import arcmax.study`` loads only the standard library (and :mod:`arcmax.models`), so that
jobs that only need the grid stay light (``tests/test_structure.py`` checks it);
:func:`load_study` imports numpy and, for a grid sheet, pandas when it runs, for its
vectorised checks of 10^5 points.
"""

from __future__ import annotations

from arcmax.figures.stems import arc_length_figure_stem, trajectory_figure_stem
from arcmax.study.angles import MAX_ANGLES, angle_grid_deg, angles_digest
from arcmax.study.canonical import (
    CANONICAL_DIGITS,
    NUMBER_PATTERN,
    canonical_float,
    canonical_number,
)
from arcmax.study.config import (
    GRID_KEYS,
    describe_schema_error,
    replace_grid,
    require_own_name,
    take_overwrite,
)
from arcmax.study.errors import ConfigError
from arcmax.study.expand import GRID_AXES, MAX_GRID_POINTS
from arcmax.study.featured import MAX_FEATURED_EXPONENTS
from arcmax.study.grid import (
    DEFAULT_SHARD_SIZE,
    OPTIMUM_OBJECTIVES,
    GridPoint,
    Study,
    make_point,
    point_key,
    points_digest,
    shard_count,
    shard_points,
)
from arcmax.study.kept import kept_points
from arcmax.study.overview import resolved_config, study_summary
from arcmax.study.paths import check_path_lengths, interpreter_path_problem, study_paths
from arcmax.study.sheet import SHEET_COLUMNS
from arcmax.study.validate import load_study
from arcmax.study.yaml_read import yaml_syntax_error

__all__ = [
    "CANONICAL_DIGITS",
    "DEFAULT_SHARD_SIZE",
    "GRID_AXES",
    "GRID_KEYS",
    "MAX_ANGLES",
    "MAX_FEATURED_EXPONENTS",
    "MAX_GRID_POINTS",
    "NUMBER_PATTERN",
    "OPTIMUM_OBJECTIVES",
    "SHEET_COLUMNS",
    "ConfigError",
    "GridPoint",
    "Study",
    "angle_grid_deg",
    "angles_digest",
    "arc_length_figure_stem",
    "canonical_float",
    "canonical_number",
    "check_path_lengths",
    "describe_schema_error",
    "interpreter_path_problem",
    "kept_points",
    "load_study",
    "make_point",
    "point_key",
    "points_digest",
    "replace_grid",
    "require_own_name",
    "resolved_config",
    "shard_count",
    "shard_points",
    "study_paths",
    "study_summary",
    "take_overwrite",
    "trajectory_figure_stem",
    "yaml_syntax_error",
]
