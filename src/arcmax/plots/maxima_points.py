"""The maxima table's points as the summary figures group and colour them: equal drag
numbers grouped (:func:`rounded`), curves thinned evenly (:func:`pick_evenly`), the colour
scales of beta and of the exponents of power-law drag, and the vacuum optimum."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm, Normalize
from matplotlib.figure import Figure

from arcmax.models import FREE_EXPONENT_MODELS
from arcmax.plots.reference import THETA_VACUUM_DEG
from arcmax.plots.style import EXPONENT_CMAP, MAX_NAMED_EXPONENTS, MODEL_COLOURS, model_colour


def rounded(values: Any, digits: int = 12) -> np.ndarray:
    """Values rounded to ``digits`` significant digits, to group equal betas (12, as
    :func:`arcmax.study.canonical_number` spells grid values)."""
    arr = np.asarray(values, dtype=float)
    with np.errstate(divide="ignore"):
        scale = np.where(arr > 0, 10.0 ** (digits - 1 - np.floor(np.log10(np.abs(arr)))), 1.0)
    return np.round(arr * scale) / scale


def pick_evenly(values: Sequence[float], k: int) -> list[float]:
    """At most ``k`` of the sorted ``values``, evenly spread by rank, the ends included."""
    values = sorted(values)
    if len(values) <= k:
        return values
    idx = np.unique(np.round(np.linspace(0, len(values) - 1, k)).astype(int))
    return [values[i] for i in idx]


def beta_norm(betas: Any) -> Normalize:
    """The logarithmic colour scale of the positive ``betas`` (a decade each side of one)."""
    positive = np.asarray(betas, dtype=float)
    positive = positive[positive > 0]
    if positive.size == 0:
        return LogNorm(1e-3, 1e3)
    lo, hi = float(positive.min()), float(positive.max())
    if lo == hi:
        lo, hi = lo / 10, hi * 10
    return LogNorm(lo, hi)


def vacuum_theta(maxima: pd.DataFrame) -> float:
    """The vacuum optimum: the table's, else the closed form's."""
    vacuum = maxima[maxima["model"] == "vacuum"]
    return float(vacuum["theta_max_deg"].iloc[0]) if len(vacuum) else THETA_VACUUM_DEG


def with_drag(maxima: pd.DataFrame) -> pd.DataFrame:
    """The points with drag (not vacuum, beta > 0)."""
    return maxima[(maxima["model"] != "vacuum") & (maxima["beta"] > 0)]


def group_colours(groups: Sequence[tuple[str, float]]) -> tuple[dict, Normalize | None]:
    """Colours of (model, p) groups, and the norm of the colour bar of p if there is one.

    The named models (linear, quadratic) keep their own colours.  The exponents of model
    ``power`` are shades of its green while there are at most :data:`MAX_NAMED_EXPONENTS`;
    with more they take :data:`EXPONENT_CMAP` over their range of p, and the norm returned
    is that of its colour bar (``None`` otherwise).
    """
    ps = sorted({p for m, p in groups if m in FREE_EXPONENT_MODELS})
    if len(ps) <= MAX_NAMED_EXPONENTS:
        return {(m, p): model_colour(m, p, ps) for m, p in groups}, None
    norm = Normalize(ps[0], ps[-1])
    return {
        (m, p): EXPONENT_CMAP(norm(p)) if m in FREE_EXPONENT_MODELS else MODEL_COLOURS[m]
        for m, p in groups
    }, norm


def exponent_bar(fig: Figure, ax: Any, norm: Normalize) -> Any:
    """The colour bar of the exponents of model ``power``."""
    bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=EXPONENT_CMAP), ax=ax, pad=0.01)
    bar.set_label("velocity exponent p of power-law drag")
    return bar
