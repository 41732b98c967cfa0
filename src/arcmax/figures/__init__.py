"""The figure table: every figure's file stem, number, title and caption, defined once.

The plotting code (:mod:`arcmax.plots`) takes each figure's title from here, the report takes
each entry's label (``"Figure 5: arc length against launch angle, linear drag"``) and caption
from here, so that a figure, its title and its caption cannot drift apart.  The report's
caption files (``workflow/report/figures/<key>.rst``) are generated from this table by
``python -m arcmax.figures workflow/report/figures``; a test fails when they are stale.

The file stems of a grid point's figures are :mod:`arcmax.figures.stems`; the drawing is
:mod:`arcmax.plots`.  Standard library only: the Snakemake process imports it to label report
entries.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from arcmax.models import MODEL_PATTERN


@dataclass(frozen=True)
class FigureDef:
    """One kind of figure.

    Attributes
    ----------
    key : str
        Short name; also the name of its caption file, ``<key>.rst``.
    pattern : str
        Regular expression that the file stem fully matches; a group ``medium`` (a medium
        label such as ``linear`` or ``power_p1.5``) fills ``{medium}`` in the title.
    number : str
        ``"Figure 5"`` for the paper's numbered figures, ``""`` otherwise.
    title : str
        What the figure shows, as a phrase (``{medium}`` for the medium's name).
    caption : str
        reStructuredText caption for the report: what is drawn, how, in which units.
    rule : str
        The plotting rule that makes it.
    """

    key: str
    pattern: str
    number: str
    title: str
    caption: str
    rule: str

    def matches(self, stem: str) -> re.Match[str] | None:
        return re.fullmatch(self.pattern, stem)


#: A medium's label in a file stem: a model of the models table, and for a model with a free
#: exponent its ``p`` (``linear``, ``power_p1.5``).
_MEDIUM = r"(?P<medium>(?:" + MODEL_PATTERN + r")(?:_p[0-9][0-9.e+-]*)?)"

#: The figures, in report order.
FIGURES: tuple[FigureDef, ...] = (
    FigureDef(
        "fig2",
        r"fig2_trajectories_(?P<medium>linear)",
        "Figure 2",
        "trajectories against vacuum, {medium}",
        "The paper's Figure 2. Paths ``y(x)`` with linear drag (solid, red) and in vacuum "
        "(dashed, black) at the configured launch angles, labelled at each vacuum apex; axes "
        "in metres on an equal scale. Drag shortens the range, lowers the apex and makes the "
        "descent steeper than the ascent.",
        "plot_trajectories",
    ),
    FigureDef(
        "fig3",
        r"fig3_trajectories_(?P<medium>quadratic)",
        "Figure 3",
        "trajectories against vacuum, {medium}",
        "The paper's Figure 3. Paths with quadratic drag (solid, purple) and in vacuum "
        "(dashed, black) at the configured launch angles, labelled at each vacuum apex; axes "
        "in metres on an equal scale.",
        "plot_trajectories",
    ),
    FigureDef(
        "trajectories_power",
        r"trajectories_" + _MEDIUM,
        "",
        "trajectories against vacuum, {medium}",
        "As the paper's Figures 2 and 3, for power-law drag ``F/m = -n |v|^(p-1) v`` (the "
        "exponent ``p`` is in the title): paths with drag (solid, green) and in vacuum "
        "(dashed, black) at the configured launch angles; axes in metres on an equal scale.",
        "plot_trajectories",
    ),
    FigureDef(
        "fig4",
        r"fig4_trajectories_side_by_side",
        "Figure 4",
        "trajectories in each medium against vacuum",
        "The paper's Figure 4. One panel per featured medium (at most three panels a row), "
        "each with its paths (solid) against vacuum (dashed) at the same launch angles, n, v0 "
        "and g; all panels share their axes, in metres.",
        "plot_trajectories",
    ),
    FigureDef(
        "fig5",
        r"fig5_arc_length_(?P<medium>linear)",
        "Figure 5",
        "arc length against launch angle, {medium}",
        "The paper's Figure 5. Arc length (m) against launch angle (degrees) with linear drag, "
        "one dot per swept angle. The inset lists the rows around the largest swept arc "
        "length (highlighted), as the paper's inset does; the dotted vertical line is the "
        "engine's refined maximising angle.",
        "plot_arc_lengths",
    ),
    FigureDef(
        "fig6",
        r"fig6_arc_length_(?P<medium>quadratic)",
        "Figure 6",
        "arc length against launch angle, {medium}",
        "The paper's Figure 6. As Figure 5, for quadratic drag: arc length (m) against launch "
        "angle (degrees), the rows around the grid maximum in the inset, the refined maximum "
        "dotted.",
        "plot_arc_lengths",
    ),
    FigureDef(
        "arc_length_power",
        r"arc_length_" + _MEDIUM,
        "",
        "arc length against launch angle, {medium}",
        "As the paper's Figure 5, for power-law drag (the exponent is in the title): arc "
        "length (m) against launch angle (degrees), the rows around the grid maximum in the "
        "inset, the refined maximum dotted.",
        "plot_arc_lengths",
    ),
    FigureDef(
        "fig7",
        r"fig7_arc_length_together",
        "Figure 7",
        "arc length against launch angle, all media with drag",
        "The paper's Figure 7. Arc length (m) against launch angle (degrees) of every featured "
        "medium on one axes, one dot per swept angle (linear red, quadratic purple, power "
        "shades of green).",
        "plot_arc_lengths",
    ),
    FigureDef(
        "fig8",
        r"fig8_theta_max_vs_exponent",
        "Figure 8",
        "maximising angle against the drag's velocity exponent",
        "The paper's Figure 8. The refined maximising angle (degrees) against the velocity "
        "exponent ``p`` of the drag (0 vacuum, 1 linear, 2 quadratic, others model "
        "``power``), one dot per grid point, coloured by the drag number "
        "``beta = n v0^p / g`` on a log colour scale (colour bar); the marker shape is the "
        "launch speed where the grid has several, each later speed drawn smaller inside the "
        "earlier, since theta* depends on beta alone and their points coincide (a single beta "
        "is named in the legend instead, and a single point per medium is named beside it). "
        "Lines join only points of one beta, where the grid holds that beta at three or more "
        "exponents: a curve of theta* against p at fixed beta (at most 12, spread over beta). "
        "The dashed line is the vacuum optimum, 56.4658 degrees, and the black star at p = 0 "
        "the study's vacuum points, if it has any.",
        "plot_summary",
    ),
    FigureDef(
        "fig9",
        r"fig9_fits",
        "Figure 9",
        "polynomial fits of arc length against angle, and their residuals",
        "The paper's Figure 9, one panel per featured medium (at most three a row). Top: the "
        "sweep (dots) and each fitted polynomial of arc length against angle (fitted in radians, "
        "as the paper's; the axis in degrees; one "
        "coloured line style per degree; the legend gives each fit's maximising angle and "
        "RMS residual). Bottom: the absolute residual, data minus fit, on a logarithmic axis "
        "in a length unit chosen for the data (given on the axis). The paper's cubic puts "
        "the linear-drag maximum at 56.73 degrees against the true 60.30.",
        "plot_arc_lengths",
    ),
    FigureDef(
        "fig10",
        r"fig10_theta_max_vs_beta",
        "Figure 10",
        "maximising angle against the drag number beta",
        "The refined maximising angle (degrees) against the drag number "
        "``beta = n v0^p / g`` (log axis). Open markers are the study's grid points, one colour "
        "per model and exponent (for more than five exponents of power-law drag, a colour "
        "scale of p with its colour bar, the named models keeping their colours, drawn on "
        "top), marker shape the launch speed. Points of different (n, v0) with one beta "
        "coincide: theta* depends on beta alone. Where the study has few beta values, thin "
        "lines show the engine's theta*(beta) for the same models over beta from 1e-3 to "
        "1e3. The dashed line is the vacuum optimum (beta = 0), 56.4658 degrees. For "
        "exponents p from 2.2 to 4 a dotted line in the exponent's colour marks theta_inf(p), "
        "the limit of theta* as beta grows without bound (the optimum of the flight from "
        "infinite launch speed); for p <= 2 theta* goes to 90 degrees.",
        "plot_summary",
    ),
    FigureDef(
        "fig11",
        r"fig11_theta_max_map",
        "Figure 11",
        "maximising angle over the drag exponent and the drag number",
        "The refined maximising angle theta* (degrees, colour) over the velocity exponent "
        "``p`` and ``log10 beta``, interpolated linearly between the study's grid points "
        "(dots where there are few), with labelled contours. Drawn only where the points cover "
        "that plane: at least 3 distinct beta at each of 3 neighbouring exponents, sharing a "
        "range of beta; otherwise the figure says why. The bold white contour is the "
        "vacuum value 56.4658 degrees (named in the legend): in the hatched region below it "
        "(on its weak-drag side) drag lowers the optimum below vacuum. Dashed vertical lines "
        "mark linear (p = 1) and quadratic (p = 2) drag.",
        "plot_summary",
    ),
    FigureDef(
        "fig12",
        r"fig12_arc_vs_range",
        "Figure 12",
        "arc-length and range optima against beta",
        "The angle that maximises the arc length (solid) and the angle that maximises the "
        "range (dashed) against the drag number beta (log axis), one panel per model (power: "
        "one colour per exponent). Dots are the study's points; where a model has few beta "
        "values, thin lines show the engine's optima over beta from 1e-3 to 1e3. As drag "
        "grows the arc-length optimum rises towards the vertical while the range optimum "
        "falls; the dotted lines are their vacuum values, 56.4658 and 45 degrees.",
        "plot_summary",
    ),
)

_BY_KEY = {fig.key: fig for fig in FIGURES}


def medium_title(label: str) -> str:
    """``linear drag``, ``quadratic drag``, ``power-law drag, p = 1.5`` or ``vacuum``."""
    if label.startswith("power_p"):
        return f"power-law drag, p = {label[len('power_p') :]}"
    return "vacuum" if label == "vacuum" else f"{label} drag"


def medium_figure_stem(kind: str, medium: str) -> str:
    """The file stem of a single-medium figure: ``kind`` is ``"trajectories"`` or
    ``"arc_length"``, ``medium`` a medium label (``linear``, ``power_p1.5``).

    The media the paper drew have its figure numbers, read from :data:`FIGURES`
    (``fig2_trajectories_linear``, ``fig6_arc_length_quadratic``); every other medium gets
    ``<kind>_<medium>``.
    """
    for fig in FIGURES:
        if fig.number and fig.matches(stem := f"{fig.key}_{kind}_{medium}"):
            return stem
    return f"{kind}_{medium}"


def figure_def(stem: str) -> FigureDef:
    """The :class:`FigureDef` of a file stem.

    Raises
    ------
    KeyError
        If no figure of the table has this stem.
    """
    for fig in FIGURES:
        if fig.matches(stem):
            return fig
    raise KeyError(f"figure stem {stem!r} is not in arcmax.figures.FIGURES")


def figure_title(stem: str) -> str:
    """The title phrase of a stem, medium filled in: ``arc length ..., linear drag``."""
    fig = figure_def(stem)
    match = fig.matches(stem)
    medium = match.groupdict().get("medium") if match else None
    return fig.title.format(medium=medium_title(medium) if medium else "")


def figure_label(stem: str) -> str:
    """The report label: ``Figure 5: arc length against launch angle, linear drag``.

    Unnumbered figures read ``Arc length against launch angle, power-law drag, p = 1.5``.
    """
    fig, title = figure_def(stem), figure_title(stem)
    return f"{fig.number}: {title}" if fig.number else title[:1].upper() + title[1:]


def report_label(stem: str) -> str:
    """The label of the report's entry: :func:`figure_label` with the figure's number in two
    digits (``Figure 08: ...``).

    Snakemake's report lists a category's entries sorted by label as text
    (``localeCompare``), which put "Figure 10" before "Figure 8"; two digits keep them in
    the order of their numbers.
    """
    fig, label = figure_def(stem), figure_label(stem)
    if not fig.number:
        return label
    word, number = fig.number.split()
    return f"{word} {int(number):02d}" + label[len(fig.number) :]


def report_subcategory(rule: str) -> str:
    """The report's subcategory of a plotting rule's figures, named by their numbers so that
    the subcategories sort in figure order: ``Figures 2-4: trajectories``,
    ``Figures 5-7, 9: arc length``, ``Figures 8, 10-12: summaries``."""
    numbers = sorted(int(f.number.split()[1]) for f in FIGURES if f.rule == rule and f.number)
    runs: list[list[int]] = []
    for k in numbers:
        if runs and k == runs[-1][-1] + 1:
            runs[-1].append(k)
        else:
            runs.append([k])
    spans = ", ".join(f"{r[0]}-{r[-1]}" if len(r) > 2 else ", ".join(map(str, r)) for r in runs)
    subject = {
        "plot_trajectories": "trajectories",
        "plot_arc_lengths": "arc length",
        "plot_summary": "summaries",
    }.get(rule, rule.replace("plot_", "").replace("_", " "))
    return f"Figures {spans}: {subject}" if numbers else subject


def caption_file_for_key(key: str) -> str:
    """The caption file of figure ``key``, relative to ``workflow/report``."""
    return f"figures/{key}.rst"


def caption_file(stem: str) -> str:
    """The caption file of a stem, relative to ``workflow/report``: ``figures/<key>.rst``."""
    return caption_file_for_key(figure_def(stem).key)


def caption_text(key: str) -> str:
    """The caption file's content for figure ``key``: its caption, wrapped at 99 columns."""
    import textwrap

    fig = _BY_KEY[key]
    heading = (f"{fig.number}: {fig.title}" if fig.number else fig.title).replace(
        "{medium}", "<medium>"
    )
    body = textwrap.fill(f"**{heading}.** {fig.caption}", width=95, break_on_hyphens=False)
    note = ".. Generated from arcmax.figures.FIGURES (python -m arcmax.figures); do not edit."
    return f"{note}\n\n{body}\n"


def write_captions(folder: str | Path) -> list[Path]:
    """Write every caption file into ``folder``; return their paths."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for fig in FIGURES:
        path = out / f"{fig.key}.rst"
        path.write_text(caption_text(fig.key), encoding="utf-8")
        written.append(path)
    return written
