"""The grid of a study: its points, their shards and the study's paths.

A :class:`GridPoint` is one (model, n, v0, p), canonicalised (:mod:`arcmax.study.canonical`);
a :class:`Study` is the validated config (:func:`arcmax.study.load_study` builds it), its
points, their shards and where each file goes.
"""

from __future__ import annotations

import hashlib
import zlib
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from typing import Any

from arcmax.figures.stems import figure_stems
from arcmax.models import FREE_EXPONENT_MODELS, MODEL_EXPONENTS, MODELS, MODELS_WITH_DRAG
from arcmax.study.angles import angles_digest
from arcmax.study.canonical import canonical_float, canonical_number
from arcmax.study.kept import kept_points

#: Default of the config key ``shard_size``: grid points per sweep job, as a target (a
#: model's shards hold half of it to all of it on average, each within ~10% of that mean).
#: At 180 angles a point costs ~3 ms of numerics and a job ~0.6-0.8 s of its own
#: (interpreter, imports, writing, Snakemake's handling), so shards of 400-800 points keep
#: that to a fifth or less: 10^5 points give 128 jobs, 10^4 give 16, 10^3 give 2 (one per
#: core on a laptop).  Measured on the 2-core machine, 10^4 points: 16 shards took 38-40 s
#: of job time where 32 shards of the old default (500) took 50-54 s.  A study smaller
#: than one shard is one job per model.
DEFAULT_SHARD_SIZE = 800


#: canonical_number of the values of recent grid points (bounded: a grid sheet's values may
#: all differ, a grid's repeat along each axis).
_spelled = lru_cache(maxsize=1 << 16)(canonical_number)


@dataclass(frozen=True, order=True)
class GridPoint:
    """One point of a study's grid: a drag model and its parameters, canonicalised.

    Attributes
    ----------
    model : str
        One of :data:`arcmax.models.MODELS`.
    n : float
        Drag strength (0 for vacuum, whose ``n`` is ignored).
    v0 : float
        Launch speed, m/s.
    p : float
        Velocity exponent: 0, 1, 2 for vacuum, linear, quadratic; the configured one for
        ``power``.  Every point has one, so every sweep file sits at the same depth.
    """

    model: str
    n: float
    v0: float
    p: float

    @property
    def wildcards(self) -> dict[str, str]:
        """The path components: ``{"model": ..., "n": ..., "v0": ..., "p": ...}``.

        The numbers spelled by :func:`canonical_number`, through a cache: a grid of 10^6
        points has only a few thousand values.
        """
        return {
            "model": self.model,
            "n": _spelled(self.n),
            "v0": _spelled(self.v0),
            "p": _spelled(self.p),
        }

    @cached_property
    def partition(self) -> str:
        """Hive-style path: ``model=<m>/n=<n>/v0=<v0>/p=<p>`` (computed once per point)."""
        return "/".join(f"{k}={v}" for k, v in self.wildcards.items())

    @cached_property
    def key(self) -> str:
        """The canonical spelling ``<model>/<n>/<v0>/<p>`` that shards hash (see point_key):
        the values of :attr:`wildcards` joined by ``/``."""
        return "/".join(self.wildcards.values())

    @property
    def medium_label(self) -> str:
        """``vacuum``, ``linear``, ``quadratic`` or ``power_p<p>``, for figure names."""
        if self.model in FREE_EXPONENT_MODELS:
            return f"{self.model}_p{canonical_number(self.p)}"
        return self.model

    def engine_kwargs(self, g: float) -> dict[str, Any]:
        """Keyword arguments of :func:`arcmax.sweep` and :func:`arcmax.optimum`."""
        return {
            "model": self.model,
            "n": self.n,
            "v0": self.v0,
            "g": g,
            "p": self.p if self.model in FREE_EXPONENT_MODELS else None,
        }

    def beta(self, g: float) -> float:
        """The drag number ``n v0^p / g``."""
        return self.n * self.v0**self.p / g if self.model in MODELS_WITH_DRAG else 0.0


def make_point(model: str, n: float, v0: float, p: float | None) -> GridPoint:
    """Build a canonical :class:`GridPoint`; vacuum takes ``n = 0``, named models their ``p``."""
    fixed = MODEL_EXPONENTS[model]
    return GridPoint(
        model=model,
        n=canonical_float(n) if model in MODELS_WITH_DRAG else 0.0,
        v0=canonical_float(v0),
        p=canonical_float(fixed if fixed is not None else p),  # type: ignore[arg-type]
    )


