"""The featured points: the media drawn in the single-point figures (Figs. 2-7 and 9)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from arcmax.figures.stems import medium_figures
from arcmax.models import FREE_EXPONENT_MODELS, MODELS, MODELS_WITH_DRAG
from arcmax.study.canonical import canonical_float, canonical_number
from arcmax.study.config import _show
from arcmax.study.errors import ConfigError
from arcmax.study.grid import GridPoint


def _medium_key(point: GridPoint) -> tuple[str, float]:
    """A medium: the drag model, and p (which tells the media of model power apart)."""
    return (point.model, point.p)


def _featured(
    config: Mapping[str, Any],
    points: Sequence[GridPoint],
    row_order: Sequence[GridPoint] | None,
    betas: Sequence[float],
    axes: Mapping[str, tuple[float, ...]],
    g: float,
    warn: Callable[[str], None],
) -> tuple[GridPoint, ...]:
    """The featured points: one per medium (model, and p for power), in grid order.

    With ``plots.featured`` the points at its n (or beta) and v0; otherwise, for a grid, the
    points at its first n (or beta) and first v0; for a sheet (``row_order``), the first row
    of each medium.  Of more than :data:`MAX_FEATURED_EXPONENTS` exponents of ``power`` only
    the first, a middle and the last are featured.  Media left out for want of a point are
    named in one warning, with the figures they lose.
    """
    media = [pt for pt in points if pt.model in MODELS_WITH_DRAG]
    if not media:
        warn(
            "the grid has no point with drag, so the single-point figures (Figs. 2-7 and 9: "
            "trajectories, arc lengths and fits of a medium) are not drawn"
        )
        return ()
    chosen: dict[tuple[str, float], GridPoint] = {}
    featured_cfg = config.get("plots", {}).get("featured")
    if featured_cfg:
        given = [k for k in ("n", "beta") if k in featured_cfg]
        if len(given) != 1:
            raise ConfigError(
                f"plots.featured = {_show(dict(featured_cfg))}: give v0 and exactly one of n "
                "and beta"
            )
        key = given[0]
        target, v0 = canonical_float(featured_cfg[key]), canonical_float(featured_cfg["v0"])
        described = f"{key} = {canonical_number(target)} and v0 = {canonical_number(v0)}"
    elif row_order is None:
        key, target, v0 = _first_featured(axes)
        described = f"the first {key} ({canonical_number(target)}) and v0 ({canonical_number(v0)})"
    else:
        key, target, v0, described = "", 0.0, 0.0, "the first row of each medium"
        for pt in row_order:
            if pt.model in MODELS_WITH_DRAG:
                chosen.setdefault(_medium_key(pt), pt)

    if key:
        # One pass over the points; beta is computed only for a featured beta of an n grid.
        for i, pt in enumerate(points):
            if pt.model not in MODELS_WITH_DRAG or pt.v0 != v0:
                continue
            if key == "n":
                value = pt.n
            else:
                value = betas[i] if betas else canonical_float(pt.beta(g))
            if value == target:
                chosen.setdefault((pt.model, pt.p), pt)
        if not chosen:
            raise ConfigError(
                f"plots.featured = {_show(dict(featured_cfg or {}))}: must be the {key} and v0 "
                "of a grid point with drag"
            )
    spare = set(_spare_exponents(chosen))  # a set: tested once per point below
    for medium in spare:
        del chosen[medium]
    lost: dict[tuple[str, float], GridPoint] = {}
    for pt in media:
        medium = (pt.model, pt.p)
        if medium not in chosen and medium not in lost and medium not in spare:
            lost[medium] = pt
    if lost:
        names = [stem for pt in lost.values() for stem in medium_figures(pt)]
        labels = ", ".join(pt.medium_label for pt in lost.values())
        warn(
            f"plots.featured: no point of {labels} has {described}, so these figures are not "
            f"drawn: {', '.join(names)} (and {labels} are left out of Figs. 4, 7 and 9); set "
            "plots.featured to a point they share, or add it to the grid"
        )
    rank = {model: i for i, model in enumerate(MODELS)}
    return tuple(sorted(chosen.values(), key=lambda pt: (rank[pt.model], pt.n, pt.v0, pt.p)))


#: Most exponents of model ``power`` drawn in the single-point figures (Figs. 2-7 and 9): a map
#: over dozens of exponents features the first, a middle and the last, so that the figures
#: stay few and readable (Fig. 8 and the map, Fig. 11, show every exponent).
MAX_FEATURED_EXPONENTS = 3


def _spare_exponents(chosen: Mapping[tuple[str, float], GridPoint]) -> list[tuple[str, float]]:
    """Power media beyond :data:`MAX_FEATURED_EXPONENTS`: all but the first, middle, last."""
    spare = []
    for free in sorted(FREE_EXPONENT_MODELS, key=MODELS.index):
        ps = sorted(p for model, p in chosen if model == free)
        if len(ps) > MAX_FEATURED_EXPONENTS:
            keep = {ps[0], ps[len(ps) // 2], ps[-1]}
            spare += [(free, p) for p in ps if p not in keep]
    return spare


def _first_featured(axes: Mapping[str, tuple[float, ...]]) -> tuple[str, float, float]:
    """The first n (or beta) and first v0 of the grid, as written: the default featured."""
    key = "n" if "n" in axes else "beta"
    return key, axes[key][0], axes["v0"][0]
