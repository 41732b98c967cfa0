"""A config against its JSON schema, with one-line messages, and the merge of a study file.

The YAML itself is read by :mod:`arcmax.study.yaml_read`.

Every problem is one :class:`~arcmax.study.ConfigError` whose message names the key, the value
and what is allowed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from arcmax.study.errors import ConfigError
from arcmax.study.yaml_read import DECIMAL_NUMBER


def _key(path: Iterable[object]) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def _allowed(error: Any) -> str:
    """What a jsonschema error's validator allows, in words."""
    kind, bound = error.validator, error.validator_value
    words = {
        "minimum": f"must be >= {bound!r}",
        "exclusiveMinimum": f"must be > {bound!r}",
        "maximum": f"must be <= {bound!r}",
        "exclusiveMaximum": f"must be < {bound!r}",
        "minItems": f"must hold at least {bound} item(s)",
        "uniqueItems": "must not repeat a value",
        "minLength": f"must have at least {bound} character(s)",
    }
    if kind in words:
        return words[kind]
    if kind == "type" and sorted(bound) == ["array", "object"]:
        return "must be a list of values or a range {start, stop, num, scale}"
    if kind == "type":
        types = bound if isinstance(bound, list) else [bound]
        names = {
            "number": "a number",
            "integer": "an integer",
            "array": "a list",
            "object": "a mapping of keys",
            "string": "a string",
            "boolean": "true/false",
        }
        return "must be " + " or ".join(names.get(t, t) for t in types)
    if kind == "enum":
        return "must be one of " + ", ".join(map(str, bound))
    if kind == "pattern":
        return (
            "must be a plain name: a letter or digit, then letters, digits, '_' or '-' "
            f"(pattern {bound})"
        )
    if kind == "additionalProperties":
        allowed = ", ".join(sorted(error.schema.get("properties", {})))
        return f"is not a known key; allowed keys here: {allowed}"
    if kind == "required":
        return error.message
    return error.message  # pragma: no cover - every validator the schema uses is listed


def describe_schema_error(error: Any, prefix: str = "") -> str:
    """One line for a :class:`jsonschema.ValidationError`: ``key = value: allowed``."""
    path = list(error.absolute_path)
    if error.validator == "additionalProperties":
        extra = sorted(set(error.instance) - set(error.schema.get("properties", {})))
        path = [*path, extra[0]] if extra else path
        value = error.instance.get(extra[0]) if extra else error.instance
        return f"{prefix}{_key(path)} = {value!r}: {_allowed(error)}"
    if error.validator == "required":
        missing = re.findall(r"'([^']+)' is a required property", error.message)
        key = _key([*path, missing[0]]) if missing else _key(path)
        return f"{prefix}{key} is missing: it is required"
    return f"{prefix}{_key(path)} = {error.instance!r}: {_allowed(error)}"


def _check_finite(node: object, path: list[object]) -> None:
    """Reject NaN and infinities anywhere, before the schema (which lets NaN through)."""
    if isinstance(node, Mapping):
        for k, v in node.items():
            _check_finite(v, [*path, k])
    elif isinstance(node, list | tuple):
        for i, v in enumerate(node):
            _check_finite(v, [*path, i])
    elif isinstance(node, float) and not math.isfinite(node):
        raise ConfigError(f"{_key(path)} = {node!r}: must be a finite number")


def _schema_validate(data: Any, schema: str | Path, prefix: str = "") -> None:
    """Run :func:`snakemake.utils.validate` and turn its error into a one-line ConfigError."""
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    try:
        validate(data, str(schema), set_default=True)
    except WorkflowError as err:
        cause = err.__context__
        if cause is not None and hasattr(cause, "validator"):
            raise ConfigError(describe_schema_error(cause, prefix)) from None
        raise ConfigError(f"{prefix}{err}") from None  # pragma: no cover - defensive


#: Keys that define a study's points.  A study file that gives one of them replaces both, as a
#: whole, in the config it is merged onto (:func:`replace_grid`): grids are never merged.
GRID_KEYS = ("grid", "grid_sheet")


