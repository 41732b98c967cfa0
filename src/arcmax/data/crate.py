"""A study archive's ``ro-crate-metadata.json``: a Workflow Run Crate built with ``rocrate``.

The archive's top folder (``<study>/``, restored as ``results/<study>/``) is the crate's root.
Its metadata follow the Workflow Run Crate profile 0.5 (https://w3id.org/ro/wfrun/workflow/0.5,
with Process Run Crate 0.5 and Workflow RO-Crate 1.0) on RO-Crate 1.1, whose JSON-LD context
``rocrate`` 0.15 ships (0.16 writes RO-Crate 1.3, on which no Workflow Run Crate is defined):

- the workflow: ``source/Snakefile`` as ``["File", "SoftwareSourceCode",
  "ComputationalWorkflow"]``, the crate's ``mainEntity``, in the Snakemake language, with its
  input and output parameters (:mod:`arcmax.data.crate_params`) and the software it ran with
  as ``SoftwareApplication`` entities (``softwareRequirements``);
- the run: a ``CreateAction`` with ``instrument`` (the workflow), ``object`` (``config.yaml``
  and the parameters' values) and ``result`` (every result file), and, inside a SLURM job,
  where it ran (:mod:`arcmax.data.slurm`);
- every file except this one and ``manifest.json`` (whose checksums cover this one) as a
  ``File`` with ``encodingFormat``, ``contentSize``, ``sha256`` and, for a table, its columns
  (:mod:`arcmax.data.file_entities`);
- licences: the data CC-BY-4.0 (:data:`DATA_LICENSE`), the workflow MIT (the project's);
  ``citation``: the paper the study reproduces (:mod:`arcmax.data.citation`).

roc-validator (0.13, profile ``workflow-run-crate``) passes it at REQUIRED; at RECOMMENDED
it reports only what needs facts the project does not have (:data:`RECOMMENDED_OPEN`).

Determinism: the same inputs give the same bytes (entities in a fixed order, keys sorted).
Times come from ``SOURCE_DATE_EPOCH`` (seconds since 1970, UTC) when it is set: the crate's
``datePublished`` and the run's ``endTime``.  Without it the crate records no run time and
``datePublished`` is the Unix epoch, the fixed time the archive gives its members.  The
tutorial ``docs/tutorials/archiving.md`` shows an archive end to end.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from typing import Any

from arcmax.data.build_time import iso_time
from arcmax.data.citation import add_paper
from arcmax.data.container import file_digest
from arcmax.data.crate_params import add_inputs, add_outputs, result_kind
from arcmax.data.file_entities import column_description, media_type, table_columns
from arcmax.data.slurm import slurm_run

#: File name of the crate's metadata, at the crate root (RO-Crate 1.3, section "Metadata").
CRATE_METADATA = "ro-crate-metadata.json"
#: RO-Crate version of the metadata: the base of Workflow Run Crate 0.5.
CRATE_VERSION = "1.1"
#: The profiles the crate conforms to (permalinks of Workflow Run Crate 0.5 and its bases).
PROFILES = {
    "https://w3id.org/ro/wfrun/process/0.5": ("Process Run Crate", "0.5"),
    "https://w3id.org/ro/wfrun/workflow/0.5": ("Workflow Run Crate", "0.5"),
    "https://w3id.org/workflowhub/workflow-ro-crate/1.0": ("Workflow RO-Crate", "1.0"),
}
#: IRI of the checksum property (schema.org's, as RO-Crate 1.2's context maps ``sha256``).
SHA256_TERM = "http://schema.org/sha256"
#: IRI of the type of a profile entity (W3C's Profiles Vocabulary, as RO-Crate 1.2 maps it).
PROFILE_TERM = "http://www.w3.org/ns/dx/prof/Profile"
#: IRI of a run's ``environment`` (Workflow Run Crate's terms).
ENVIRONMENT_TERM = "https://w3id.org/ro/terms/workflow-run#environment"
#: Folder of the archive that holds the workflow's source (root Snakefile and workflow/).
SOURCE_DIR = "source"
#: The workflow's main file in the crate: the project's root Snakefile.
WORKFLOW = f"{SOURCE_DIR}/Snakefile"
#: Licence of the study's data (results, figures, data card): SPDX identifier and name.
DATA_LICENSE = ("https://spdx.org/licenses/CC-BY-4.0", "Creative Commons Attribution 4.0")
#: Licence of the workflow's code (pyproject.toml's license).
CODE_LICENSE = ("https://spdx.org/licenses/MIT", "MIT License")
#: The Bioschemas profile the workflow entity follows (Workflow RO-Crate's recommendation).
COMPUTATIONAL_WORKFLOW_PROFILE = (
    "https://bioschemas.org/profiles/ComputationalWorkflow/1.0-RELEASE"
)
#: roc-validator's RECOMMENDED checks the crate does not meet, and why: each needs a fact the
#: project does not have (a public web address; who ran the study and publishes it).
RECOMMENDED_OPEN = {
    "process-run-crate-0.5_3.2": "arcmax and its workflow have no public web address (url)",
    "process-run-crate-0.5_5.1": "arcmax and the workflow file have no absolute URI",
    "process-run-crate-0.5_8.6": "the person who ran the study (the run's agent) is unknown",
    "ro-crate-1.1_22.2": "the crate's author (who ran the study) is unknown",
    "ro-crate-1.1_22.3": "the study has no publisher",
}


def crate_metadata(
    study: str,
    members: Mapping[str, bytes | str | os.PathLike[str]],
    config: Mapping[str, Any],
    software: Mapping[str, str],
    results: list[str],
    epoch: int | None,
    digests: Mapping[str, tuple[str, int]] | None = None,
) -> bytes:
    """The ``ro-crate-metadata.json`` bytes of a study archive.

    Parameters
    ----------
    study : str
        Study name.
    members : mapping of str to bytes or path
        Every member of the crate (paths relative to its root) with its bytes or the file
        that holds them (streamed: a large study is never held in memory), without the
        metadata itself and ``manifest.json``; the workflow's source under ``source/``.
    config : mapping
        The resolved config; each key (nested keys joined by ``.``) becomes a parameter.
    software : mapping of str to str
        Package -> version (:func:`arcmax.data.archive.software_versions`).
    results : list of str
        The members that are the run's results (the files under ``results/<study>/``).
    epoch : int or None
        ``SOURCE_DATE_EPOCH``, or None (see the module docstring).
    digests : mapping, optional
        Known ``(sha256, size)`` of members (:func:`arcmax.data.container.file_digest`), so that
        large files are hashed once.

    Returns
    -------
    bytes
        UTF-8 JSON, two-space indented, keys sorted, newline at the end.
    """
    from rocrate.rocrate import ROCrate

    if WORKFLOW not in members:
        raise ValueError(f"the crate needs the workflow's {WORKFLOW}")
    crate = ROCrate(version=CRATE_VERSION)
    crate.name = f"arcmax study {study}"
    crate.description = (
        f"Results of the arcmax parameter study '{study}': the launch angles that maximise a "
        "projectile's arc length in vacuum and in media with drag F/m = -n |v|^(p-1) v, with "
        "the workflow that made them, its configuration and software."
    )
    crate.datePublished = iso_time(epoch or 0)
    data_license = _entity(crate, DATA_LICENSE[0], "CreativeWork", name=DATA_LICENSE[1])
    code_license = _entity(crate, CODE_LICENSE[0], "CreativeWork", name=CODE_LICENSE[1])
    crate.license = data_license
    crate.root_dataset["citation"] = add_paper(crate)
    requirements = _add_software(crate, software)
    inputs, values = add_inputs(crate, config)
    outputs = add_outputs(crate, results)
    workflow = _add_workflow(crate, code_license, inputs, outputs, requirements)
    _fix_profiles(crate)
    entities = _add_files(
        crate, members, digests, results, outputs, data_license, workflow, inputs[0]
    )
    if "config.yaml" in entities:
        inputs[0]["workExample"] = {"@id": "config.yaml"}
    # Link entities by their ids, which encode the path (``model=linear`` is
    # ``model%3Dlinear``): a link by the bare path would name an entity that is not there.
    workflow["hasPart"] = [
        {"@id": entities[n].id}
        for n in sorted(entities)
        if n.startswith(f"{SOURCE_DIR}/") and n != WORKFLOW
    ]
    cluster = _add_run(crate, study, workflow, entities, results, values, epoch)
    # RO-Crate 1.1's context lacks schema.org's sha256 and the profile type (1.2 added both):
    # define them as 1.2 does.
    crate.metadata.extra_terms["sha256"] = SHA256_TERM
    crate.metadata.extra_terms["Profile"] = PROFILE_TERM
    if cluster is not None:  # Workflow Run Crate's term, beyond RO-Crate 1.1's context
        crate.metadata.extra_terms["environment"] = ENVIRONMENT_TERM
    document = crate.metadata.generate()
    return (json.dumps(document, indent=2, sort_keys=True, ensure_ascii=False) + "\n").encode()


def _entity(crate: Any, ident: str, kind: str | list[str], **properties: Any) -> Any:
    """Add a context entity of type ``kind`` to ``crate`` and return it."""
    from rocrate.model import ContextEntity

    return crate.add(ContextEntity(crate, ident, properties={"@type": kind, **properties}))


def _add_software(crate: Any, software: Mapping[str, str]) -> list[Any]:
    """The packages of the run, Python first: the workflow's ``softwareRequirements``."""
    apps = []
    for name, version in sorted(software.items()):
        if name in ("python", "platform"):
            continue
        props = {"name": name, "softwareVersion": version}
        if name == "arcmax":  # not on PyPI: its source is in the crate
            ident = "#software-arcmax"
            props["description"] = (
                f"the package that computed the results; its source is {SOURCE_DIR}/src/arcmax/"
            )
        else:
            ident = f"https://pypi.org/project/{name}/{version}/"
            props["url"] = f"https://pypi.org/project/{name}/"
        apps.append(_entity(crate, ident, "SoftwareApplication", **props))
    python = _entity(
        crate,
        f"https://www.python.org/downloads/release/python-{software.get('python', '')}/",
        "SoftwareApplication",
        name="Python",
        softwareVersion=software.get("python", ""),
        url="https://www.python.org/",
    )
    return [python, *apps]


