"""Validating a config: :func:`load_study` runs every check and builds the :class:`Study`.

The checks, first against ``workflow/schemas/config.schema.yaml`` with
:func:`snakemake.utils.validate`, then for what a schema cannot say: finite numbers, angle grids
that close, fit degrees below the number of angles, drag numbers in range, a well-formed grid
sheet, paths that fit the file system.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from arcmax.models import MODELS, MODELS_WITH_DRAG
from arcmax.study.angles import angle_grid_deg, check_smallest_angle
from arcmax.study.config import _check_finite, _coerce_numbers, _schema_validate, _show
from arcmax.study.errors import ConfigError
from arcmax.study.expand import _grid_points, _sorted_points
from arcmax.study.featured import _featured
from arcmax.study.grid import (
    DEFAULT_SHARD_SIZE,
    MAX_SHARDS_PER_MODEL,
    GridPoint,
    Study,
    shard_count,
)
from arcmax.study.paths import check_path_lengths
from arcmax.study.sheet import _read_sheet
from arcmax.study.yaml_read import _load_yaml


def _check_media(points: Sequence[GridPoint], g: float, source: str) -> None:
    """Check every point as :func:`arcmax.params.make_medium` would, without one call a point.

    The drag number ``beta = n v0^p / g`` of all points is computed at once (numpy) against
    :data:`arcmax.params.BETA_MAX`, read at call time; :func:`~arcmax.params.make_medium`
    itself runs on the point of largest beta of each medium and on one point of each
    distinct ``n`` and ``v0``, so that every check of a single value it makes (signs,
    ranges, the exponent's range) applies to every point.  A failing point is reported
    with its path and make_medium's own message.
    """
    import numpy as np

    from arcmax import params

    def fail(point: GridPoint) -> None:
        where = f"{source} point {point.partition} (g = {g!r})"
        try:
            params.make_medium(**point.engine_kwargs(g))
        except ValueError as err:
            raise ConfigError(f"{where}: {err}") from None
        except ArithmeticError:
            raise ConfigError(
                f"{where}: beta = n v0^p / g overflows; it must be at most {params.BETA_MAX:g}"
            ) from None

    if not points:
        return
    n = np.array([pt.n for pt in points])
    v0 = np.array([pt.v0 for pt in points])
    p = np.array([pt.p for pt in points])
    drag = np.array([pt.model in MODELS_WITH_DRAG for pt in points])
    with np.errstate(over="ignore", invalid="ignore"):
        beta = np.where(drag, n * v0**p / g, 0.0)
    bad = ~(beta <= params.BETA_MAX * (1 + 1e-9))  # also catches overflow to inf or nan
    if bad.any():
        point = points[int(np.flatnonzero(bad)[0])]
        fail(point)
        raise ConfigError(  # pragma: no cover - make_medium refuses it first
            f"{source} point {point.partition} (g = {g!r}): beta = {beta[bad][0]:.6g} "
            f"exceeds {params.BETA_MAX:g}"
        )
    rank = {model: i for i, model in enumerate(MODELS)}
    code = np.fromiter((rank[pt.model] for pt in points), dtype=int, count=len(points))
    # The point of largest beta of each medium (model, p): the last of its group when sorted
    # by (model, p, beta).
    by_medium = np.lexsort((beta, p, code))
    last = np.ones(len(points), dtype=bool)
    last[:-1] = (code[by_medium][1:] != code[by_medium][:-1]) | (
        p[by_medium][1:] != p[by_medium][:-1]
    )
    chosen: set[int] = set(by_medium[last].tolist())
    for values in (n, v0):
        chosen.update(int(i) for i in np.unique(values, return_index=True)[1])
    for i in sorted(chosen):
        fail(points[i])


def _check_study_name(name: str, pattern: str) -> None:
    """A plain name, matched in full (``$`` alone would let ``"nl\\n"`` through).

    ``pattern`` is the schema's pattern of ``study`` (a folder under ``results/`` and a file
    name), which the schema itself matches with ``re.search``.
    """
    if not re.fullmatch(pattern, name):
        raise ConfigError(
            f"study = {name!r}: must be a plain name: a letter or digit, then letters, digits, "
            "'_' or '-' (the whole name; no spaces, slashes or line breaks)"
        )
    periodic = _PERIODIC_END.search(name)
    if periodic:
        raise ConfigError(
            f"study = {name!r}: ends in {periodic.group('value')!r} repeated "
            f"{len(periodic.group(0)) // len(periodic.group('value'))} times, which Snakemake "
            "takes for a runaway wildcard (PeriodicWildcardError); choose a name that does "
            "not end in 20 or more repeats"
        )


#: Snakemake's test for a runaway wildcard (snakemake.io.PeriodicityDetector): a value that
#: ends in a substring repeated 20 times or more (at most 100).
_PERIODIC_END = re.compile(r"((?P<value>.+)(?P=value){19,99})$")


def load_study(
    config: dict[str, Any],
    schema: str | Path,
    sheet_schema: str | Path | None = None,
    base_dir: str | Path = ".",
    warn: Callable[[str], None] | None = None,
) -> Study:
    """Validate a config and build its :class:`Study`.

    The checks, in order: YAML 1.2 numbers left as strings by YAML 1.1 (``1e-3``) read as
    numbers where the schema wants one; no NaN or infinity; the schema; the study name (a
    full match); the grid (axes as lists or ranges, exactly one of ``n`` and ``beta``,
    canonical values distinct, at most :data:`MAX_GRID_POINTS` points) or the grid sheet;
    every point's medium (:func:`_check_media`, with :data:`arcmax.params.BETA_MAX`); the
    angle grid; the fit degrees; the featured points; the lengths of every path the study
    writes.  A grid of 10^5 points is checked in a fraction of a second.

    Parameters
    ----------
    config : dict
        The Snakemake config.  Defaults from the schema are filled in, in place.
    schema : path
        ``workflow/schemas/config.schema.yaml``.
    sheet_schema : path, optional
        ``workflow/schemas/grid_sheet.schema.yaml``, to validate the rows of a grid sheet.
    base_dir : path, default "."
        Folder that a relative ``grid_sheet`` path is relative to (the working directory),
        and where the study's paths are measured.
    warn : callable, optional
        Called with each warning (figures that cannot be drawn); by default
        :func:`warnings.warn`.

    Returns
    -------
    Study

    Raises
    ------
    ConfigError
        With one line naming the key, its value and what is allowed.
    """
    warn = warn or _warn
    rules = _load_yaml(schema)
    # An archive's config.yaml (resolved_config) also lists what it resolved to: that is
    # checked against what this code resolves the config to, below, not against the schema.
    given_resolved = config.pop("resolved", _NOT_GIVEN)
    _coerce_numbers(config, rules)  # first: "1e999" is read as inf
    _check_finite(config, [])
    _schema_validate(config, schema)
    _check_study_name(config["study"], rules["properties"]["study"]["pattern"])
    g = float(config["g"])
    points, betas, axes, row_order, source = _points_of(config, g, sheet_schema, base_dir)
    points, betas = _sorted_points(points, betas)
    _check_media(points, g, source)

    angles = angle_grid_deg(*(float(config["angles"][k]) for k in ("start", "stop", "step")))
    degrees = _fit_degrees(config["fit"]["degrees"], len(angles))
    traj = _trajectory_angles(config["plots"]["trajectory_angles"])
    featured = _featured(config, points, row_order, betas, axes, g, warn)
    study = Study(
        name=config["study"],
        g=g,
        points=tuple(points),
        angles_deg=angles,
        fit_degrees=degrees,
        trajectory_angles_deg=traj,
        featured=featured,
        config=config,
        betas=tuple(betas),
        shard_size=int(config.get("shard_size", DEFAULT_SHARD_SIZE)),
        keep_sweeps=int(config.get("keep_sweeps", 1)),
    )
    _check_shard_count(study)
    _warn_exponents_in_n(study, axes, warn)
    check_path_lengths(study, base_dir)
    if given_resolved is not _NOT_GIVEN:
        _check_resolved(study, given_resolved)
    return study


def _warn(message: str) -> None:
    """The default of :func:`load_study`'s ``warn``: :func:`warnings.warn` at its caller."""
    import warnings

    warnings.warn(message, stacklevel=3)


