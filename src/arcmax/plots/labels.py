"""The words on the figures: titles from the figure table, names of media, captions of a point.

Titles come from the figure table, :mod:`arcmax.figures`, which also gives the report its
labels and captions; so do the file stems of the figures drawn once per study
(:func:`fixed_stem`), so that no stem is spelled out here.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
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


def n_unit(p: float, math: bool = True) -> str:
    """The SI unit of the drag strength ``n`` for velocity exponent ``p``.

    ``F/m = -n |v|^(p-1) v`` is an acceleration, so ``n`` has units ``m^(1-p) s^(p-2)``:
    ``1/s`` for linear drag (p = 1), ``1/m`` for quadratic (p = 2), ``m^-0.5 s^-0.5`` for
    p = 1.5.  ``math`` gives Matplotlib mathtext (``m$^{-0.5}$ s$^{-0.5}$``), else plain
    text; ``""`` for p = 0 (vacuum, no drag strength).
    """
    if p == 0:
        return ""
    if p == 1:
        return "1/s"
    if p == 2:
        return "1/m"
    parts = []
    for base, power in (("m", 1 - p), ("s", p - 2)):
        if power == 0:
            continue
        if power == 1:
            parts.append(base)
        else:
            parts.append(f"{base}$^{{{power:g}}}$" if math else f"{base}^{power:g}")
    return " ".join(parts)


#: The unit of ``n`` in a figure of media of several exponents: the general form.
N_UNIT_GENERAL = "m$^{1-p}$ s$^{p-2}$"


def point_caption(point: GridPoint, g: float) -> str:
    """``n = 0.004 1/m, v0 = 40 m/s, g = 9.81 m/s²`` for titles, ``n`` in its model's unit."""
    n = f"n = {point.n:g} {n_unit(point.p)}".rstrip()
    return f"{n}, v$_0$ = {point.v0:g} m/s, g = {g:g} m/s$^2$"


def media_caption(points: Sequence[GridPoint], g: float) -> str:
    """:func:`point_caption` of the first point, for a figure of several media: their ``n`` in
    the unit of each, named once when they share it, as ``m^(1-p) s^(p-2)`` when not."""
    first = points[0]
    if len({pt.p for pt in points}) == 1:
        return point_caption(first, g)
    return f"n = {first.n:g} {N_UNIT_GENERAL}, v$_0$ = {first.v0:g} m/s, g = {g:g} m/s$^2$"


def _visible_length(word: str) -> int:
    """Characters of ``word`` as drawn: mathtext's ``$``, ``^``, ``_`` and braces take no room
    (``m$^{-0.5}$`` draws four characters, ``v$_0$`` two)."""
    return len(re.sub(r"[$^_{}]", "", word))


def wrap(text: str, width_in: float, fontsize: float = 10.0) -> str:
    """Wrap each line of ``text`` to fit ``width_in`` inches at ``fontsize`` points.

    Words are never split, so a mathtext run (``$...$``) stays whole; a word's width is that
    of its characters as drawn (:func:`_visible_length`).
    """
    chars = max(24, int(width_in * 72 / (0.52 * fontsize)))
    out = []
    for line in text.split("\n"):
        rows: list[list[str]] = [[]]
        used = 0
        for word in line.split():
            size = _visible_length(word)
            if rows[-1] and used + 1 + size > chars:
                rows.append([])
                used = 0
            used += size + (1 if rows[-1] else 0)
            rows[-1].append(word)
        out.append("\n".join(" ".join(row) for row in rows))
    return "\n".join(out)


def set_title(fig: Figure, stem: str, detail: str = "", axes: Any = None) -> None:
    """The table's label as the title (wrapped to the figure's width), ``detail`` below it."""
    text = figure_label(stem) + (f"\n({detail})" if detail else "")
    width = fig.get_figwidth()
    if axes is not None:
        axes.set_title(wrap(text, width * 0.9))
    else:
        fig.suptitle(wrap(text, width * 0.95), fontsize=10)