def _add_workflow(
    crate: Any,
    code_license: Any,
    inputs: list[Any],
    outputs: Mapping[str, Any],
    requirements: list[Any],
) -> Any:
    """The workflow entity (the root ``Snakefile``), the crate's ``mainEntity``."""
    from arcmax import __version__

    return crate.add_workflow(
        dest_path=WORKFLOW,
        main=True,
        lang="snakemake",
        properties={
            "name": "arcmax pipeline",
            "description": "The Snakemake workflow of arcmax (root Snakefile; rules in "
            f"{SOURCE_DIR}/workflow/), with what it takes to run the study again: configs, "
            f"profile, the arcmax package and its lock file (cd {SOURCE_DIR} && uv run "
            "snakemake --cores 2 --configfile ../config.yaml).",
            "version": __version__,
            "license": {"@id": code_license.id},
            "input": [{"@id": p.id} for p in inputs],
            "output": [{"@id": p.id} for p in outputs.values()],
            "softwareRequirements": [{"@id": a.id} for a in requirements],
            "conformsTo": {"@id": COMPUTATIONAL_WORKFLOW_PROFILE},
        },
    )


def _add_files(
    crate: Any,
    members: Mapping[str, bytes | str | os.PathLike[str]],
    digests: Mapping[str, tuple[str, int]] | None,
    results: list[str],
    outputs: Mapping[str, Any],
    data_license: Any,
    workflow: Any,
    config_param: Any,
) -> dict[str, Any]:
    """One ``File`` entity per member, by path (the workflow's is the workflow entity)."""
    results_set = set(results)
    entities = {}
    for name in sorted(members):
        data = members[name]
        sha, size = (digests or {}).get(name) or file_digest(data)
        props: dict[str, Any] = {
            "encodingFormat": media_type(name),
            "contentSize": str(size),
            "sha256": sha,
        }
        if name in results_set:
            props["exampleOfWork"] = {"@id": outputs[result_kind(name)].id}
            props["license"] = {"@id": data_license.id}
        columns = table_columns(name, data)
        if columns is not None:
            kind = result_kind(name)
            props["variableMeasured"] = [
                {"@id": _column_entity(crate, kind, column).id} for column in columns
            ]
        if name == WORKFLOW:
            workflow._jsonld.update(props)
            entities[name] = workflow
            continue
        if name == "config.yaml":
            props["exampleOfWork"] = {"@id": config_param.id}
            props["description"] = "the resolved config of the run"
        if name == "README.md":  # the data card: about the crate as a whole
            props["about"] = {"@id": "./"}
        entities[name] = crate.add_file(dest_path=name, properties=props)
    return entities


