"""The study archive as a Workflow Run RO-Crate (arcmax.data.crate), validated by roc-validator.

- The session's archive (tests/configs/small.yaml) is extracted and validated by
  ``roc-validator`` against the ``workflow-run-crate`` profile at the REQUIRED level, offline:
  its HTTP cache is filled beforehand with the RO-Crate 1.1 JSON-LD context that ``rocrate``
  ships, and ``offline=True`` serves requests from that cache only.  Any issue fails.  A copy
  whose metadata lost the CreateAction's ``instrument`` must fail, so that the validation is
  known to bite.
- The content: the workflow (mainEntity, types, language, inputs), the run (instrument, object,
  result), every config key as a FormalParameter whose PropertyValue holds the config's value,
  every file with its real size and SHA-256, every table column with a unit, the software
  versions of software.json, the data licence and the paper's citation.
- Times: SOURCE_DATE_EPOCH sets datePublished and the run's endTime; without it the crate is
  dated 1970-01-01 and the run has no endTime; a malformed value is refused.
- ``arcmax verify`` checks the archive against the crate: a crate checksum that disagrees with
  the file, a file the crate does not describe and a described file that is missing are named.
"""

from __future__ import annotations

import copy
import importlib.resources
import io
import json
import tarfile
from pathlib import Path

import pytest
import yaml

from arcmax.data.archive import build_study_archive, source_files
from arcmax.data.build_time import iso_time, source_date_epoch
from arcmax.data.citation import PAPER
from arcmax.data.container import archive_bytes
from arcmax.data.crate import CRATE_METADATA, DATA_LICENSE, crate_metadata
from arcmax.data.file_entities import table_columns
from arcmax.data.verify import verify_archive

STUDY = "small"
REPO = Path(__file__).resolve().parents[1]
#: The JSON-LD context of RO-Crate 1.1, the one the crate names.
CONTEXT_URL = "https://w3id.org/ro/crate/1.1/context"


@pytest.fixture(scope="module")
def archive(small_run: Path) -> Path:
    return small_run / "results" / f"{STUDY}.tar.gz"


def _members(path: Path) -> dict[str, bytes]:
    with tarfile.open(path, "r:gz") as tar:
        return {m.name[len(STUDY) + 1 :]: tar.extractfile(m).read() for m in tar if m.isfile()}


@pytest.fixture(scope="module")
def members(archive: Path) -> dict[str, bytes]:
    return _members(archive)


@pytest.fixture(scope="module")
def crate(members: dict[str, bytes]) -> dict:
    return json.loads(members[CRATE_METADATA])


def _graph(crate: dict) -> dict[str, dict]:
    return {entity["@id"]: entity for entity in crate["@graph"]}


#: Archive members that are not results of the run (the rest are: results/<study>/...).
NOT_RESULTS = {"config.yaml", "software.json", "README.md", "manifest.json"}


def _results(members) -> set[str]:
    return {
        n
        for n in members
        if n not in NOT_RESULTS and n != CRATE_METADATA and not n.startswith("source/")
    }


def _ids(value) -> list[str]:
    return [v["@id"] for v in (value if isinstance(value, list) else [value])]


def _unquote(ident: str) -> str:
    from urllib.parse import unquote

    return unquote(ident)


# --- roc-validator, offline ----------------------------------------------------------------


@pytest.fixture(scope="module")
def validator_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An HTTP cache for roc-validator holding rocrate's copy of the RO-Crate 1.1 context."""
    import requests
    import urllib3
    from requests_cache import CachedSession

    text = importlib.resources.files("rocrate").joinpath("data/ro-crate.jsonld").read_bytes()
    assert json.loads(text)["@id"] == CONTEXT_URL  # the shipped copy is the named context
    path = tmp_path_factory.mktemp("roc_cache") / "http_cache"
    session = CachedSession(cache_name=str(path), backend="sqlite", expire_after=-1)
    response = requests.Response()
    response.status_code = 200
    response._content = text
    response.headers["Content-Type"] = "application/ld+json"
    response.url = CONTEXT_URL
    response.encoding = "utf-8"
    response.raw = urllib3.HTTPResponse(
        body=io.BytesIO(text),
        headers=dict(response.headers),
        status=200,
        preload_content=False,
        request_url=CONTEXT_URL,
    )
    response.request = requests.Request("GET", CONTEXT_URL).prepare()
    session.cache.save_response(response)
    session.close()
    return path


