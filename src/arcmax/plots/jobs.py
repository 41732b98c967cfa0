"""The figures of each plotting job, with their file stems, and saving them to the job's
outputs: what the workflow's scripts call (``workflow/scripts/plot_*.py``).

:func:`trajectory_figures` (Figs. 2-4), :func:`arc_length_figures` (Figs. 5-7 and the fits
of Fig. 9, which it computes) and :func:`summary_figures` (Figs. 8, 10-12) each return
``(stem, figure)`` pairs; :func:`save_all` writes each to the outputs of its stem.  Each
imports the figure modules it draws with when called, so that a job loads only its own (the
trajectory job no pandas).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from matplotlib.figure import Figure

from arcmax.plots.labels import fixed_stem
from arcmax.plots.style import colours_for, save_figure
from arcmax.study import GridPoint

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd


def save_all(
    figures: Sequence[tuple[str, Figure]], paths: Sequence[str | os.PathLike[str]]
) -> None:
    """Save each ``(stem, figure)`` to the paths whose file stem is ``stem``.

    Raises
    ------
    ValueError
        If a path has no figure or a figure has no path.
    """
    by_stem: dict[str, list[str | os.PathLike[str]]] = {}
    for path in paths:
        by_stem.setdefault(Path(path).stem, []).append(path)
    made = {stem for stem, _ in figures}
    if made != set(by_stem):
        raise ValueError(f"figures {sorted(made)} do not match outputs {sorted(by_stem)}")
    for stem, fig in figures:
        save_figure(fig, by_stem[stem])


def trajectory_figures(
    media: Sequence[GridPoint], g: float, angles_deg: Sequence[float]
) -> list[tuple[str, Figure]]:
    """Figs. 2, 3 (one per medium) and 4 (side by side), with their file stems."""
    from arcmax.plots.trajectories import (
        figure_trajectories,
        figure_trajectories_side_by_side,
        trajectory_frames,
    )
    from arcmax.study import trajectory_figure_stem

    if not media:
        return []
    vacuum, paths = trajectory_frames(media, g, angles_deg)
    colours = colours_for(media)
    out = []
    for pt in media:
        stem = trajectory_figure_stem(pt)
        out.append((stem, figure_trajectories(paths[pt], vacuum, pt, g, stem, colours[pt])))
    side = [(pt, paths[pt], colours[pt]) for pt in media]
    out.append((fixed_stem("fig4"), figure_trajectories_side_by_side(side, vacuum, g)))
    return out


def arc_length_figures(
    media: Sequence[GridPoint],
    g: float,
    sweeps: Sequence[pd.DataFrame],
    optima: Sequence[Mapping[str, Any]],
    degrees: Sequence[int],
) -> list[tuple[str, Figure]]:
    """Figs. 5, 6 (one per medium), 7 (together) and 9 (fits), with their file stems."""
    from arcmax.fit import fit_polynomial
    from arcmax.plots.arc_lengths import (
        figure_arc_length,
        figure_arc_length_together,
        figure_fits,
    )
    from arcmax.study import arc_length_figure_stem

    if not media:
        return []
    colours = colours_for(media)
    out = []
    for pt, frame, best in zip(media, sweeps, optima, strict=True):
        stem = arc_length_figure_stem(pt)
        fig = figure_arc_length(frame, pt, g, float(best["theta_max_deg"]), stem, colours[pt])
        out.append((stem, fig))
    curves = [(pt, frame, colours[pt]) for pt, frame in zip(media, sweeps, strict=True)]
    out.append((fixed_stem("fig7"), figure_arc_length_together(curves, g)))
    panels = [
        (
            pt,
            frame,
            [fit_polynomial(frame["theta_rad"], frame["arc_length"], d) for d in degrees],
            colours[pt],
        )
        for pt, frame in zip(media, sweeps, strict=True)
    ]
    out.append((fixed_stem("fig9"), figure_fits(panels, g)))
    return out


def summary_figures(
    maxima: pd.DataFrame, stems: Sequence[str] | None = None
) -> list[tuple[str, Figure]]:
    """The summary figures of a maxima table, with their file stems.

    Parameters
    ----------
    maxima : pandas.DataFrame
        The maxima table (``model, n, v0, g, p, beta, theta_max_deg, ...``; the range
        columns ``range_theta_max_deg`` etc. when the study has them).
    stems : sequence of str, optional
        Exactly the figures to draw (keys of :data:`SUMMARY_FIGURES`); ``None`` draws every
        one that applies to the table (Fig. 11 needs at least 3 distinct beta at each of 3
        neighbouring exponents, sharing a range of beta: :func:`map_refusal`).

    Raises
    ------
    ValueError
        For an unknown stem.  A stem asked for that the table cannot support (Fig. 11 of a
        grid that does not cover the (p, log beta) plane) gives a placeholder figure saying
        why, and a log line.
    """
    from arcmax.plots.summary import SUMMARY_FIGURES, figure_placeholder

    if stems is None:
        chosen = [s for s, (_, why_not) in SUMMARY_FIGURES.items() if why_not(maxima) is None]
    else:
        chosen = list(stems)
        for stem in chosen:
            if stem not in SUMMARY_FIGURES:
                raise ValueError(
                    f"summary figure {stem!r} is unknown; known: {', '.join(SUMMARY_FIGURES)}"
                )
    out = []
    for stem in chosen:
        builder, why_not = SUMMARY_FIGURES[stem]
        reason = why_not(maxima)
        if reason is None:
            out.append((stem, builder(maxima)))
        else:  # asked for, but the table cannot support it: say so in the figure and the log
            print(f"{stem}: not drawn: {reason}")
            out.append((stem, figure_placeholder(stem, reason)))
    return out
