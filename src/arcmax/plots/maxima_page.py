"""The maxima table as an HTML page for the report (:func:`maxima_html`), with a row of
units (:func:`column_unit`) under the column names, and each row's unit of ``n`` (which
depends on the row's exponent p) beside its value."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

#: Most rows the report's HTML table shows; the full table is maxima.parquet / maxima.csv.
HTML_MAX_ROWS = 1000
#: Significant digits of the HTML table's numbers (every digit is in the files), and of its
#: uncertainties.
DIGITS = 7
UNCERTAINTY_DIGITS = 2


#: The page's style sheet: the table scrolls sideways, its first column (the model) in view.
_STYLE = (
    "body{font-family:sans-serif;font-size:12px;margin:8px}"
    ".scroll{overflow-x:auto;max-width:100%}"
    "table{border-collapse:separate;border-spacing:0}"
    "th,td{border:1px solid #ccc;border-width:0 1px 1px 0;padding:2px 4px;"
    "text-align:right}td{white-space:nowrap;background:#fff}"
    "tr:first-child th{border-top-width:1px}th:first-child,td:first-child{"
    "border-left-width:1px;position:sticky;left:0;z-index:1;text-align:left}"
    "th{background:#f0f0f0;font-size:11px;vertical-align:bottom;max-width:8em}"
    "th.unit{font-weight:normal;font-style:italic}"
    "span.u{color:#666;font-size:11px}"
)


def column_unit(name: str) -> str:
    """The unit of a maxima column, short: ``degrees``, ``m``, ``s``, ``-``."""
    from arcmax.data.columns import column

    entry = column(name)
    return entry.unit.split(" (")[0] if entry else "-"


def maxima_html(maxima: pd.DataFrame, title: str = "Maxima") -> str:
    """The maxima table as a standalone HTML page: one header row of names, one of units.

    Numbers show 7 significant digits, uncertainties 2 (the files ``maxima.parquet`` and
    ``maxima.csv`` hold every digit); a column with one value in every row (``g``) is
    given once above the table instead.  The drag strength ``n`` carries the unit of its
    row, ``m^(1-p) s^(p-2)`` for the row's p (``1/s`` linear, ``1/m`` quadratic; see
    :func:`arcmax.plots.labels.n_unit`), so its unit header says "per row".  The page fits
    its window: column names break at their underscores, and a table still wider scrolls
    sideways inside the page, its first column (the model) staying in view.  At most
    :data:`HTML_MAX_ROWS` rows are shown, and the page says so when the table is longer.
    """
    import html

    from arcmax.plots.labels import n_unit

    shown = maxima.head(HTML_MAX_ROWS)

    constant = [c for c in ("g",) if c in shown.columns and len(shown) and shown[c].nunique() == 1]
    fixed = {c: shown[c].iloc[0] for c in constant}
    shown = shown.drop(columns=constant)

    def cell(value: Any, digits: int = DIGITS) -> str:
        if isinstance(value, float | np.floating):
            return "" if np.isnan(value) else f"{float(value):.{digits}g}"
        return html.escape(str(value))

    n_col = list(shown.columns).index("n") if {"n", "p"} <= set(shown.columns) else None

    def n_cell(n: Any, p: Any) -> str:
        unit = n_unit(float(p), math=False) if float(n) != 0 else ""
        return cell(n) + (f" <span class='u'>{html.escape(unit)}</span>" if unit else "")

    def name(column: str) -> str:  # breakable after each underscore
        return "_<wbr>".join(html.escape(part) for part in column.split("_"))

    head = "".join(f"<th>{name(c)}</th>" for c in shown.columns)
    units = "".join(
        f"<th class='unit'>{'per row' if i == n_col else html.escape(column_unit(c))}</th>"
        for i, c in enumerate(shown.columns)
    )
    p_col = list(shown.columns).index("p") if n_col is not None else None
    uncertain = {i for i, c in enumerate(shown.columns) if "uncertainty" in c}
    rows = []
    for row in shown.itertuples(index=False):
        cells = [
            n_cell(v, row[p_col])  # type: ignore[index]
            if i == n_col
            else cell(v, UNCERTAINTY_DIGITS if i in uncertain else DIGITS)
            for i, v in enumerate(row)
        ]
        rows.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    body = "\n".join(rows)
    note = _note(len(shown), len(maxima), {c: cell(v) for c, v in fixed.items()}, n_col)
    style = _STYLE
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{html.escape(title)}</title><style>{style}</style></head><body>\n"
        f"<h3>{html.escape(title)}</h3>{note}\n<div class='scroll'><table id='maxima'>\n"
        f"<thead><tr>{head}</tr>\n<tr>{units}</tr></thead>\n<tbody>\n{body}\n</tbody>"
        "</table></div>\n</body></html>\n"
    )


def _note(shown: int, total: int, fixed: dict[str, str], per_row_n: int | None) -> str:
    """The lines above the table: how many rows it shows, the constant columns, n's unit."""
    import html

    note = (
        f"<p>The first {shown} of {total} rows; the whole table is "
        "<code>maxima.parquet</code> and <code>maxima.csv</code>.</p>"
        if shown < total
        else f"<p>{total} rows, as in <code>maxima.parquet</code> and <code>maxima.csv</code>.</p>"
    )
    for c, value in fixed.items():
        note += f"<p>{html.escape(c)} = {value} {html.escape(column_unit(c))} in every row.</p>"
    if per_row_n is not None:
        note += (
            "<p>n is in the unit of its row's exponent p, m^(1-p) s^(p-2): 1/s for linear "
            "drag, 1/m for quadratic.</p>"
        )
    return note