def _validate(crate_dir: Path, cache: Path, level: str = "REQUIRED") -> list[str]:
    from rocrate_validator import services
    from rocrate_validator.models import Severity, ValidationSettings

    settings = ValidationSettings(
        rocrate_uri=str(crate_dir),
        profile_identifier="workflow-run-crate",
        requirement_severity=Severity[level],
        offline=True,
        cache_path=str(cache),
    )
    result = services.validate(settings)
    issues = [f"{i.severity.name} {i.check.identifier}: {i.message}" for i in result.get_issues()]
    assert result.passed() == (not issues)
    return issues


def _extract(archive: Path, where: Path) -> Path:
    with tarfile.open(archive, "r:gz") as tar:
        tar.extractall(where, filter="data")
    return where / STUDY


def test_roc_validator_passes_the_workflow_run_crate_at_required_level(
    archive: Path, tmp_path: Path, validator_cache: Path
) -> None:
    root = _extract(archive, tmp_path)
    assert _validate(root, validator_cache) == []


def test_roc_validator_at_recommended_level_finds_only_what_needs_unknown_facts(
    small_results: Path, members: dict[str, bytes], tmp_path: Path, validator_cache: Path
) -> None:
    """At RECOMMENDED: every check passes but those of RECOMMENDED_OPEN (a public address,
    the person who ran the study, a publisher), on the archive as a reproducible build makes
    it (SOURCE_DATE_EPOCH set: the run's endTime, a RECOMMENDED property, needs a time)."""
    from arcmax.data.crate import RECOMMENDED_OPEN

    out = build_study_archive(
        tmp_path / "dated.tar.gz",
        root=small_results,
        files=[str(small_results / n) for n in sorted(_results(members))],
        config=yaml.safe_load(members["config.yaml"]),
        sources=[str(path) for path in source_files(REPO)],
        source_root=REPO,
        environ={"SOURCE_DATE_EPOCH": "1700000000"},
    )
    root = _extract(out, tmp_path / "x")
    issues = _validate(root, validator_cache, "RECOMMENDED")
    checks = {issue.split()[1].rstrip(":") for issue in issues}
    assert checks == set(RECOMMENDED_OPEN), issues
    # The undated archive of the session lacks only the endTime besides.
    undated_root = _extract(small_results.parent / f"{STUDY}.tar.gz", tmp_path / "y")
    undated = _validate(undated_root, validator_cache, "RECOMMENDED")
    assert {i.split()[1].rstrip(":") for i in undated} == checks | {"process-run-crate-0.5_8.4"}


def test_roc_validator_catches_a_crate_without_the_runs_instrument(
    archive: Path, tmp_path: Path, validator_cache: Path
) -> None:
    root = _extract(archive, tmp_path)
    meta = json.loads((root / CRATE_METADATA).read_text())
    for entity in meta["@graph"]:
        if entity.get("@type") == "CreateAction":
            del entity["instrument"]
    (root / CRATE_METADATA).write_text(json.dumps(meta))
    issues = _validate(root, validator_cache)
    assert issues and any("REQUIRED" in issue for issue in issues), issues


# --- content ---------------------------------------------------------------------------------


