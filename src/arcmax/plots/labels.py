"""The words on the figures: titles from the figure table, names of media, captions of a point.

Titles come from the figure table, :mod:`arcmax.figures`, which also gives the report its
labels and captions; so do the file stems of the figures drawn once per study
(:func:`fixed_stem`), so that no stem is spelled out here.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from typing import Any

from matplotlib.figure import Figure

from arcmax.figures import FIGURES, figure_label
from arcmax.models import FREE_EXPONENT_MODELS, MODEL_LABELS
from arcmax.study import GridPoint, canonical_number


def fixed_stem(key: str) -> str:
    """The file stem of figure ``key`` of :data:`arcmax.figures.FIGURES`, drawn once a study.

    Such a figure (Figs. 4 and 7 to 12) has no medium in its name: its pattern is its stem,
    spelled literally.

    Raises
    ------
    KeyError
        If the table has no figure ``key``.
    ValueError
        If its pattern is not a literal stem (a figure drawn once per medium).
    """
    by_key = {fig.key: fig for fig in FIGURES}
    if key not in by_key:
        raise KeyError(f"figure {key!r} is not in arcmax.figures.FIGURES")
    fig = by_key[key]
    if not fig.matches(fig.pattern):
        raise ValueError(f"figure {key!r} has one stem per medium ({fig.pattern}), not one stem")
    return fig.pattern


def medium_name(model: str, p: float, spell_p: Callable[[float], str] = canonical_number) -> str:
    """A medium in a legend: ``linear``, ``quadratic``, ``power p = 1.5`` or ``vacuum``.

    Parameters
    ----------
    model : str
        The drag model.
    p : float
        Its velocity exponent; named only for model ``power``.
    spell_p : callable, optional
        How ``p`` is written: the grid's :func:`arcmax.study.canonical_number` (``1.0``,
        ``1.5``), as the figures of featured media (Figs. 2-7) write it, or ``"{:g}".format``
        (``1``, ``1.5``; six significant digits), as the summary figures (8, 10) write it.
    """
    if model in FREE_EXPONENT_MODELS:
        return f"{MODEL_LABELS[model]} p = {spell_p(p)}"
    return model


def point_caption(point: GridPoint, g: float) -> str:
    """``n = 1, v0 = 1 m/s, g = 1 m/s²`` for titles."""
    return f"n = {point.n:g}, v$_0$ = {point.v0:g} m/s, g = {g:g} m/s$^2$"


def wrap(text: str, width_in: float, fontsize: float = 10.0) -> str:
    """Wrap each line of ``text`` to fit ``width_in`` inches at ``fontsize`` points."""
    chars = max(24, int(width_in * 72 / (0.52 * fontsize)))
    out = []
    for line in text.split("\n"):
        # Mathtext ($...$) must not be split; keep each $...$ run in one word.
        out.append(
            "\n".join(textwrap.wrap(line, chars, break_long_words=False, break_on_hyphens=False))
        )
    return "\n".join(out)


def set_title(fig: Figure, stem: str, detail: str = "", axes: Any = None) -> None:
    """The table's label as the title (wrapped to the figure's width), ``detail`` below it."""
    text = figure_label(stem) + (f"\n({detail})" if detail else "")
    width = fig.get_figwidth()
    if axes is not None:
        axes.set_title(wrap(text, width * 0.9))
    else:
        fig.suptitle(wrap(text, width * 0.95), fontsize=10)