@dataclass(frozen=True)
class Study:
    """A validated study: what the pipeline computes and where it writes.

    Attributes
    ----------
    name : str
        The study name; outputs go to ``results/<name>/``.
    g : float
        Gravity, m/s^2.
    points : tuple of GridPoint
        The grid, sorted by model (in :data:`arcmax.models.MODELS` order), n, v0, p.
    angles_deg : tuple of float
        The swept launch angles, degrees.
    fit_degrees : tuple of int
        Degrees of the polynomials fitted to each sweep.
    trajectory_angles_deg : tuple of float
        Launch angles of the trajectory figures, degrees.
    featured : tuple of GridPoint
        The points drawn in the single-point figures (Figs. 2-7, 9): at most one per medium
        (drag model, and p for model power), in grid order; see :func:`load_study`.
    config : dict
        The resolved config: the input with its defaults filled in.
    betas : tuple of float
        For a grid given in ``beta``, the configured drag number of each point, in the order
        of ``points`` (empty for a grid in ``n`` or a sheet): the value the resolved config
        records, before ``n`` was derived from it.
    """

    name: str
    g: float
    points: tuple[GridPoint, ...]
    angles_deg: tuple[float, ...]
    fit_degrees: tuple[int, ...]
    trajectory_angles_deg: tuple[float, ...]
    featured: tuple[GridPoint, ...]
    config: dict[str, Any] = field(compare=False, repr=False)
    betas: tuple[float, ...] = field(default=(), compare=False, repr=False)
    shard_size: int = DEFAULT_SHARD_SIZE
    keep_sweeps: int = 1

    @property
    def root(self) -> str:
        """``results/<name>``."""
        return f"results/{self.name}"

    @property
    def media(self) -> tuple[GridPoint, ...]:
        """The featured points, one per medium: the media of Figs. 2-7 and 9."""
        return self.featured

    @cached_property
    def shards(self) -> dict[tuple[str, str], tuple[GridPoint, ...]]:
        """The sweep jobs: ``(model, shard id) -> points``, each shard sorted by (n, v0, p).

        See :func:`shard_points`: the shard of a point depends only on the point itself and on
        the number of shards of its model, a power of two, so it is stable under changes of
        other grid values.  Only non-empty shards are listed; keys are sorted.
        """
        return shard_points(self.points, self.shard_size)

    @property
    def thins_sweeps(self) -> bool:
        """Whether the study keeps fewer sweeps than it computes (``keep_sweeps != 1``)."""
        return self.keep_sweeps != 1

    @cached_property
    def kept_shards(self) -> dict[tuple[str, str], tuple[GridPoint, ...]]:
        """The shards whose sweeps are kept, each with its kept points (:func:`kept_points`).

        All of :attr:`shards` for ``keep_sweeps = 1``; shards without a kept point are left
        out, so ``keep_sweeps = 0`` gives none.
        """
        kept = set(kept_points(self.points, self.keep_sweeps))
        out = {}
        for key, pts in self.shards.items():
            mine = tuple(pt for pt in pts if pt in kept)
            if mine:
                out[key] = mine
        return out

    def work_sweep_path(self, shard: tuple[str, str]) -> str:
        """Where the sweep job writes a shard's full sweep: :meth:`sweep_path`, or for a study
        that thins its sweeps ``results/<study>/temp/sweeps/...``, a temporary file that
        Snakemake deletes once the fits, the maxima and the figures have read it."""
        if not self.thins_sweeps:
            return self.sweep_path(shard)
        return self.sweep_path(shard, root=f"{self.root}/temp")

    @cached_property
    def beta_of(self) -> dict[GridPoint, float]:
        """Each point's configured drag number, for a grid in ``beta`` (:attr:`betas`).

        Empty for a grid in ``n`` or a sheet, whose beta is ``n v0^p / g``
        (:meth:`GridPoint.beta`).  For a grid in beta this, not ``n v0^p / g``, is the data's
        beta column: each point's ``n`` was derived from it and rounded, so the two differ in
        the last bits.
        """
        return dict(zip(self.points, self.betas, strict=True)) if self.betas else {}

    @cached_property
    def shard_of(self) -> dict[GridPoint, tuple[str, str]]:
        """The shard ``(model, shard id)`` of each point."""
        return {pt: key for key, pts in self.shards.items() for pt in pts}

    def sweep_path(self, shard: tuple[str, str], root: str | None = None) -> str:
        """``results/<study>/sweeps/model=<m>/shard-<id>.parquet``."""
        model, ident = shard
        return f"{self.root if root is None else root}/sweeps/model={model}/shard-{ident}.parquet"

    def optimum_path(self, shard: tuple[str, str], root: str | None = None) -> str:
        """``results/<study>/optima/model=<m>/shard-<id>.parquet``."""
        model, ident = shard
        return f"{self.root if root is None else root}/optima/model={model}/shard-{ident}.parquet"

    @property
    def angles_sha256(self) -> str:
        """:func:`angles_digest` of the swept angles."""
        return angles_digest(self.angles_deg)

    def expected_shards(self) -> dict[str, dict[str, Any]]:
        """What each shard file must hold, by the sweep job's path (:meth:`work_sweep_path`;
        optima: same id, ``optima/``).

        ``{"model", "shard", "points": count, "points_sha256": points_digest}``; with
        :attr:`g` and :attr:`angles_sha256` this is what study-wide jobs check every shard's
        metadata against (``arcmax.data.shards``).
        """
        return {
            self.work_sweep_path(key): {
                "model": key[0],
                "shard": key[1],
                "points": len(pts),
                "points_sha256": points_digest(pts),
            }
            for key, pts in self.shards.items()
        }

    @cached_property
    def distinct_p(self) -> tuple[float, ...]:
        """Distinct exponents of the points with drag."""
        return tuple(sorted({pt.p for pt in self.points if pt.model in MODELS_WITH_DRAG}))

    @cached_property
    def distinct_beta(self) -> tuple[float, ...]:
        """Distinct drag numbers (12 significant digits) of the points with drag."""
        return tuple(
            sorted(
                {
                    canonical_float(pt.beta(self.g))
                    for pt in self.points
                    if pt.model in MODELS_WITH_DRAG
                }
            )
        )

    def figure_stems(self) -> dict[str, list[str]]:
        """Figure file stems (no extension) by plotting rule (see :func:`figure_stems`)."""
        return figure_stems(self.media, self.distinct_p, self.distinct_beta, OPTIMUM_OBJECTIVES)

    def figure_paths(
        self, rule: str | None = None, ext: Iterable[str] = ("png", "pdf"), root: str | None = None
    ) -> list[str]:
        """Paths of the figures of one plotting rule (or all), in each format of ``ext``.

        ``root`` replaces ``results/<study>`` (e.g. by ``results/{study}`` in rule outputs).
        """
        stems = self.figure_stems()
        chosen = stems[rule] if rule else [s for group in stems.values() for s in group]
        exts = tuple(ext)
        base = self.root if root is None else root
        return [f"{base}/figures/{stem}.{e}" for stem in chosen for e in exts]