def test_workflow_run_and_parameters(crate: dict, members: dict[str, bytes]) -> None:
    graph = _graph(crate)
    root = graph["./"]
    profiles = set(_ids(root["conformsTo"]))
    assert {
        "https://w3id.org/ro/wfrun/process/0.5",
        "https://w3id.org/ro/wfrun/workflow/0.5",
        "https://w3id.org/workflowhub/workflow-ro-crate/1.0",
    } <= profiles
    workflow = graph[root["mainEntity"]["@id"]]
    assert workflow["@id"] == "source/Snakefile"
    assert set(workflow["@type"]) == {"File", "SoftwareSourceCode", "ComputationalWorkflow"}
    assert members["source/Snakefile"] == (REPO / "Snakefile").read_bytes()
    assert "snakemake" in graph[workflow["programmingLanguage"]["@id"]]["name"].lower()
    for part in _ids(workflow["hasPart"]):
        rel = _unquote(part)[len("source/") :]
        assert members[_unquote(part)] == (REPO / rel).read_bytes(), part

    actions = [e for e in crate["@graph"] if e.get("@type") == "CreateAction"]
    assert len(actions) == 1
    action = actions[0]
    assert _ids(action["instrument"]) == [workflow["@id"]]
    assert _ids(root["mentions"]) == [action["@id"]]

    # Every config key is a formal parameter of the workflow, with the run's value.
    config = yaml.safe_load(members["config.yaml"])

    def flat(mapping, prefix=""):
        for key, value in mapping.items():
            if isinstance(value, dict) and value:
                yield from flat(value, f"{prefix}{key}.")
            else:
                yield f"{prefix}{key}", value

    values = {graph[i]["name"]: graph[i] for i in _ids(action["object"]) if i != "config.yaml"}
    inputs = {graph[i]["name"]: graph[i] for i in _ids(workflow["input"])}
    expected = dict(flat(config))
    assert set(values) == set(expected)
    assert set(inputs) == set(expected) | {"configfile"}
    for key, value in expected.items():
        pv = values[key]
        assert pv["@type"] == "PropertyValue"
        assert pv["value"] == _encoded(value), key
        param = graph[pv["exampleOfWork"]["@id"]]
        assert param["@type"] == "FormalParameter" and param["name"] == key
        assert param["workExample"]["@id"] == pv["@id"]
        assert param["additionalType"] in ("Text", "Float", "Integer", "Boolean")
    assert "config.yaml" in _ids(action["object"])

    # Results: every file of results/<study>/ (sweeps, optima, fits, maxima, figures).
    results = {_unquote(i) for i in _ids(action["result"])}
    expected_results = _results(members)
    assert results == expected_results
    outputs = set(_ids(workflow["output"]))
    for name in results:
        assert graph[_quote_like(crate, name)]["exampleOfWork"]["@id"] in outputs


def _encoded(value):
    """A config value as the crate states it: a mapping inside a list as sorted JSON text, a
    one-element list as its element (JSON-LD reads both alike)."""
    if isinstance(value, list):
        items = [_encoded(v) for v in value]
        return items[0] if len(items) == 1 else items
    return json.dumps(value, sort_keys=True) if isinstance(value, dict) else value


def _quote_like(crate: dict, name: str) -> str:
    for entity in crate["@graph"]:
        if _unquote(entity["@id"]) == name:
            return entity["@id"]
    raise KeyError(name)


def test_every_file_has_format_size_and_checksum(crate: dict, members: dict[str, bytes]) -> None:
    import hashlib

    files = {
        _unquote(e["@id"]): e
        for e in crate["@graph"]
        if "File" in (e["@type"] if isinstance(e["@type"], list) else [e["@type"]])
        and "://" not in e["@id"]
    }
    assert set(files) == set(members) - {CRATE_METADATA, "manifest.json"}
    assert set(_ids(_graph(crate)["./"]["hasPart"])) == {_quote_like(crate, n) for n in files}
    for name, entity in files.items():
        assert entity["contentSize"] == str(len(members[name])), name
        assert entity["sha256"] == hashlib.sha256(members[name]).hexdigest(), name
        assert "/" in entity["encodingFormat"], name
    formats = {n.rsplit(".", 1)[-1]: files[n]["encodingFormat"] for n in files if "." in n}
    assert formats["parquet"] == "application/vnd.apache.parquet"
    assert formats["csv"] == "text/csv" and formats["png"] == "image/png"
    assert formats["pdf"] == "application/pdf" and formats["json"] == "application/json"


def test_every_table_column_has_a_unit_and_description(
    crate: dict, members: dict[str, bytes]
) -> None:
    graph = _graph(crate)
    tables = 0
    for name, data in members.items():
        columns = table_columns(name, data)
        if columns is None:
            continue
        tables += 1
        entity = graph[_quote_like(crate, name)]
        described = [graph[i] for i in _ids(entity["variableMeasured"])]
        assert [c["name"] for c in described] == columns, name
        for column in described:
            assert column["@type"] == "PropertyValue"
            assert column["propertyID"] == column["name"]
            assert column.get("unitText"), (name, column["name"])
            assert column["description"] != "undocumented column", (name, column["name"])
    assert tables >= 5  # sweeps, fits (Parquet, CSV), maxima (Parquet, CSV)
    units = {
        c["name"]: c["unitText"] for c in crate["@graph"] if c["@id"].startswith("#column-maxima-")
    }
    assert units["theta_max_deg"] == "degrees" and units["arc_length_max"] == "m"
    assert units["v0"] == "m/s" and units["g"] == "m/s^2"