def _trajectory_angles(given: Any) -> tuple[float, ...]:
    """The angles of the trajectory figures, each above the smallest launch angle."""
    traj = tuple(float(a) for a in given)
    for i, angle in enumerate(traj):
        check_smallest_angle(f"plots.trajectory_angles[{i}]", angle)
    return traj


def _points_of(
    config: Mapping[str, Any],
    g: float,
    sheet_schema: str | Path | None,
    base_dir: str | Path,
) -> tuple[list[GridPoint], list[float], dict[str, tuple[float, ...]], list | None, str]:
    """The points of the grid or the grid sheet (exactly one of them), with the configured
    beta of each (a beta grid), the grid's axes, the sheet's row order and which it was."""
    sheet = config.get("grid_sheet")
    if sheet and config.get("grid"):
        raise ConfigError(
            f"grid_sheet = {sheet!r} and grid = {_show(config['grid'])}: give one of them"
        )
    if sheet:
        points = _read_sheet(Path(base_dir) / sheet, sheet_schema)
        return points, [], {}, points, "grid_sheet"
    if "grid" not in config:
        raise ConfigError(
            "grid is missing: give grid (axes model, v0, n or beta, p) or grid_sheet"
        )
    points, betas, axes = _grid_points(config["grid"], g)
    return points, betas, axes, None, "grid"


