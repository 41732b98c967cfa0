"""Formatting the Findings: Markdown tables, CSV tables, reproducible PNG figures, and the
Markdown subset used (headings, tables, images) as reStructuredText for Snakemake's report."""

from __future__ import annotations

import io
import math
from pathlib import Path


def _table_md(rows: list[dict], cols: list[tuple[str, str, str]]) -> str:
    head = "| " + " | ".join(c[1] for c in cols) + " |"
    sep = "|" + "|".join("---:" for _ in cols) + "|"
    body = []
    for r in rows:
        cells = []
        for key, _, fmt in cols:
            v = r.get(key)
            if v is None or (isinstance(v, float) and math.isnan(v)):
                cells.append("—")
            elif isinstance(v, str):
                cells.append(v)
            else:
                cells.append(format(v, fmt))
        body.append("| " + " | ".join(cells) + " |")
    return "\n".join([head, sep, *body])


def _write_csv(rows: list[dict], path: Path, columns: list[str] | None = None) -> None:
    """Write ``rows`` as CSV; with no rows, the header of ``columns`` alone (a declared output
    always exists, so a study without the data still has the file, saying it is empty)."""
    import pandas as pd

    from arcmax.io import write_text

    frame = pd.DataFrame(rows, columns=columns) if columns else pd.DataFrame(rows)
    write_text(frame.to_csv(index=False, float_format="%.12g"), path)


def _save_png(fig, path: Path) -> None:
    """Save a findings figure atomically, with the pipeline's reproducible PNG metadata."""
    from arcmax.io import atomic_output
    from arcmax.plots import PNG_METADATA

    with atomic_output(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110, metadata=PNG_METADATA)


def markdown_to_rst(md: str) -> str:
    """The small subset of Markdown used here (headings, tables, images) as reST."""
    out = io.StringIO()
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            title = line.lstrip("# ").strip()
            out.write(f"{title}\n{'=~-^'[min(level - 2, 3)] * max(len(title), 4)}\n")
        elif line.startswith("!["):
            path = line[line.index("(") + 1 : line.index(")")]
            out.write(f".. image:: {path}\n")
        elif line.startswith("|"):
            table = []
            while i < len(lines) and lines[i].startswith("|"):
                if not set(lines[i]) <= set("|-: "):
                    table.append([c.strip() for c in lines[i].strip("|").split("|")])
                i += 1
            out.write(".. list-table::\n   :header-rows: 1\n\n")
            for row in table:
                for j, cell in enumerate(row):
                    out.write(("   * - " if j == 0 else "     - ") + (cell or "..") + "\n")
            out.write("\n")
            continue
        else:
            out.write(line.replace("**", "**").replace("`", "``") + "\n")
        i += 1
    return out.getvalue()