def test_software_licence_and_citation(crate: dict, members: dict[str, bytes]) -> None:
    graph = _graph(crate)
    software = json.loads(members["software.json"])
    workflow = graph["source/Snakefile"]
    apps = {
        graph[i]["name"]: graph[i]["softwareVersion"]
        for i in _ids(workflow["softwareRequirements"])
    }
    for name in ("arcmax", "numpy", "scipy", "pandas", "pyarrow", "matplotlib", "snakemake"):
        assert apps[name] == software[name], name
    assert apps["Python"] == software["python"]
    root = graph["./"]
    assert root["license"]["@id"] == DATA_LICENSE[0] == "https://spdx.org/licenses/CC-BY-4.0"
    paper = graph[root["citation"]["@id"]]
    assert paper["@type"] == "ScholarlyArticle"
    assert paper["@id"] == "https://doi.org/10.4236/ajcm.2021.112007"
    assert paper["name"].startswith("What Projective Angle Makes the Arc-Length")
    assert graph[paper["author"]["@id"]]["name"] == "Haiduke Sarafian"
    assert paper["datePublished"] == "2021"
    issue = graph[paper["isPartOf"]["@id"]]
    volume = graph[issue["isPartOf"]["@id"]]
    journal = graph[volume["isPartOf"]["@id"]]
    assert (journal["name"], volume["volumeNumber"], issue["issueNumber"]) == (
        "American Journal of Computational Mathematics",
        "11",
        "2",
    )
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    (reference,) = cff["references"]
    assert reference["doi"] == PAPER["doi"] and reference["year"] == int(PAPER["year"])
    assert reference["authors"][0]["family-names"] == "Sarafian"


# --- times -----------------------------------------------------------------------------------


def test_times_come_from_source_date_epoch(
    small_results: Path, members: dict[str, bytes], crate: dict, tmp_path: Path
) -> None:
    # The session's archive: built without SOURCE_DATE_EPOCH (see tests/workflow_helpers.py).
    action = next(e for e in crate["@graph"] if e.get("@type") == "CreateAction")
    if "SOURCE_DATE_EPOCH" not in __import__("os").environ:
        assert _graph(crate)["./"]["datePublished"] == "1970-01-01T00:00:00+00:00"
        assert "endTime" not in action
    # Rebuild the same archive with SOURCE_DATE_EPOCH set: only the crate (and so the
    # manifest) change, and the crate carries the time.
    epoch = 1_700_000_000
    files = [str(small_results / n) for n in sorted(_results(members))]
    sources = [str(path) for path in source_files(REPO)]
    out = build_study_archive(
        tmp_path / "dated.tar.gz",
        root=small_results,
        files=files,
        config=yaml.safe_load(members["config.yaml"]),
        sources=sources,
        source_root=REPO,
        environ={"SOURCE_DATE_EPOCH": str(epoch)},
    )
    dated = _members(out)
    assert set(dated) == set(members)
    changed = {n for n in members if dated[n] != members[n]}
    assert changed == {CRATE_METADATA, "manifest.json"}
    meta = json.loads(dated[CRATE_METADATA])
    assert _graph(meta)["./"]["datePublished"] == iso_time(epoch) == "2023-11-14T22:13:20+00:00"
    action = next(e for e in meta["@graph"] if e.get("@type") == "CreateAction")
    assert action["endTime"] == "2023-11-14T22:13:20+00:00"
    assert verify_archive(out) == []


def test_source_date_epoch_must_be_an_integer() -> None:
    assert source_date_epoch({}) is None
    assert source_date_epoch({"SOURCE_DATE_EPOCH": " 42 "}) == 42
    for bad in ("-1", "1.5", "yesterday"):
        with pytest.raises(ValueError, match="SOURCE_DATE_EPOCH"):
            source_date_epoch({"SOURCE_DATE_EPOCH": bad})


