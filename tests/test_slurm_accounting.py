"""The study on a real SLURM cluster with accounting (slurmdbd on MariaDB, sacct status).

The cluster of ``tests/cluster/slurm_up.sh --accounting``, for this module (see
``tests/test_slurm.py`` for the cluster without accounting and the faults).

- Byte identity: the study through ``profiles/slurm`` with ``--slurm-status-command sacct``
  gives the files of a local ``--cores 2`` run (the archive's crate apart), and the crate names
  the executor and every SLURM job of the run.
- Resources: every job as the accounting database recorded it (``sacct``: ReqCPUS, ReqMem,
  Timelimit, by the job's comment) has its rule's threads, ``mem_mb`` and ``runtime``; the
  peak memory of each job step stays within its limit.
- Trap 2, a strict xfail: the plugin does not recognise the state of a cancelled job.
"""

from __future__ import annotations

import asyncio
import json
import logging
import os
import shlex
import subprocess
import sys
import tarfile
import time
import uuid
from pathlib import Path
from types import SimpleNamespace

import pytest
from workflow_helpers import assert_same_results, make_project, snakemake_command, wait_for

sys.path.insert(0, str(Path(__file__).parent / "cluster"))
import slurm_cluster
from test_cluster import _declared_jobs

CONFIG = "tests/configs/cluster.yaml"
STUDY = "cluster"
TARGETS = ("all", "archive")
FAST = ("--slurm-init-seconds-before-status-checks", "1", "--latency-wait", "5")
SACCT = ("--profile", "profiles/slurm", "--slurm-status-command", "sacct", *FAST)


@pytest.fixture(scope="module")
def cluster():
    """The cluster of this module, with accounting; down after its last test."""
    state = slurm_cluster.state_folder()
    up = slurm_cluster.start_cluster(state, accounting=True)
    started = slurm_cluster.daemon_pids(state)
    yield up
    lines = slurm_cluster.stop_cluster(up)
    slurm_cluster.remove_state(state)
    assert set(started) == {"munged", "mariadbd", "slurmdbd", "slurmctld", "slurmd"}, started
    for name, pid in started.items():
        assert not Path(f"/proc/{pid}").exists(), f"{name} (pid {pid}) still running"
        assert any(f"stopped {name} (pid {pid}" in line for line in lines), lines


def _env(cluster: slurm_cluster.Cluster) -> dict[str, str]:
    env = dict(cluster.env)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env["PATH"]])
    return env


def _run(project: Path, *args: str, env: dict[str, str]) -> subprocess.Popen:
    return subprocess.Popen(
        snakemake_command(*args, configfile=CONFIG),
        cwd=project,
        stdout=open(project / "snakemake.out", "w"),
        stderr=subprocess.STDOUT,
        text=True,
        env=env,
    )


