"""The workflow's parameters in the crate: the config keys as inputs, the kinds of result as
outputs (Bioschemas ``FormalParameter``), and the run's values (``PropertyValue``).

Each resolved config key (nested keys joined by ``.``: ``grid.n``, ``angles.step``) is one
input parameter, with the run's value as its ``workExample``; ``configfile`` (the archive's
``config.yaml``) is the first input.  Each kind of result (the first part of its path:
``sweeps``, ``maxima``, ``figures``) is one output parameter.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import PurePosixPath
from typing import Any

#: The Bioschemas profile of a workflow's parameter.
FORMAL_PARAMETER_PROFILE = "https://bioschemas.org/profiles/FormalParameter/1.0-RELEASE"


def _add(crate: Any, ident: str, properties: dict[str, Any]) -> Any:
    from rocrate.model import ContextEntity

    return crate.add(ContextEntity(crate, ident, properties=properties))


def add_inputs(crate: Any, config: Mapping[str, Any]) -> tuple[list[Any], list[Any]]:
    """Add the input parameters and the run's values; returns both lists (``configfile``
    first among the inputs)."""
    inputs, values = [], []
    for key, value in sorted(_flatten(config).items()):
        param = _add(
            crate,
            f"#param-input-{key}",
            {
                "@type": "FormalParameter",
                "name": key,
                "additionalType": _value_type(value),
                "multipleValues": isinstance(value, list),
                "valueRequired": False,
                "conformsTo": {"@id": FORMAL_PARAMETER_PROFILE},
            },
        )
        pv = _add(
            crate,
            f"#pv-{key}",
            {
                "@type": "PropertyValue",
                "name": key,
                "value": _single(_json_value(value)),
                "exampleOfWork": {"@id": param.id},
            },
        )
        param["workExample"] = {"@id": pv.id}
        inputs.append(param)
        values.append(pv)
    config_param = _add(
        crate,
        "#param-input-configfile",
        {
            "@type": "FormalParameter",
            "name": "configfile",
            "additionalType": "File",
            "encodingFormat": "application/yaml",
            "description": "the resolved config of the study (config.yaml of the archive)",
            "valueRequired": True,
            "conformsTo": {"@id": FORMAL_PARAMETER_PROFILE},
        },
    )
    inputs.insert(0, config_param)
    return inputs, values


def add_outputs(crate: Any, results: list[str]) -> dict[str, Any]:
    """Add one output parameter per kind of result (:func:`result_kind`); kind -> entity."""
    return {
        kind: _add(
            crate,
            f"#param-output-{kind}",
            {
                "@type": "FormalParameter",
                "name": kind,
                "additionalType": "File",
                "multipleValues": True,
                "valueRequired": True,
                "conformsTo": {"@id": FORMAL_PARAMETER_PROFILE},
            },
        )
        for kind in sorted({result_kind(name) for name in results})
    }


def result_kind(name: str) -> str:
    """The kind of a result: its first path part without suffix (sweeps, maxima, figures)."""
    return PurePosixPath(PurePosixPath(name).parts[0]).stem


def _flatten(config: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in config.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            out.update(_flatten(value, f"{name}."))
        else:
            out[name] = value
    return out


def _value_type(value: Any) -> str:
    items = value if isinstance(value, list) else [value]
    if all(isinstance(v, bool) for v in items) and items:
        return "Boolean"
    if all(isinstance(v, int) and not isinstance(v, bool) for v in items) and items:
        return "Integer"
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in items) and items:
        return "Float"
    return "Text"


def _json_value(value: Any) -> Any:
    if isinstance(value, list):
        return [_json_value(v) for v in value]
    if isinstance(value, bool | int | float | str) or value is None:
        return value
    return json.dumps(value, sort_keys=True)


def _single(value: Any) -> Any:
    """A one-element list as its element: JSON-LD reads both alike, and RO-Crate 1.1 writes
    the element (the parameter's ``multipleValues`` still says a list is allowed)."""
    return value[0] if isinstance(value, list) and len(value) == 1 else value