def _add_run(
    crate: Any,
    study: str,
    workflow: Any,
    entities: Mapping[str, Any],
    results: list[str],
    values: list[Any],
    epoch: int | None,
) -> dict[str, Any] | None:
    """The run (a ``CreateAction``) and where it ran; returns the SLURM run, or None."""
    description = (
        f"The run of the arcmax workflow ({WORKFLOW}) that made the results of study "
        f"'{study}' from its config (config.yaml)"
    )
    action_props: dict[str, Any] = {
        "name": f"Run of the arcmax workflow for study {study}",
        "instrument": {"@id": workflow.id},
        "object": [{"@id": "config.yaml"}] * ("config.yaml" in entities)
        + [{"@id": pv.id} for pv in values],
        "result": [{"@id": entities[n].id} for n in sorted(set(results))],
        # A literal, as Process Run Crate 0.5 writes it (roc-validator checks the string).
        "actionStatus": "http://schema.org/CompletedActionStatus",
    }
    cluster = slurm_run()
    if cluster is not None:
        where = f" SLURM cluster '{cluster['cluster']}'" if cluster["cluster"] else " SLURM"
        description += (
            f", on{where} through Snakemake's slurm executor, as SLURM jobs "
            + ", ".join(cluster["job_ids"])
            + f" (job name {cluster['run_id']})"
        )
        environment = [
            _entity(crate, f"#run-{study}-{key}", "PropertyValue", name=key, value=value)
            for key, value in (
                ("executor", cluster["executor"]),
                ("slurm_cluster", cluster["cluster"]),
                ("slurm_job_name", cluster["run_id"]),
                ("slurm_job_ids", cluster["job_ids"]),
            )
        ]
        action_props["environment"] = [{"@id": e.id} for e in environment]
    action_props["description"] = description + "."
    if epoch is not None:
        action_props["endTime"] = iso_time(epoch)
    action = _entity(crate, f"#run-{study}", "CreateAction", **action_props)
    crate.root_dataset["mentions"] = {"@id": action.id}
    return cluster


def _column_entity(crate: Any, kind: str, column: str) -> Any:
    """The entity of a table's column (one per kind of table and column)."""
    ident = f"#column-{kind}-{column}"
    found = crate.get(ident)
    if found is not None:
        return found
    unit, text = column_description(kind, column)
    props = {"name": column, "propertyID": column, "description": text}
    if unit is not None:
        props["unitText"] = unit
    return _entity(crate, ident, "PropertyValue", **props)


def _fix_profiles(crate: Any) -> None:
    """Add the Workflow Run Crate profiles to the root's ``conformsTo`` (beside WROC's)."""
    for ident, (name, version) in PROFILES.items():
        if ident not in crate:
            entity = _entity(crate, ident, ["CreativeWork", "Profile"], name=name, version=version)
            crate.root_dataset.append_to("conformsTo", entity)