#: The objectives whose optimum the sweep jobs refine (arcmax.api.optima); "range" adds the
#: range_* columns of the optima and maxima tables and Fig. 12.
OPTIMUM_OBJECTIVES: tuple[str, ...] = ("arc_length", "range")


def point_key(point: GridPoint) -> str:
    """The canonical spelling of a point, ``<model>/<n>/<v0>/<p>``: what shards hash."""
    return point.key


#: Most shards of one model: shard ids have four digits (``shard-0000``, the workflow's
#: wildcard ``[0-9]{4}``), and the power of two at or below 10^4 is 8192.  Validation refuses
#: a ``shard_size`` that would need more.
MAX_SHARDS_PER_MODEL = 8192


def shard_count(points_of_model: int, shard_size: int) -> int:
    """Shards of one model: the power of two at or above ``ceil(points / shard_size)``.

    A power of two changes only when a model's point count crosses a doubling, so adding or
    removing a grid value almost never changes it (and with it every point's shard).
    """
    need = max(1, -(-points_of_model // max(1, shard_size)))
    return 1 << (need - 1).bit_length()


def shard_points(
    points: Iterable[GridPoint], shard_size: int
) -> dict[tuple[str, str], tuple[GridPoint, ...]]:
    """Assign points to shards: ``crc32(point_key) mod shard_count`` within each model.

    The shard of a point is a function of the point and its model's shard count only, so
    changing, adding or removing a grid value changes exactly the shards that held the old or
    now hold the new points (unless the model's point count crosses a power of two times
    ``shard_size``, when every shard of that model is re-cut).  Shard ids are four-digit
    (``0000``); within a shard points are sorted by (n, v0, p).
    """
    by_model: dict[str, list[GridPoint]] = {}
    for pt in points:
        by_model.setdefault(pt.model, []).append(pt)
    out: dict[tuple[str, str], list[GridPoint]] = {}
    for model in sorted(by_model, key=lambda m: MODELS.index(m)):
        pts = by_model[model]
        count = shard_count(len(pts), shard_size)
        for pt in pts:
            k = zlib.crc32(point_key(pt).encode()) % count
            out.setdefault((model, f"{k:04d}"), []).append(pt)
    return {
        key: tuple(sorted(out[key], key=lambda pt: (pt.n, pt.v0, pt.p))) for key in sorted(out)
    }


def points_digest(points: Iterable[GridPoint]) -> str:
    """SHA-256 of the points' canonical keys, one a line, in the given order."""
    return hashlib.sha256("\n".join(point_key(pt) for pt in points).encode()).hexdigest()
