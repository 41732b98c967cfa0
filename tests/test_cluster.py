"""Cluster execution through Snakemake's executor plugins, without a cluster.

The stand-in scheduler of ``tests/cluster_standins/fake_scheduler.py`` plays the commands that
the plugins call (``sbatch``, ``sacct``, ``squeue``, ``scancel``, ``srun``, ``sinfo``,
``scontrol``, ``sacctmgr``; ``qsub`` and a status command for cluster-generic); it runs each
submitted job in the background on this machine and reports its state as SLURM does.

- The study of ``tests/configs/cluster.yaml`` runs three ways at once, each in its own copy of
  the project: locally with ``--cores 2``, through the real ``snakemake-executor-plugin-slurm``
  with ``profiles/slurm``, and through ``snakemake-executor-plugin-cluster-generic`` with
  ``profiles/cluster-generic`` (its first ``collect_maxima`` job made to fail, so that it is
  retried).  Every result file, and the archive, must be byte-identical across the three.
- What reached the scheduler must match the rules: the expected threads, ``mem_mb`` and
  ``runtime`` of every job are read from the workflow's own dry run (not a list in this file),
  and each ``sbatch`` call must carry them (``--cpus-per-task``, ``--mem``, ``-t``), with the
  plugin's job name (the run's id, the same for all), its ``--comment`` naming rule and
  wildcards, the account and partition the stand-ins report, and one ``srun`` job step inside.
- A job that fails on every attempt is submitted ``1 + retries`` times (the profile's
  ``retries``); the run ends non-zero naming the rule and its log, and leaves no output of
  that job, whole or partial, and no temporary file.

The plugins poll: the tests set the first status check and the polling interval to 1 s.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from workflow_helpers import (
    REPO,
    assert_same_results,
    job_counts,
    local_rules,
    make_project,
    snakemake_command,
    tree_digest,
)

sys.path.insert(0, str(Path(__file__).parent / "cluster_standins"))
import fake_scheduler


def _required_by() -> str | None:
    """The variable that makes the cluster tests required (``.ci/run`` sets the first)."""
    for name in ("ARCMAX_REQUIRE_CLUSTER", "CI"):
        if os.environ.get(name, "").strip().lower() not in ("", "0", "false", "no"):
            return name
    return None


@pytest.fixture(scope="module", autouse=True)
def _plugins_or_skip() -> None:
    """Skip without the cluster group's plugins, or fail each test where they are required:
    a fixture, so that the rest of the suite still runs."""
    import importlib.util

    for name in ("snakemake_executor_plugin_slurm", "snakemake_executor_plugin_cluster_generic"):
        if importlib.util.find_spec(name) is None:
            if required := _required_by():
                pytest.fail(
                    f"{name} is missing and {required} is set: run `uv sync --group cluster`"
                    f" (as .ci/run does) or unset {required}"
                )
            pytest.skip(f"{name} is not installed: uv sync --group cluster")


CONFIG = "tests/configs/cluster.yaml"
STUDY = "cluster"
TARGETS = ("all", "archive")
#: Plugin polling for the tests (the profiles' own values suit a real cluster).
FAST_POLLING = ("--seconds-between-status-checks", "1", "--latency-wait", "5")
SLURM_FAST = ("--slurm-init-seconds-before-status-checks", "1", *FAST_POLLING)
GENERIC_STATUS = ("--cluster-generic-status-cmd", "qstatus")


def _env(project: Path, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "SNAKEMAKE_"))}
    bin_dir = fake_scheduler.install(project / "fakebin")
    env["PATH"] = os.pathsep.join([str(bin_dir), str(Path(sys.executable).parent), env["PATH"]])
    env["FAKE_SCHED_DIR"] = str(project / "scheduler")
    env.update(extra)
    return env


def _start(project: Path, *args: str, env: dict[str, str]) -> subprocess.Popen:
    out = open(project / "snakemake.out", "w")
    return subprocess.Popen(
        snakemake_command(*args, configfile=CONFIG),
        cwd=project,
        stdout=out,
        stderr=subprocess.STDOUT,
        text=True,
        env=env,
    )


def _finish(project: Path, proc: subprocess.Popen, timeout: float = 300) -> tuple[int, str]:
    code = proc.wait(timeout=timeout)
    return code, (project / "snakemake.out").read_text()


def _calls(project: Path, command: str) -> list[list[str]]:
    path = project / "scheduler" / "calls.jsonl"
    lines = path.read_text().splitlines() if path.exists() else []
    return [c["argv"] for c in map(json.loads, lines) if c["cmd"] == command]


def _options(argv: list[str], with_value: set[str]) -> dict[str, str]:
    opts, _ = fake_scheduler._options(argv, with_value)
    return opts


def _profile(name: str) -> dict:
    return yaml.safe_load((REPO / "profiles" / name / "config.yaml").read_text())


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[Path, int, str]]:
    """The study run locally, through the slurm plugin and through cluster-generic, and a run
    whose sweep job fails on every attempt, all at once (the plugins mostly wait)."""
    root = tmp_path_factory.mktemp("cluster")
    generic = ("--profile", "profiles/cluster-generic", *GENERIC_STATUS, *FAST_POLLING)
    setups = {
        "local": (("--cores", "2", *TARGETS), {}),
        "slurm": (
            ("--profile", "profiles/slurm", *SLURM_FAST, *TARGETS),
            {"FAKE_SCHED_SACCT_WAIT": "30"},
        ),
        "generic": (
            (*generic, *TARGETS),
            {"FAKE_SCHED_FAIL": r"^arcmax\.collect_maxima$", "FAKE_SCHED_FAIL_TIMES": "1"},
        ),
        # Every sweep job fails on every attempt (the rule is named sweep_<something>).
        "failing": ((*generic, "all"), {"FAKE_SCHED_FAIL": r"^arcmax\.sweep"}),
    }
    started = {}
    for name, (args, extra) in setups.items():
        project = make_project(root / name)
        started[name] = (project, _start(project, *args, env=_env(project, **extra)))
    out = {}
    for name, (project, proc) in started.items():
        code, log = _finish(project, proc)
        out[name] = (project, code, log)
    for name, (_, code, log) in out.items():
        if name != "failing":
            assert code == 0, f"{name} run failed:\n{log[-4000:]}"
    return out


@pytest.fixture(scope="module")
def declared(runs) -> list[dict[str, object]]:
    """The jobs of the study as the workflow declares them (one dry run for the module)."""
    return _declared_jobs(runs["local"][0])


def _declared_jobs(project: Path) -> list[dict[str, object]]:
    """Rule, wildcards, threads, mem_mb and runtime of every job, from the workflow's dry run.

    ``--cores`` is set high so that Snakemake does not scale a rule's threads down to the
    local core count (a cluster job gets what the rule declares).
    """
    done = subprocess.run(
        snakemake_command("-n", "-F", "--cores", "256", *TARGETS, configfile=CONFIG),
        cwd=project,
        capture_output=True,
        text=True,
        env=_env(project),
    )
    assert done.returncode == 0, done.stderr[-3000:]
    local = local_rules()
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", done.stdout):
        head = re.match(r"(local)?rule (\w+):", block)
        if not head or head.group(2) in local or not re.search(r"^\s+output: ", block, re.M):
            continue  # localrules, and rules without outputs (all, archive): never submitted
        wildcards = re.search(r"^\s+wildcards: (.*)$", block, re.M)
        logs = re.search(r"^\s+log: (.*)$", block, re.M)
        outputs = re.search(r"^\s+output: (.*)$", block, re.M)
        threads = re.search(r"^\s+threads: (\d+)$", block, re.M)
        resources = dict(
            item.split("=", 1)
            for item in re.search(r"^\s+resources: (.*)$", block, re.M).group(1).split(", ")
        )
        jobs.append(
            {
                "rule": head.group(2),
                "wildcards": [w.split("=", 1)[1] for w in wildcards.group(1).split(", ")]
                if wildcards
                else [],
                "log": logs.group(1).split(", ") if logs else [],
                "output": outputs.group(1).split(", "),
                "threads": int(threads.group(1)) if threads else 1,
                "mem_mb": int(resources["mem_mb"]),
                "runtime": int(resources["runtime"]),
            }
        )
    assert jobs, done.stdout[-3000:]
    return jobs


def _result_files(project: Path) -> dict[str, str]:
    digest = tree_digest(project / "results")
    assert f"{STUDY}.tar.gz" in digest and len(digest) > 10
    return digest


def test_slurm_and_cluster_generic_runs_are_byte_identical_to_local(runs) -> None:
    _result_files(runs["local"][0])
    for name in ("slurm", "generic"):
        assert_same_results(runs[name][0], runs["local"][0], STUDY)  # the crate apart


def test_sbatch_gets_each_rules_resources(runs, declared) -> None:
    project, _, log = runs["slurm"]
    expected = {
        f"rule_{job['rule']}"
        + ("_wildcards_" + "_".join(job["wildcards"]) if job["wildcards"] else ""): job
        for job in declared
    }
    calls = [_options(argv, fake_scheduler.SBATCH_VALUES) for argv in _calls(project, "sbatch")]
    assert sorted(c["--comment"] for c in calls) == sorted(expected)  # each job once
    assert len({c["--job-name"] for c in calls}) == 1  # the plugin's run id, shared by all
    for call in calls:
        job = expected[call["--comment"]]
        assert call["--cpus-per-task"] == str(job["threads"]), call
        assert call["--mem"] == str(job["mem_mb"]), call
        assert call["-t"] == str(job["runtime"]), call
        assert call["--ntasks"] == "1"
        assert call["-A"] == fake_scheduler.ACCOUNT and call["-p"] == fake_scheduler.PARTITION
        assert call["-D"] == str(project)
        assert "--executor slurm-jobstep" in call["--wrap"]
    # Inside every job, the jobstep plugin ran the rule as one srun step with the job's CPUs.
    steps = [_options(argv, {"-n"}) for argv in _calls(project, "srun")]
    assert len(steps) == len(calls)
    assert sorted(s["--cpus-per-task"] for s in steps) == sorted(
        c["--cpus-per-task"] for c in calls
    )
    # The plugin polled by the run id: with squeue (the profile's status command), or sacct
    # where it finds MinJobAge too short for squeue (the stand-ins report none).
    polls = _calls(project, "squeue") + _calls(project, "sacct")
    assert any("--name" in argv and calls[0]["--job-name"] in argv for argv in polls)
    total = len(calls) + 2 + sum(job_counts(log).get(rule, 0) for rule in local_rules())
    assert f"{total} of {total} steps (100%) done" in log


def test_cluster_generic_submits_rule_resources_and_retries_a_failed_job(runs, declared) -> None:
    project, _, log = runs["generic"]
    calls = [_options(argv, fake_scheduler.QSUB_VALUES) for argv in _calls(project, "qsub")]
    want: dict[str, list[tuple[str, str]]] = {}
    for job in declared:
        limits = f"nodes=1:ppn={job['threads']},mem={job['mem_mb']}mb"
        limits += f",walltime=00:{job['runtime']}:00"
        want.setdefault(f"arcmax.{job['rule']}", []).append(limits)
    want["arcmax.collect_maxima"] *= 2  # failed once, resubmitted once
    got: dict[str, list[str]] = {}
    for call in calls:
        got.setdefault(call["-N"], []).append(call["-l"])
    assert {k: sorted(v) for k, v in got.items()} == {k: sorted(v) for k, v in want.items()}
    assert _profile("cluster-generic")["retries"] >= 1
    assert "Error in rule collect_maxima" in log  # the failed attempt was reported, then retried
    assert _calls(project, "qstatus")  # the status command was asked


def test_a_job_failing_every_attempt_is_retried_then_the_run_fails_cleanly(runs, declared) -> None:
    project, code, log = runs["failing"]
    assert code != 0
    retries = _profile("cluster-generic")["retries"]
    sweeps = [job for job in declared if job["rule"].startswith("sweep")]
    assert sweeps
    submitted = [_options(a, fake_scheduler.QSUB_VALUES)["-N"] for a in _calls(project, "qsub")]
    # Each sweep job was tried 1 + retries times.  Jobs that need no sweep may still run
    # (keep-going); nothing that needs one is ever submitted.
    assert sorted(n for n in submitted if n.startswith("arcmax.sweep")) == sorted(
        f"arcmax.{job['rule']}" for job in sweeps for _ in range(1 + retries)
    )
    assert not {"arcmax.collect_maxima", "arcmax.fit_polynomials", "arcmax.build_archive"} & set(
        submitted
    )
    for job in sweeps:
        assert f"Error in rule {job['rule']}" in log
        for path in job["log"]:
            assert path in log, path  # the failing job's log is named
        for path in job["output"]:
            assert not (project / path).exists(), path  # nothing of it, whole or partial
    results = project / "results"
    hidden = [p.relative_to(results) for p in results.rglob(".*")]
    assert hidden == [], hidden  # no temporary file either
    assert not list(results.rglob("*.parquet"))


def test_profiles_take_resources_from_the_rules() -> None:
    for name in ("slurm", "cluster-generic"):
        profile = _profile(name)
        assert profile["executor"] == name
        assert profile["jobs"] >= 10 and profile["retries"] >= 1 and profile["latency-wait"] >= 10
        # Defaults only fill in; the rules' own resources are never overridden by a profile.
        assert "set-resources" not in profile and "set-threads" not in profile
    submit = _profile("cluster-generic")["cluster-generic-submit-cmd"]
    for field in ("{threads}", "{resources.mem_mb}", "{resources.runtime}", "{rule}"):
        assert field in submit
