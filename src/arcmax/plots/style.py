"""The look of every figure, and how figures are saved.

Holds the Matplotlib settings (:data:`RC_PARAMS`), one colour per model
(:data:`MODEL_COLOURS`; the exponents of model ``power`` are shades of its green), the markers
of launch speeds, the limits that keep large studies readable (:data:`MAX_COLUMNS`,
:data:`MAX_CURVES`, :data:`RASTERIZE_ABOVE`), the panel grid of multi-panel figures, and
:func:`save_figure`, which writes PNG and PDF atomically and byte-reproducibly (fixed PDF
creation date and producer, fixed PNG software tag, fixed SVG hash salt).

Importing this module applies :data:`RC_PARAMS` to Matplotlib's global ``rcParams``; besides
the Agg backend, which the package's ``__init__`` selects, nothing else in the package changes
global state.  It stays an import side effect on purpose: :mod:`arcmax.science.findings`
imports :data:`PNG_METADATA` from :mod:`arcmax.plots` after it has drawn its first figure and
before it draws the others, so those figures are drawn with these settings.  Applying them
later (in a ``style()`` context, or on this package's first figure) would change the bytes of
the findings figures.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure

from arcmax.io import atomic_output
from arcmax.models import (
    FREE_EXPONENT_MODELS,
    MODEL_COLOURS,  # one colour per model, from the models table
)
from arcmax.study import GridPoint

#: Markers that tell launch speeds apart where several share a figure.
V0_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
#: Most panels in one row of a multi-panel figure.
MAX_COLUMNS = 3
#: Most curves (fixed-beta lines in Fig. 8, exponents in Figs. 10 and 12) drawn one by one;
#: more and they become a colour scale.
MAX_CURVES = 12
#: Most exponents of model ``power`` drawn as shades of its green, each named in the legend;
#: with more, nearly equal greens cannot be told apart, so the exponents take the sequential
#: colour map :data:`EXPONENT_CMAP` over ``p`` with a colour bar (Figs. 10 and 12), while the
#: named models keep their own colours.
MAX_NAMED_EXPONENTS = 5
#: The colour map of ``p`` where there are many exponents: cividis (perceptually uniform,
#: legible to colour-blind readers) without its palest fifth, which fades into white; it
#: holds neither the red of linear nor the purple of quadratic drag.
EXPONENT_CMAP = ListedColormap(plt.get_cmap("cividis")(np.linspace(0.0, 0.8, 256)), "arcmax_p")
#: Above this many points a scatter is rasterized inside the PDF (vector files stay small).
RASTERIZE_ABOVE = 2000

#: Matplotlib settings of every figure; ``svg.hashsalt`` makes SVG ids reproducible too.
RC_PARAMS = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "legend.framealpha": 0.9,
    "svg.hashsalt": "arcmax",
    "pdf.compression": 6,
}
#: Metadata that keeps PNG and PDF bytes identical between runs.
PNG_METADATA = {"Software": "arcmax (matplotlib)"}
PDF_METADATA = {"Creator": "arcmax", "Producer": "arcmax (matplotlib)", "CreationDate": None}

# Global, at import: see the module docstring for why.
plt.rcParams.update(RC_PARAMS)


def model_colour(model: str, p: float | None = None, ps: Sequence[float] = ()) -> str | tuple:
    """The colour of a model; for ``power``, a shade of green set by ``p``'s rank in ``ps``."""
    if model not in FREE_EXPONENT_MODELS or p is None or len(ps) <= 1:
        return MODEL_COLOURS[model]
    ranks = sorted(ps)
    shade = 0.45 + 0.5 * ranks.index(p) / (len(ranks) - 1)
    return plt.get_cmap("Greens")(shade)


def grid_shape(k: int, max_cols: int = MAX_COLUMNS) -> tuple[int, int]:
    """Rows and columns for ``k`` panels, at most ``max_cols`` a row."""
    cols = min(max(k, 1), max_cols)
    return math.ceil(max(k, 1) / cols), cols


#: Blank kept above and below a trimmed figure's content, inches (:func:`trim_height`).
TRIM_PAD_IN = 0.08


def trim_height(fig: Figure, pad_in: float = TRIM_PAD_IN) -> None:
    """Shrink ``fig``'s height to its content, for figures of equal-aspect panels.

    Constrained layout gives an equal-aspect panel a slot as high as the figure allows and
    draws the panel, as wide as the figure's width allows, in the middle of it: the rest of
    the slot is left blank, as bands above and below each row of panels (under the
    suptitle, between rows, above the bottom edge; 0.4 in under Fig. 4's title).  This lays
    the figure out once, finds the heights that its content covers (every visible axes with
    its titles, ticks and labels, and the suptitle), and takes the blank between them and
    the edges off the height, keeping ``pad_in`` of each gap.  The layout is solved again
    when the figure is saved, with the same panels: only blank was taken away, so the width
    still binds them (``tests/test_plots.py`` checks the panels' widths and the blank rows
    of the saved files).  One layout pass, about 0.1 s a figure.  The figure keeps its width
    and its layout engine.
    """
    axes = [ax for ax in fig.axes if ax.get_visible()]
    if not axes:
        return
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    boxes = [ax.get_tightbbox(renderer) for ax in axes]
    if fig._suptitle is not None:  # where Matplotlib keeps it
        boxes.append(fig._suptitle.get_window_extent(renderer))
    height = fig.get_figheight()
    edges = [0.0]  # the blank gaps run between these, in inches from the bottom edge
    for y0, y1 in sorted((b.y0 / fig.dpi, b.y1 / fig.dpi) for b in boxes):
        if y0 > edges[-1]:
            edges += [y0, y1]
        else:
            edges[-1] = max(edges[-1], y1)
    edges.append(height)
    excess = sum(max(edges[i + 1] - edges[i] - pad_in, 0.0) for i in range(0, len(edges), 2))
    fig.set_figheight(height - excess)


def save_figure(fig: Figure, paths: Sequence[str | os.PathLike[str]]) -> None:
    """Save ``fig`` to each path (format from the suffix), atomically and reproducibly."""
    for path in paths:
        fmt = Path(path).suffix.lstrip(".")
        metadata = {"png": PNG_METADATA, "pdf": PDF_METADATA}.get(fmt)
        with atomic_output(path) as tmp:
            fig.savefig(tmp, format=fmt, metadata=metadata)
        # The first save has laid the figure out; keep that layout for the other formats
        # rather than solving it again (a quarter of a plot job's time).
        _drop_layout_engine(fig)
    plt.close(fig)


def _drop_layout_engine(fig: Figure) -> None:
    """Remove ``fig``'s layout engine, keeping the layout it last computed.

    Not ``set_layout_engine("none")``: that leaves a placeholder engine, and
    ``Figure.savefig`` draws a figure that has any engine twice, once without output to let
    the engine run (the placeholder does nothing) and once for the file.  With no engine
    the later formats are drawn once, to the same bytes.  ``set_layout_engine(None)``
    removes the engine unless the rcParams ask for one, hence the context.
    """
    with plt.rc_context({"figure.autolayout": False, "figure.constrained_layout.use": False}):
        fig.set_layout_engine(None)


def colours_for(points: Sequence[GridPoint]) -> Mapping[GridPoint, Any]:
    """The colour of each point: its model's, power shaded by p."""
    ps = sorted({pt.p for pt in points if pt.model in FREE_EXPONENT_MODELS})
    return {pt: model_colour(pt.model, pt.p, ps) for pt in points}
