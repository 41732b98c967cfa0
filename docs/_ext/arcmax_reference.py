"""Reference pages generated from the code's own tables at build time.

Directives, each reading one table of the code, so that the reference cannot drift from it:

- ``arcmax-config``: every key of ``workflow/schemas/config.schema.yaml`` (type, default,
  bounds, allowed values, description), one section per key;
- ``arcmax-columns``: every column of :data:`arcmax.data.columns.COLUMNS` and of the
  Findings tables (:data:`arcmax.data.columns.FINDINGS`), with the tables that hold it;
- ``arcmax-figures``: every figure of :data:`arcmax.figures.FIGURES`, with its image from the
  paper study (``docs/_static/figures/<key>.png``; a figure without an image fails the build);
- ``arcmax-models``: the models table, :data:`arcmax.models.DRAG_MODELS`;
- ``arcmax-cli``: the help of :func:`arcmax.cli.build_parser` and of each of its commands;
- ``arcmax-benchmark``: the current table of a benchmark record, ``benchmarks/<name>.json``.

Each directive writes reStructuredText and parses it in place; use them from ``.rst`` pages.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import ClassVar

import yaml
from docutils import nodes
from docutils.statemachine import StringList
from sphinx.errors import ExtensionError
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

REPO = Path(__file__).resolve().parents[2]
SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"
FIGURE_DIR = REPO / "docs" / "_static" / "figures"


def _literal(text: object) -> str:
    """Inline literal in reST, safe for any text without a backquote pair."""
    text = str(text).replace("\n", " ")
    return f"``{text}``" if text else ""


def _cell(text: object) -> str:
    """Plain text as reST: one line, markup characters escaped (``|v|``, ``theta*``)."""
    text = " ".join(str(text).split()).replace("\\", "\\\\")
    for char in "*|`_":
        text = text.replace(char, "\\" + char)
    if text.startswith(("-", "+")):  # not a bullet list
        text = "\\" + text
    return text


def _list_table(header: list[str], rows: list[list[str]], widths: str | None = None) -> list[str]:
    out = [".. list-table::", "   :header-rows: 1"]
    if widths:
        out.append(f"   :widths: {widths}")
    out.append("")
    for row in [header, *rows]:
        out.append(f"   * - {row[0] or ' '}")
        out.extend(f"     - {cell or ' '}" for cell in row[1:])
    out.append("")
    return out


class _Generated(SphinxDirective):
    has_content = False

    def lines(self) -> list[str]:  # pragma: no cover - each directive's own
        raise NotImplementedError

    def run(self) -> list[nodes.Node]:
        node = nodes.container()
        self.env.note_dependency(__file__)  # a page changes when its generator does
        source = self.get_source_info()[0]
        content = StringList(self.lines(), source=source)
        nested_parse_with_titles(self.state, content, node)
        return node.children


# --- config keys -----------------------------------------------------------------------------


def _types(spec: dict) -> str:
    kind = spec.get("type", "")
    return " or ".join(kind) if isinstance(kind, list) else str(kind)


def _bounds(spec: dict) -> str:
    parts = []
    for key, symbol in (
        ("minimum", ">="),
        ("exclusiveMinimum", ">"),
        ("maximum", "<="),
        ("exclusiveMaximum", "<"),
        ("minItems", "items >="),
        ("maxItems", "items <="),
    ):
        if key in spec:
            parts.append(f"{symbol} {spec[key]}")
    items = spec.get("items")
    if isinstance(items, dict):
        inner = _bounds(items)
        if inner:
            parts.append(f"each item {inner}")
    return ", ".join(parts)


def _allowed(spec: dict) -> str:
    for source in (spec, spec.get("items") or {}):
        if isinstance(source, dict) and "enum" in source:
            return ", ".join(_literal(v) for v in source["enum"])
        if isinstance(source, dict) and "pattern" in source:
            return f"matches {_literal(source['pattern'])}"
    return ""


def config_keys(schema: dict, prefix: str = "") -> list[tuple[str, dict]]:
    """Every key of the schema with its spec, depth first: ``grid``, ``grid.n``, ..."""
    out = []
    for name, spec in (schema.get("properties") or {}).items():
        key = f"{prefix}{name}"
        out.append((key, spec))
        out.extend(config_keys(spec, key + "."))
    return out


class ConfigReference(_Generated):
    def lines(self) -> list[str]:
        self.env.note_dependency(str(SCHEMA))
        schema = yaml.safe_load(SCHEMA.read_text())
        out = [_cell(schema.get("description", "")), ""]
        required = set(schema.get("required", []))
        for key, spec in config_keys(schema):
            out += [key, "-" * max(len(key), 3), ""]
            facts = [("type", _types(spec))]
            if "default" in spec:
                facts.append(("default", _literal(json.dumps(spec["default"]))))
            elif "." not in key:
                facts.append(("default", "required" if key in required else "none"))
            facts += [("bounds", _bounds(spec)), ("allowed", _allowed(spec))]
            out += [f":{label}: {value}" for label, value in facts if value]
            out += ["", _cell(spec.get("description", "")), ""]
        return out


# --- dataset columns -------------------------------------------------------------------------


def _column_tables() -> dict[str, list[str]]:
    from arcmax.data import columns as c

    tables = {
        "sweeps": c.SWEEP_SHARD_COLUMNS,
        "optima": c.OPTIMA_SHARD_COLUMNS,
        "maxima": c.MAXIMA_COLUMNS,
        "fits": tuple(c.fit_columns([3])),
    }
    held: dict[str, list[str]] = {}
    for table, names in tables.items():
        for name in names:
            if name == "model" and table in ("sweeps", "optima"):
                held.setdefault(name, []).append(f"{table} (partition)")
            else:
                held.setdefault(name, []).append(table)
    return held


class ColumnsReference(_Generated):
    option_spec: ClassVar[dict] = {"table": str}

    def lines(self) -> list[str]:
        from arcmax.data.columns import COLUMNS, FINDINGS

        if self.options.get("table") == "findings":
            rows = [
                [_literal(c.name), c.dtype, _cell(c.unit), _cell(c.description)]
                for c in FINDINGS.values()
            ]
            return _list_table(["column", "type", "unit", "meaning"], rows, "18 8 14 60")
        held = _column_tables()
        rows = []
        for col in COLUMNS.values():
            meaning = _cell(col.description)
            if col.at_optimum:
                meaning += f"; in the optimum tables: {_cell(col.at_optimum)}"
            rows.append(
                [
                    _literal(col.name),
                    col.dtype,
                    _cell(col.unit),
                    ", ".join(held.get(col.name, [])),
                    meaning,
                ]
            )
        return _list_table(["column", "type", "unit", "tables", "meaning"], rows, "18 7 14 14 47")


# --- figures ---------------------------------------------------------------------------------


class FiguresReference(_Generated):
    def lines(self) -> list[str]:
        from arcmax.figures import FIGURES

        out = []
        for fig in FIGURES:
            image = FIGURE_DIR / f"{fig.key}.png"
            if not image.exists():
                raise ExtensionError(f"figure {fig.key!r} of FIGURES has no image {image}")
            self.env.note_dependency(str(image))
            heading = fig.number or fig.key
            title = fig.title.replace("{medium}", "<medium>")
            out += [f"{heading}: {title}", "-" * (len(heading) + len(title) + 2), ""]
            out += [
                f":file stem: {_literal(fig.pattern)}",
                f":rule: {_literal(fig.rule)}",
                "",
                f".. image:: /_static/figures/{fig.key}.png",
                f"   :alt: {fig.number or fig.key}: {title}",
                "   :width: 100%",
                "",
                fig.caption,
                "",
            ]
        return out


# --- models ----------------------------------------------------------------------------------


class ModelsReference(_Generated):
    def lines(self) -> list[str]:
        from arcmax.models import DRAG_MODELS, P_RANGE

        rows = []
        for m in DRAG_MODELS:
            free = f"free, {P_RANGE[0]:g} to {P_RANGE[1]:g}"
            exponent = free if m.exponent is None else f"{m.exponent:g}"
            rows.append(
                [_literal(m.name), exponent, _cell(m.method), _cell(m.label), _literal(m.colour)]
            )
        return _list_table(["model", "exponent p", "method", "label", "colour"], rows)


# --- command line ----------------------------------------------------------------------------


class CliReference(_Generated):
    def lines(self) -> list[str]:
        from arcmax.cli import build_parser

        os.environ["COLUMNS"] = "92"  # argparse wraps to the terminal's width
        parser = build_parser()
        out = ["``arcmax``", "----------", "", ".. code-block:: text", ""]
        out += ["   " + line for line in parser.format_help().splitlines()]
        out.append("")
        subparsers = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        for name, sub in subparsers.choices.items():
            title = f"``arcmax {name}``"
            out += [title, "-" * len(title), "", ".. code-block:: text", ""]
            out += ["   " + line for line in sub.format_help().splitlines()]
            out.append("")
        return out


# --- benchmark records -----------------------------------------------------------------------


def _provenance_lines(record: dict, path: Path) -> list[str]:
    prov = record.get("provenance") or {}
    machine = prov.get("machine") or {}
    software = prov.get("software") or {
        "python": record.get("python"),
        "numpy": record.get("numpy"),
        "arcmax": record.get("arcmax"),
    }
    commit = prov.get("commit")
    facts = [
        ("record", _literal(path.relative_to(REPO))),
        ("command", _literal(prov.get("command") or "not recorded")),
        ("commit", _literal(commit[:12]) if commit else "not recorded"),
        ("date", prov.get("date") or "not recorded"),
        (
            "machine",
            ", ".join(
                f"{k} {v}"
                for k, v in {
                    "CPU": machine.get("cpu_model"),
                    "cores": machine.get("cores") or record.get("cpu_count"),
                    "memory GiB": machine.get("memory_gib"),
                }.items()
                if v is not None
            )
            or "not recorded",
        ),
        ("software", ", ".join(f"{k} {v}" for k, v in software.items() if v) or "not recorded"),
        (
            "load at start",
            ", ".join(map(str, prov.get("load_average_at_start") or [])) or "not recorded",
        ),
    ]
    out = [f":{k}: {v}" for k, v in facts]
    if prov.get("note"):
        out.append(f":note: {_cell(prov['note'])}")
    return [*out, ""]


def _fmt(value: object, spec: str) -> str:
    if value is None or (isinstance(value, float) and value != value):
        return "n/a"
    return format(value, spec)


def _engine_table(record: dict) -> list[str]:
    rows = [
        [
            r["model"] + (f" (p = {r['p']:g})" if r.get("p") is not None else ""),
            _fmt(r["engine_angles_per_s"], ",.0f"),
            _fmt(r["baseline_angles_per_s"], ",.0f"),
            _fmt(r["speedup"], ",.0f") + " times",
            _fmt(r["engine_max_rel_error"], ".1e"),
            _fmt(r["baseline_max_rel_error"], ".1e"),
        ]
        for r in record["results"]
    ]
    header = ["model", "engine, angles/s", "DOP853 per angle, angles/s", "ratio"]
    return _list_table([*header, "engine error", "DOP853 error"], rows)


def _optimum_table(record: dict) -> list[str]:
    rows = [
        [
            r["model"] + (f" (p = {r['p']:g})" if r.get("p") is not None else ""),
            _fmt(r["sweep_ms"], ".3f"),
            _fmt(r["batched_ms"], ".3f"),
            _fmt(r["batched_sweep_ms"], ".3f"),
            _fmt(r["scalar_ms"], ".3f"),
            _fmt(r["max_dtheta_deg_resolved"], ".1e"),
        ]
        for r in record["cases"]
    ]
    header = ["model", "180-angle sweep, ms", "optima, ms", "optima from a sweep, ms"]
    return _list_table([*header, "scalar loop, ms", "largest Δθ*, °"], rows)


def _pipeline_table(record: dict) -> list[str]:
    rows = []
    for r in record["results"]:
        peak = max((v["max_rss_mb"] for v in r["per_rule"].values()), default=None)
        rows.append(
            [
                r["study"],
                _fmt(r.get("points"), ",d") if r.get("points") else "the paper's",
                str(r["jobs"].get("total", "n/a")),
                _fmt(r["dry_run_s"], ".1f"),
                _fmt(r["wall_s"], ".1f"),
                _fmt(1e3 * r["s_per_point"], ".1f") if "s_per_point" in r else "n/a",
                _fmt(r.get("engine_only_s"), ".1f"),
                _fmt(r.get("pipeline_over_engine"), ".2f"),
                _fmt(peak, ".0f"),
            ]
        )
    header = ["study", "points", "jobs", "DAG, s", "wall, s", "per point, ms"]
    return _list_table([*header, "engine alone, s", "pipeline / engine", "largest job, MB"], rows)


class BenchmarkReference(_Generated):
    required_arguments = 1

    def lines(self) -> list[str]:
        name = self.arguments[0]
        path = REPO / "benchmarks" / f"{name}.json"
        self.env.note_dependency(str(path))
        record = json.loads(path.read_text())
        table = {"engine": _engine_table, "optimum": _optimum_table, "pipeline": _pipeline_table}
        return [*_provenance_lines(record, path), *table[name](record)]


def setup(app):
    app.add_directive("arcmax-config", ConfigReference)
    app.add_directive("arcmax-columns", ColumnsReference)
    app.add_directive("arcmax-figures", FiguresReference)
    app.add_directive("arcmax-models", ModelsReference)
    app.add_directive("arcmax-cli", CliReference)
    app.add_directive("arcmax-benchmark", BenchmarkReference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