def test_crate_metadata_is_deterministic(members: dict[str, bytes]) -> None:
    inputs = {n: d for n, d in members.items() if n not in (CRATE_METADATA, "manifest.json")}
    config = yaml.safe_load(members["config.yaml"])
    software = json.loads(members["software.json"])
    results = sorted(_results(inputs))
    first = crate_metadata(STUDY, inputs, config, software, results, None)
    assert first == crate_metadata(
        STUDY, dict(reversed(list(inputs.items()))), config, software, results, None
    )


# --- where the run ran ------------------------------------------------------------------------


def test_slurm_run_lists_the_runs_jobs_from_sacct_else_squeue() -> None:
    import subprocess

    from arcmax.data.slurm import slurm_run

    calls = []

    # In a job step SLURM_JOB_NAME is the step's ("python"): the job's name is asked for.
    env = {"SLURM_JOB_ID": "12", "SLURM_JOB_NAME": "python", "SLURM_CLUSTER_NAME": "c1"}

    def stand_in(answers):
        def run(argv, **kwargs):
            calls.append(argv)
            if "--jobs=12" in argv:  # the job's name
                code, out = answers.get("name", (0, "run-x\n"))
            else:
                code, out = answers[argv[0]]
            return subprocess.CompletedProcess(argv, code, out, "")

        return run

    with_accounting = stand_in({"sacct": (0, "9\n10\n12\n"), "squeue": (0, "")})
    assert slurm_run(env, with_accounting) == {
        "executor": "slurm",
        "cluster": "c1",
        "run_id": "run-x",
        "job_ids": ["9", "10", "12"],  # by number
    }
    assert calls[0][0] == "squeue" and "--format=%j" in calls[0]
    assert calls[1][0] == "sacct" and "--name=run-x" in calls[1]
    # No accounting: sacct fails, squeue (all states) answers.
    without = stand_in({"sacct": (1, ""), "squeue": (0, "11\n12\n")})
    assert slurm_run(env, without)["job_ids"] == ["11", "12"]
    # Neither answers: this job's own id still, and the name from the environment.
    neither = stand_in({"sacct": (1, ""), "squeue": (1, ""), "name": (1, "")})
    assert slurm_run(env, neither)["job_ids"] == ["12"]
    assert slurm_run(env, neither)["run_id"] == "python"
    assert slurm_run({}, neither) is None  # not a SLURM job


def test_a_crate_built_in_a_slurm_job_records_executor_and_job_ids(
    members: dict[str, bytes], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    import os
    import stat

    # The job's environment and a squeue that knows the run's jobs (no sacct on PATH).
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    squeue = bin_dir / "squeue"
    squeue.write_text("#!/bin/sh\nprintf '7\\n8\\n21\\n'\n")
    squeue.chmod(squeue.stat().st_mode | stat.S_IEXEC)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}/usr/bin/false-dir")
    monkeypatch.setenv("SLURM_JOB_ID", "21")
    monkeypatch.setenv("SLURM_JOB_NAME", "uuid-1")
    monkeypatch.setenv("SLURM_CLUSTER_NAME", "arcmax")
    inputs = {n: d for n, d in members.items() if n not in (CRATE_METADATA, "manifest.json")}
    config = yaml.safe_load(members["config.yaml"])
    software = json.loads(members["software.json"])
    meta = json.loads(
        crate_metadata(STUDY, inputs, config, software, sorted(_results(inputs)), None)
    )
    graph = _graph(meta)
    action = next(e for e in meta["@graph"] if e.get("@type") == "CreateAction")
    environment = {graph[i]["name"]: graph[i]["value"] for i in _ids(action["environment"])}
    assert environment == {
        "executor": "slurm",
        "slurm_cluster": "arcmax",
        "slurm_job_name": "uuid-1",
        "slurm_job_ids": ["7", "8", "21"],
    }
    assert "SLURM jobs 7, 8, 21" in action["description"]
    extra = next(c for c in meta["@context"] if isinstance(c, dict))
    assert extra["environment"] == "https://w3id.org/ro/terms/workflow-run#environment"
    # Built outside SLURM (the session's archive): no environment, the same description stem.
    session = json.loads(members[CRATE_METADATA])["@graph"]
    local = next(e for e in session if e.get("@type") == "CreateAction")
    assert "environment" not in local and "SLURM" not in local["description"]
    assert action["description"].startswith(local["description"].rstrip("."))


