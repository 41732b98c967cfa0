"""Reading YAML strictly: a syntax error, a key given twice or a number that YAML 1.1 reads
its own way is reported with file, line and column (:func:`yaml_syntax_error`); numbers as
YAML 1.2 spells them (:data:`DECIMAL_NUMBER`); schema files parsed once per content."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

#: A number in YAML 1.2's core schema, and as the CLI and the grid sheet take one: digits
#: with an optional dot and exponent.  PyYAML (YAML 1.1), which Snakemake reads configs with,
#: takes ``1e-3`` (no dot) for a string; :func:`_coerce_numbers` reads such strings as numbers
#: where the schema wants a number.
DECIMAL_NUMBER = re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?")
#: The spellings of infinity and NaN that Python's ``float`` reads: refused by name, as not
#: finite, where numbers are read from text (the CLI, the grid sheet).
NOT_FINITE_NUMBER = re.compile(r"[-+]?(inf|infinity|nan)", re.IGNORECASE)


def _load_yaml(path: str | Path) -> Any:
    """A schema file, parsed once per content (LibYAML's parser when PyYAML has it)."""
    import copy

    text = Path(path).read_text(encoding="utf-8")
    return copy.deepcopy(_parse_yaml(text))


_PARSED_YAML: dict[str, Any] = {}


def _parse_yaml(text: str) -> Any:
    if text not in _PARSED_YAML:
        import yaml

        loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
        _PARSED_YAML[text] = yaml.load(text, Loader=loader)  # a safe loader
    return _PARSED_YAML[text]


#: The numbers that YAML 1.1 (PyYAML, and so Snakemake) and YAML 1.2 read alike: plain
#: decimal digits, with an optional dot and exponent, and ``.inf``/``.nan``.
_PLAIN_YAML_NUMBER = re.compile(
    r"[-+]?(0|[1-9][0-9]*)|[-+]?(\.[0-9]+|[0-9]+\.[0-9]*)([eE][-+]?[0-9]+)?"
    r"|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN)"
)


def _strict_loader() -> type:
    """A safe YAML loader that refuses a key given twice, and numbers YAML 1.1 reads its way.

    YAML requires the keys of a mapping to be unique, but PyYAML (and so Snakemake) keeps the
    last of them: a study file that gives ``n`` twice would silently run the second list.
    Keys merged in with ``<<: *anchor`` may be overridden, as YAML's merge key allows.  PyYAML
    also reads ``010`` as 8 (octal), ``1:30`` as 90 (base 60), ``1_0`` as 10 and ``0x10`` as
    16, where YAML 1.2 and every other reader differ or take a string.
    """
    import yaml

    class StrictLoader(yaml.SafeLoader):
        def construct_mapping(self, node, deep=False):
            if isinstance(node, yaml.MappingNode):
                seen: dict[Any, Any] = {}
                for key_node, _ in node.value:
                    if key_node.tag == "tag:yaml.org,2002:merge":
                        key = "<<"  # `<<: *anchor`: keys given here override merged ones
                    else:
                        key = self.construct_object(key_node, deep=True)
                    try:
                        first = seen.setdefault(key, key_node.start_mark)
                    except TypeError:  # an unhashable key: the base class reports it
                        continue
                    if first is not key_node.start_mark:
                        raise yaml.constructor.ConstructorError(
                            None,
                            None,
                            f"key {key!r} given twice in one mapping (first at line "
                            f"{first.line + 1}); give each key once",
                            key_node.start_mark,
                        )
            return super().construct_mapping(node, deep=deep)

        def _plain_number(self, node, construct):
            value = construct(self, node)  # (a quoted scalar gets here only by a !!tag)
            if not _PLAIN_YAML_NUMBER.fullmatch(node.value):
                raise yaml.constructor.ConstructorError(
                    None,
                    None,
                    f"{node.value} is read as {value!r} by YAML 1.1 (PyYAML, which Snakemake "
                    "reads configs with); write the number in plain decimal digits, with "
                    "an optional dot and exponent",
                    node.start_mark,
                )
            return value

    StrictLoader.add_constructor(
        "tag:yaml.org,2002:int",
        lambda self, node: self._plain_number(node, yaml.SafeLoader.construct_yaml_int),
    )
    StrictLoader.add_constructor(
        "tag:yaml.org,2002:float",
        lambda self, node: self._plain_number(node, yaml.SafeLoader.construct_yaml_float),
    )
    return StrictLoader


def yaml_syntax_error(path: str | Path) -> str | None:
    """The YAML syntax error of a config file, with file, line and column; None if it parses.

    Snakemake's own message ("Config file is not valid JSON or YAML") names neither.  A key
    given twice in one mapping is an error too (YAML requires unique keys; PyYAML, and so
    Snakemake, would keep the last one silently), and so is a number that PyYAML reads by
    YAML 1.1's rules where YAML 1.2 differs (``010`` as 8, ``1:30`` as 90, ``1_0`` as 10).
    """
    import json

    import yaml

    from arcmax.io import KeyTwiceError, unique_keys

    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except FileNotFoundError:
        import os

        return (
            f"{path}: not found in the working directory {os.getcwd()}: config paths are "
            "relative to the working directory (-d/--directory sets it); run from the "
            "project folder, or copy its config/ folder there, and give a study's own file "
            "with --configfile PATH"
        )
    except OSError as err:
        return f"{path}: cannot be read ({err.strerror})"
    # Snakemake reads a config as JSON first, then as YAML: a JSON file (which may hold tabs,
    # which YAML refuses) is checked as JSON, for a key given twice in one object.
    try:
        json.loads(text, object_pairs_hook=unique_keys)
    except KeyTwiceError as err:
        return f"{path}: not valid JSON: {err}; give each key once"
    except ValueError:
        pass  # not JSON: YAML's turn
    else:
        return None
    try:
        yaml.load(text, Loader=_strict_loader())  # a safe loader
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None) or getattr(err, "context_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark is not None else str(path)
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        context = getattr(err, "context", None)
        detail = f"{problem} ({context})" if context else problem
        return f"{where}: not valid YAML: {detail}"
    return None