def replace_grid(config: dict[str, Any], overlay: Mapping[str, Any]) -> list[str]:
    """Undo Snakemake's merge of the grid: the study file's grid replaces the default one.

    Snakemake merges a ``--configfile`` onto ``config/config.yaml`` key by key, so a study
    file that omits a grid axis would silently inherit it (and a study in ``beta`` would
    inherit the default ``n``).  If ``overlay`` (the study file and any ``--config``) gives
    ``grid`` or ``grid_sheet``, both keys of ``config`` are set to exactly what it gives.
    Other keys keep Snakemake's merge: they are study settings, not grid points.

    Parameters
    ----------
    config : dict
        The merged config, changed in place.
    overlay : mapping
        What the command line gave (Snakemake's ``overwrite_config``).

    Returns
    -------
    list of str
        The keys of ``config`` that the overlay did not give (inherited from the default
        config): top-level keys, and ``key.sub`` for a mapping the overlay gives in part
        (``angles.stop``); for the study summary; empty without an overlay.
    """
    import copy

    if not overlay:
        return []
    if any(key in overlay for key in GRID_KEYS):
        for key in GRID_KEYS:
            if key in overlay:
                config[key] = copy.deepcopy(overlay[key])
            else:
                config.pop(key, None)
    inherited = []
    for key, value in config.items():
        if key not in overlay:
            inherited.append(key)
        elif isinstance(value, Mapping) and isinstance(overlay[key], Mapping):
            inherited += [f"{key}.{sub}" for sub in value if sub not in overlay[key]]
    return inherited


def require_own_name(overlay: Mapping[str, Any], default_name: str) -> None:
    """Refuse a study file that gives its own grid but not its own ``study`` name.

    Without a name of its own it would take the default study's (``default_name``, from
    ``config/config.yaml``) and write its grid into that study's folder, whose stale-output
    cleanup would then delete the default study's results.

    Raises
    ------
    ConfigError
        If ``overlay`` (the study files and ``--config``) gives ``grid`` or ``grid_sheet``
        and no ``study``.
    """
    given = [key for key in GRID_KEYS if key in overlay]
    if given and "study" not in overlay:
        raise ConfigError(
            f"study: a study file that gives its own {given[0]} must give its own study name "
            f"(study: <name>); without one it would write into results/{default_name}/, "
            f"the default study's folder"
        )


def take_overwrite(config: dict[str, Any]) -> bool:
    """Remove ``overwrite`` from ``config`` and return it (False when not given).

    ``--config overwrite=true`` lets a run replace the results of another study that has the
    same name (:mod:`arcmax.data.ownership`).  It is an instruction to one run, not a setting
    of the study: it is never validated as a config key, resolved or archived.

    Raises
    ------
    ConfigError
        If the value is not true or false.
    """
    value = config.pop("overwrite", False)
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.strip().lower() in ("true", "false"):
        return value.strip().lower() == "true"
    raise ConfigError(f"overwrite = {value!r}: must be true or false")


def _coerce_numbers(node: Any, schema: Mapping[str, Any]) -> Any:
    """Read YAML 1.2 numbers that YAML 1.1 left as strings (``1e-3``) where a number belongs."""
    kinds = schema.get("type", [])
    kinds = kinds if isinstance(kinds, list) else [kinds]
    if isinstance(node, str) and ("number" in kinds or "integer" in kinds):
        if DECIMAL_NUMBER.fullmatch(node.strip()):
            value = float(node)
            if "number" in kinds:
                return value
            return int(value) if value.is_integer() else node
        return node
    if isinstance(node, dict):
        props = schema.get("properties", {})
        for key in list(node):
            if key in props:
                node[key] = _coerce_numbers(node[key], props[key])
    elif isinstance(node, list) and isinstance(schema.get("items"), Mapping):
        for i, item in enumerate(node):
            node[i] = _coerce_numbers(item, schema["items"])
    return node


def _show(value: Any) -> str:
    """A config value as the messages show it: plain Python literals."""
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {_show(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    return repr(value)
