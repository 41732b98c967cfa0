"""The maxima table as an HTML page for the report (:func:`maxima_html`), with a row of
units (:func:`column_unit`) under the column names."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

#: Most rows the report's HTML table shows; the full table is maxima.parquet / maxima.csv.
HTML_MAX_ROWS = 1000


def column_unit(name: str) -> str:
    """The unit of a maxima column, short: ``degrees``, ``m``, ``s``, ``-``."""
    from arcmax.data.columns import column

    entry = column(name)
    return entry.unit.split(" (")[0] if entry else "-"


def maxima_html(maxima: pd.DataFrame, title: str = "Maxima") -> str:
    """The maxima table as a standalone HTML page: one header row of names, one of units.

    Numbers keep 10 significant digits.  At most :data:`HTML_MAX_ROWS` rows are shown, and
    the page says so when the table is longer.
    """
    import html

    shown = maxima.head(HTML_MAX_ROWS)

    def cell(value: Any) -> str:
        if isinstance(value, float | np.floating):
            return "" if not np.isfinite(value) and np.isnan(value) else f"{float(value):.10g}"
        return html.escape(str(value))

    head = "".join(f"<th>{html.escape(c)}</th>" for c in shown.columns)
    units = "".join(f"<th class='unit'>{html.escape(column_unit(c))}</th>" for c in shown.columns)
    body = "\n".join(
        "<tr>" + "".join(f"<td>{cell(v)}</td>" for v in row) + "</tr>"
        for row in shown.itertuples(index=False)
    )
    note = (
        f"<p>The first {len(shown)} of {len(maxima)} rows; the whole table is "
        "<code>maxima.parquet</code> and <code>maxima.csv</code>.</p>"
        if len(shown) < len(maxima)
        else f"<p>{len(maxima)} rows, as in <code>maxima.parquet</code> and "
        "<code>maxima.csv</code>.</p>"
    )
    style = (
        "body{font-family:sans-serif;font-size:13px;margin:8px}"
        "table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:2px 6px;"
        "text-align:right;white-space:nowrap}th{background:#f0f0f0;position:sticky;top:0}"
        "th.unit{font-weight:normal;font-style:italic;top:1.6em}td:first-child{text-align:left}"
    )
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{style}</style></head><body>\n"
        f"<h3>{html.escape(title)}</h3>{note}\n<table id='maxima'>\n"
        f"<thead><tr>{head}</tr>\n<tr>{units}</tr></thead>\n<tbody>\n{body}\n</tbody></table>"
        "\n</body></html>\n"
    )