# --- verify against the crate ---------------------------------------------------------------


def _rebuild(members: dict[str, bytes], meta: dict, path: Path) -> Path:
    """The archive with altered crate metadata and a manifest that agrees with it."""
    files = {n: d for n, d in members.items() if n != "manifest.json"}
    files[CRATE_METADATA] = json.dumps(meta).encode()
    path.write_bytes(archive_bytes(STUDY, files))
    return path


def test_verify_names_a_file_whose_crate_checksum_disagrees(
    members: dict[str, bytes], crate: dict, tmp_path: Path
) -> None:
    meta = copy.deepcopy(crate)
    target = "maxima.parquet"
    for entity in meta["@graph"]:
        if entity["@id"] == target:
            entity["sha256"] = "0" * 64
    problems = verify_archive(_rebuild(members, meta, tmp_path / "a.tar.gz"))
    assert len(problems) == 1, problems
    assert problems[0].startswith(f"{STUDY}/{target}: differs from {CRATE_METADATA}")


def test_verify_names_files_missing_from_or_unknown_to_the_crate(
    members: dict[str, bytes], crate: dict, tmp_path: Path
) -> None:
    meta = copy.deepcopy(crate)
    meta["@graph"] = [e for e in meta["@graph"] if e["@id"] != "maxima.csv"]
    meta["@graph"].append(
        {"@id": "ghost.parquet", "@type": "File", "sha256": "0" * 64, "contentSize": "1"}
    )
    problems = verify_archive(_rebuild(members, meta, tmp_path / "b.tar.gz"))
    assert sorted(problems) == [
        f"{STUDY}/ghost.parquet: missing (described in {CRATE_METADATA})",
        f"{STUDY}/maxima.csv: not described in {CRATE_METADATA}",
    ]


def test_verify_requires_the_crate(members: dict[str, bytes], tmp_path: Path) -> None:
    files = {n: d for n, d in members.items() if n not in ("manifest.json", CRATE_METADATA)}
    path = tmp_path / "c.tar.gz"
    path.write_bytes(archive_bytes(STUDY, files))
    assert verify_archive(path) == [
        f"{STUDY}/{CRATE_METADATA}: missing; the archive is not an RO-Crate"
    ]


def test_every_link_names_an_entity_of_the_graph(crate: dict) -> None:
    """JSON-LD compares ids as IRIs: ``model=linear`` is not ``model%3Dlinear``.  The run's
    ``result`` had named the shards by bare path, so it linked to nothing (roc-validator's
    process-run-crate-0.5_10.1, at RECOMMENDED)."""
    graph = _graph(crate)

    def links(value):
        if isinstance(value, dict):
            if set(value) == {"@id"}:
                yield value["@id"]
            else:
                for inner in value.values():
                    yield from links(inner)
        elif isinstance(value, list):
            for inner in value:
                yield from links(inner)

    local = [
        (entity["@id"], key, target)
        for entity in crate["@graph"]
        for key, value in entity.items()
        if key != "@id"
        for target in links(value)
        if "://" not in target and not target.startswith("http")
    ]
    assert local, "no links found"
    dangling = [(source, key, target) for source, key, target in local if target not in graph]
    assert dangling == []
    action = next(e for e in crate["@graph"] if e.get("@type") == "CreateAction")
    shards = [i for i in _ids(action["result"]) if "shard-" in i]
    assert shards and all("%3D" in i for i in shards), shards


def test_media_types_and_terms_are_defined(crate: dict) -> None:
    files = {_unquote(e["@id"]): e for e in crate["@graph"] if "contentSize" in e}
    assert files["maxima.html"]["encodingFormat"] == "text/html"
    txt = [n for n in files if n.endswith(".txt")]
    assert txt and all(files[n]["encodingFormat"] == "text/plain" for n in txt)
    assert not [n for n, e in files.items() if e["encodingFormat"] == "application/octet-stream"]
    # Types used beyond RO-Crate 1.1's context are defined in the crate's own context.
    extra = next(c for c in crate["@context"] if isinstance(c, dict))
    assert extra["Profile"] == "http://www.w3.org/ns/dx/prof/Profile"
    profiles = [e for e in crate["@graph"] if "Profile" in e.get("@type", [])]
    assert len(profiles) == 3