@pytest.fixture(scope="module")
def runs(cluster, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The study locally and through profiles/slurm with sacct status, at once."""
    root = tmp_path_factory.mktemp("slurm-acct")
    env = _env(cluster)
    began = time.monotonic()
    projects = {name: make_project(root / name) for name in ("local", "slurm")}
    procs = {
        "local": _run(projects["local"], "--cores", "2", *TARGETS, env=env),
        "slurm": _run(projects["slurm"], *SACCT, *TARGETS, env=env),
    }
    for name, proc in procs.items():
        code = proc.wait(timeout=600)
        log = (projects[name] / "snakemake.out").read_text()
        assert code == 0, f"{name}:\n{log[-5000:]}"
    print(f"accounting runs: {time.monotonic() - began:.1f} s", file=sys.stderr)
    return projects


def _run_id(project: Path) -> str:
    import re

    return re.search(r"SLURM run ID: (\S+)", (project / "snakemake.out").read_text()).group(1)


def _sacct(cluster: slurm_cluster.Cluster, *args: str) -> list[list[str]]:
    text = cluster.run("sacct", "--noheader", "--parsable2", *args)
    return [line.split("|") for line in text.splitlines() if line]


@pytest.mark.slow
def test_slurm_with_sacct_status_is_byte_identical_and_the_crate_names_the_jobs(
    runs, cluster
) -> None:
    assert_same_results(runs["slurm"], runs["local"], STUDY)
    name = _run_id(runs["slurm"])
    jobs = {row[0] for row in _sacct(cluster, "-X", f"--name={name}", "--format=JobIDRaw")}
    with tarfile.open(runs["slurm"] / "results" / f"{STUDY}.tar.gz") as tar:
        crate = json.load(tar.extractfile(f"{STUDY}/ro-crate-metadata.json"))
    graph = {e["@id"]: e for e in crate["@graph"]}
    action = next(e for e in crate["@graph"] if e.get("@type") == "CreateAction")
    environment = {
        graph[i["@id"]]["name"]: graph[i["@id"]]["value"] for i in action["environment"]
    }
    assert environment["executor"] == "slurm"
    assert environment["slurm_cluster"] == "arcmax"
    assert environment["slurm_job_name"] == name
    # The archive is the run's last cluster job: it lists every job of the run, itself too.
    assert set(environment["slurm_job_ids"]) == jobs
    assert ", ".join(environment["slurm_job_ids"]) in action["description"]


@pytest.mark.slow
def test_sacct_records_each_rules_threads_memory_and_time_limit(runs, cluster) -> None:
    declared = _declared_jobs(runs["local"])
    expected = {
        f"rule_{job['rule']}"
        + ("_wildcards_" + "_".join(job["wildcards"]) if job["wildcards"] else ""): job
        for job in declared
    }
    name = _run_id(runs["slurm"])
    fields = "JobIDRaw,Comment,State,ReqCPUS,ReqMem,Timelimit"
    rows = _sacct(cluster, "-X", f"--name={name}", f"--format={fields}")
    assert sorted(row[1] for row in rows) == sorted(expected)
    for _, comment, state, cpus, mem, limit in rows:
        job = expected[comment]
        assert state == "COMPLETED", comment
        assert cpus == str(job["threads"]), comment
        assert mem == f"{job['mem_mb']}M", (comment, mem)
        hours, minutes = divmod(int(job["runtime"]), 60)
        assert limit == f"{hours:02d}:{minutes:02d}:00", (comment, limit)
    # Each job step's peak memory (MaxRSS, sampled each second) within its job's limit.
    steps = _sacct(cluster, f"--name={name}", "--format=JobID,MaxRSS", "--units=M")
    peaks = {row[0]: float(row[1].rstrip("M")) for row in steps if row[0].endswith(".0")}
    limits = {row[0]: int(row[4].rstrip("M")) for row in rows}
    assert len(peaks) == len(rows)
    for step, peak in peaks.items():
        assert 0 < peak < limits[step.split(".")[0]], (step, peak)
    print(f"job step peaks, MB: {sorted(peaks.values())}", file=sys.stderr)


# --- trap 2 ---------------------------------------------------------------------------------


def _plugin_verdicts(cluster: slurm_cluster.Cluster, name: str, jobid: str) -> dict[str, list]:
    """What snakemake-executor-plugin-slurm's own status check makes of a job of run ``name``:
    its ``check_active_jobs`` with sacct status, on an executor without Snakemake around it."""
    from snakemake_executor_plugin_slurm import Executor
    from snakemake_interface_executor_plugins.executors.base import SubmittedJobInfo
    from throttler import Throttler

    verdicts: dict[str, list] = {"success": [], "error": [], "active": []}
    executor = object.__new__(Executor)
    executor.workflow = SimpleNamespace(
        executor_settings=SimpleNamespace(
            init_seconds_before_status_checks=1,
            status_attempts=1,
            status_command="sacct",
            keep_successful_logs=True,
            requeue=False,
        )
    )
    executor.run_uuid = name
    executor.logger = logging.getLogger("slurm-plugin")
    executor.status_rate_limiter = Throttler(rate_limit=10, period=1)
    executor.next_seconds_between_status_checks = 1
    executor._status_query_calls = executor._status_query_failures = 0
    executor._status_query_total_seconds = executor._status_query_max_seconds = 0.0
    executor._status_query_min_seconds = None
    executor._status_query_cycle_rows = []
    executor._preemption_warning = False
    executor._failed_nodes = set()
    executor.report_job_success = lambda info: verdicts["success"].append(info.external_jobid)
    executor.report_job_error = lambda info, msg=None, **kw: verdicts["error"].append(
        (info.external_jobid, msg)
    )
    info = SubmittedJobInfo(job=None, external_jobid=jobid, aux={"slurm_logfile": None})

    async def check() -> None:
        async for still in executor.check_active_jobs([info]):
            verdicts["active"].append(still.external_jobid)

    env = os.environ.copy()
    os.environ.update(cluster.env)
    try:
        asyncio.run(check())
    finally:
        os.environ.clear()
        os.environ.update(env)
    return verdicts


def _submit(cluster: slurm_cluster.Cluster, name: str, command: str) -> str:
    out = cluster.run(
        "sbatch", "--parsable", f"--job-name={name}", "--output=/dev/null", f"--wrap={command}"
    )
    return out.strip().split(";")[0]


def _final_state(cluster: slurm_cluster.Cluster, jobid: str) -> str:
    state = ""

    def ended() -> bool:
        nonlocal state
        rows = _sacct(cluster, "-X", "-j", jobid, "--format=State")
        state = rows[0][0] if rows else ""
        return bool(state) and not state.startswith(("PENDING", "RUNNING"))

    assert wait_for(ended, timeout=60, interval=0.3), state
    return state


@pytest.mark.slow
def test_the_plugins_status_check_reports_a_failed_job(cluster) -> None:
    """The harness of the trap-2 reproduction, on a job that fails: the plugin reports it."""
    name = f"arcmax-trap2-{uuid.uuid4()}"
    jobid = _submit(cluster, name, "sleep 2; exit 3")
    assert _final_state(cluster, jobid) == "FAILED"
    # slurmdbd (22.05) may record a job that ends at once under the name "allocation" first;
    # the plugin finds its jobs by name, so wait until the record carries the job's own name.
    assert wait_for(
        lambda: (
            [jobid] == [r[0] for r in _sacct(cluster, "-X", f"--name={name}", "--format=JobIDRaw")]
        ),
        timeout=60,
        interval=0.5,
    )
    verdicts = _plugin_verdicts(cluster, name, jobid)
    if not verdicts["error"]:  # say what the plugin's own query printed
        from snakemake_executor_plugin_slurm.job_status_query import query_job_status_sacct

        query = shlex.split(query_job_status_sacct(name))
        shown = subprocess.run(query, capture_output=True, text=True, env=cluster.env)
        verdicts["query"] = [shlex.join(query), shown.returncode, shown.stdout, shown.stderr]
    assert [j for j, _ in verdicts["error"]] == [jobid] and verdicts["active"] == [], verdicts


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    raises=AssertionError,
    reason="snakemake-executor-plugin-slurm 2.8.0 compares sacct's state with 'CANCELLED' "
    "exactly; sacct says 'CANCELLED by <uid>', so a cancelled job stays active and the run "
    "waits for it forever (workaround: --slurm-status-command squeue)",
)
def test_the_plugin_sees_a_cancelled_job_end(cluster) -> None:
    """Trap 2: a job cancelled with ``scancel`` hangs a run whose status comes from sacct.

    Report for https://github.com/snakemake/snakemake-executor-plugin-slurm/issues (ready to
    file):

        Title: Job cancelled with scancel is never reported as failed with sacct status
        ("CANCELLED by <uid>")

        With `--slurm-status-command sacct` (the default where sacct is installed), a job
        cancelled by `scancel` keeps a run waiting forever.  `sacct -X --parsable2
        --format=JobIdRaw,State` prints the state of such a job as `CANCELLED by 0` (the
        uid of whoever cancelled it), and `check_active_jobs` tests `status in fail_stati`
        with `fail_stati` holding `"CANCELLED"`: the job is neither a success nor a failure
        and is yielded as still active on every status check.
        Seen with plugin 2.8.0, Snakemake 9.27.1, SLURM 22.05.8 (Debian 12) with slurmdbd.
        To reproduce: start a workflow with one long job, `scancel` that job, watch the run
        wait.  With `--slurm-status-command squeue` (squeue prints `CANCELLED`) the job is
        reported failed and retried.  Fix: compare the first word of the state
        (`status.split()[0]`), as Snakemake-Profiles/slurm did in its status script (PR #22).
    """
    name = f"arcmax-trap2-{uuid.uuid4()}"
    jobid = _submit(cluster, name, "sleep 300")
    assert wait_for(
        lambda: cluster.states(name).get(jobid) == "RUNNING", timeout=60, interval=0.3
    ), cluster.states(name)
    cluster.run("scancel", jobid)
    state = _final_state(cluster, jobid)
    if not state.startswith("CANCELLED by"):
        pytest.fail(f"sacct reports {state!r}, not 'CANCELLED by <uid>': not the trap")
    verdicts = _plugin_verdicts(cluster, name, jobid)
    assert [j for j, _ in verdicts["error"]] == [jobid], verdicts  # fails: still "active"