def _fit_degrees(given: Any, angles: int) -> tuple[int, ...]:
    """The polynomial degrees of the fits: at least one, each below the number of angles."""
    degrees = tuple(int(d) for d in given)
    if not degrees:
        raise ConfigError("fit.degrees = []: must list at least 1 polynomial degree (>= 1)")
    for i, degree in enumerate(degrees):
        if degree >= angles:
            raise ConfigError(
                f"fit.degrees[{i}] = {degree!r}: must be below the number of swept angles "
                f"({angles})"
            )
    return degrees


#: ``resolved`` absent from a config (``resolved: null`` is a value, and refused).
_NOT_GIVEN = object()


def _check_resolved(study: Study, given: Any) -> None:
    """Refuse a config whose ``resolved`` block is not what it resolves to here.

    The ``config.yaml`` of an archive holds the config as run and, under ``resolved``, the
    points (with their betas), angles, featured points and shard size that it resolved to.
    Run again as a ``--configfile`` (from the archive's ``source/``), it must resolve to the
    same, or the rerun would not be the archived study; the first difference is named.
    """
    from arcmax.study.overview import resolved_config

    want = resolved_config(study)["resolved"]
    if not isinstance(given, dict) or set(given) != set(want):
        raise ConfigError(
            f"resolved: must be a mapping of {', '.join(want)} (as an archive's config.yaml "
            "writes it), or left out"
        )
    for key, value in want.items():
        mine = given[key]
        if mine == value:
            continue
        where = f"resolved.{key}"
        if isinstance(value, list) and isinstance(mine, list):
            pairs = enumerate(zip(mine, value, strict=False))
            i = next((i for i, (a, b) in pairs if a != b), None)
            if i is None:
                raise ConfigError(
                    f"{where} lists {len(mine)} entries, but this config resolves to "
                    f"{len(value)}; the rerun would not be the archived study"
                )
            where, mine, value = f"{where}[{i}]", mine[i], value[i]
        raise ConfigError(
            f"{where} = {_show(mine)}, but this config resolves to {_show(value)}; the rerun "
            "would not be the archived study (leave out resolved to run the config as it is)"
        )


def _warn_exponents_in_n(
    study: Study, axes: dict[str, tuple[float, ...]], warn: Callable[[str], None]
) -> None:
    """Warn when the map (Fig. 11) is drawn over a grid that crosses exponents with fixed n.

    The unit of ``n`` is ``m^(1-p) s^(p-2)``, so one ``n`` at several ``p`` is a different
    medium at each ``p``, and its drag number ``beta = n v0^p / g`` moves with ``p``: unless
    ``v0 = 1`` (where ``beta = n / g`` at every ``p``), the points fall on a few
    diagonals of the ``(p, log beta)`` plane instead of covering it.  Warned when fewer than
    three drag numbers are common to every exponent; an exponent study is given in ``beta``.
    """
    from arcmax.study.canonical import canonical_float

    if axes.get("n") is None or len(study.distinct_p) < 2:
        return
    if "fig11_theta_max_map" not in study.figure_stems()["plot_summary"]:
        return
    betas: dict[float, set[float]] = {}
    for pt in study.points:
        if pt.model in MODELS_WITH_DRAG:
            betas.setdefault(pt.p, set()).add(canonical_float(pt.beta(study.g)))
    if len(set.intersection(*betas.values())) >= 3:
        return
    ps = ", ".join(f"{p:g}" for p in study.distinct_p)
    ns = ", ".join(f"{n:g}" for n in axes["n"])
    warn(
        f"grid crosses p = {ps} with fixed n = {ns}: n's unit m^(1-p) s^(p-2) changes with "
        "p, so each p is another medium and the map (Fig. 11) shows a few diagonal lines "
        "of points; give the drag as grid.beta (beta = n v0^p / g) for an exponent study"
    )


def _check_shard_count(study: Study) -> None:
    """Refuse a ``shard_size`` that would cut a model into more than
    :data:`~arcmax.study.grid.MAX_SHARDS_PER_MODEL` shards (the four-digit shard ids)."""
    for model, count in Counter(pt.model for pt in study.points).items():
        shards = shard_count(count, study.shard_size)
        if shards > MAX_SHARDS_PER_MODEL:
            least = -(-count // MAX_SHARDS_PER_MODEL)
            raise ConfigError(
                f"shard_size = {study.shard_size}: model {model!r} has {count} points, which "
                f"would make {shards} shards; at most {MAX_SHARDS_PER_MODEL} a model, so "
                f"shard_size must be >= {least} for this grid"
            )
