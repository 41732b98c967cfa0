"""The study on a real SLURM cluster without accounting (squeue status), and its faults.

The cluster is one node, this machine, brought up from Debian's packages by
``tests/cluster/slurm_up.sh`` for this module and taken down by ``slurm_down.sh`` after it
(``tests/cluster/slurm_cluster.py``; where it cannot run the tests skip, or fail when
``ARCMAX_REQUIRE_SLURM`` or ``CI`` is set).  The study is ``tests/configs/cluster.yaml``: two
sweep shards and every study-wide rule.

- Byte identity: the study through ``profiles/slurm`` (``--slurm-status-command squeue``) and
  through ``profiles/cluster-generic`` with real ``sbatch`` and
  ``profiles/cluster-generic/slurm-status.sh`` gives the same files as a local ``--cores 2``
  run, the archive's members included (its crate apart, which records where it ran).
- Resources: each job as slurmctld recorded it (``scontrol show job``) has its rule's
  threads, ``mem_mb`` and ``runtime``, read from the workflow's dry run; the localrules never
  reach SLURM.
- Faults: a job step killed mid-run (``scancel --signal=KILL <job>.0``) is retried and the
  shards come out the same; a job above its memory limit ends the run non-zero naming the
  rule, its log, SLURM's log and the limit; SIGINT cancels the running and the queued job and
  leaves nothing half-written; a drained node holds the jobs until it is resumed.
- Trap 1: with the plugin's default status command (sacct, which says "Slurm accounting
  storage is disabled" here) the run stops at its start with one line naming
  ``--slurm-status-command squeue``, and submits nothing.

Polling is set to a first status check after 1 s (the plugin then adds 10 s to each interval
in which no job ended).
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from workflow_helpers import (
    REPO,
    assert_same_results,
    local_rules,
    make_project,
    snakemake_command,
    wait_for,
)

sys.path.insert(0, str(Path(__file__).parent / "cluster"))
import slurm_cluster
from test_cluster import _declared_jobs

from arcmax.study import cluster_check

CONFIG = "tests/configs/cluster.yaml"
STUDY = "cluster"
TARGETS = ("all", "archive")
SHARDS = tuple(
    f"results/{STUDY}/{kind}/model={model}/shard-0000.parquet"
    for model in ("vacuum", "linear")
    for kind in ("sweeps", "optima")
)
FAST = ("--slurm-init-seconds-before-status-checks", "1", "--latency-wait", "5")
SLURM = ("--profile", "profiles/slurm", "--slurm-status-command", "squeue", *FAST)
GENERIC_SUBMIT = (
    "sbatch --parsable --job-name=arcmax.{rule} --cpus-per-task={threads} "
    "--mem={resources.mem_mb} --time={resources.runtime} --output=.snakemake/slurm-%j.out"
)
GENERIC = (
    "--profile",
    "profiles/cluster-generic",
    "--cluster-generic-submit-cmd",
    GENERIC_SUBMIT,
    "--cluster-generic-status-cmd",
    "profiles/cluster-generic/slurm-status.sh",
    "--seconds-between-status-checks",
    "1",
    "--latency-wait",
    "5",
)
#: Seconds a whole run may take here (2 cores shared; a run takes 1-2.5 minutes).
RUN_TIMEOUT = 600


@pytest.fixture(scope="module")
def cluster():
    """The cluster of this module, without accounting; down after its last test."""
    state = slurm_cluster.state_folder()
    up = slurm_cluster.start_cluster(state, accounting=False)
    started = slurm_cluster.daemon_pids(state)
    yield up
    lines = slurm_cluster.stop_cluster(up)
    slurm_cluster.remove_state(state)
    assert set(started) == {"munged", "slurmctld", "slurmd"}, started
    for name, pid in started.items():
        assert not Path(f"/proc/{pid}").exists(), f"{name} (pid {pid}) still running"
        assert any(f"stopped {name} (pid {pid}" in line for line in lines), lines


class Run:
    """A Snakemake run in its own copy of the project, its output in ``snakemake.out``."""

    def __init__(self, project: Path, args: tuple[str, ...], env: dict[str, str]) -> None:
        self.project = project
        self.out = project / "snakemake.out"
        self.began = time.monotonic()
        self.proc = subprocess.Popen(
            snakemake_command(*args, configfile=CONFIG),
            cwd=project,
            stdout=open(self.out, "w"),
            stderr=subprocess.STDOUT,
            text=True,
            env=env,
        )
        self.seconds = 0.0

    def wait(self, timeout: float = RUN_TIMEOUT) -> int:
        code = self.proc.wait(timeout=timeout)
        self.seconds = time.monotonic() - self.began
        return code

    @property
    def log(self) -> str:
        return self.out.read_text()

    def run_id(self) -> str | None:
        """The plugin's run id: the SLURM job name of every job of the run."""
        match = re.search(r"SLURM run ID: (\S+)", self.log)
        return match.group(1) if match else None


def _env(cluster: slurm_cluster.Cluster) -> dict[str, str]:
    env = dict(cluster.env)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env["PATH"]])
    return env


def _start(root: Path, name: str, *args: str, env: dict[str, str]) -> Run:
    return Run(make_project(root / name), args, env)


def _kill_first_step(cluster: slurm_cluster.Cluster, run: Run, killed: list[str]) -> None:
    """Kill the job step of the run's vacuum shard once, as soon as it runs."""

    def step_running() -> bool:
        name = run.run_id()
        if not name:
            return False
        for job in cluster.jobs(name):
            if "vacuum" in job.get("Comment", "") and job.get("JobState") == "RUNNING":
                steps = cluster.run("squeue", "-h", "-s", "-j", job["JobId"], "-o", "%i")
                if f"{job['JobId']}.0" in steps.split():
                    cluster.run("scancel", "--signal=KILL", f"{job['JobId']}.0")
                    killed.append(job["JobId"])
                    return True
        return False

    wait_for(step_running, timeout=RUN_TIMEOUT, interval=0.2)


@pytest.fixture(scope="module")
def runs(cluster, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Run]:
    """The study locally, through profiles/slurm and profiles/cluster-generic, and the two
    fault runs that need no exclusive node (a killed step; a job over its memory), at once:
    the plugins mostly wait."""
    root = tmp_path_factory.mktemp("slurm-runs")
    env = _env(cluster)
    runs = {
        "local": _start(root, "local", "--cores", "2", *TARGETS, env=env),
        "slurm": _start(root, "slurm", *SLURM, *TARGETS, env=env),
        "generic": _start(root, "generic", *GENERIC, *TARGETS, env=env),
        "killed": _start(root, "killed", *SLURM, *SHARDS, env=env),
        "memory": _start(
            root,
            "memory",
            *SLURM,
            "--retries",
            "0",
            SHARDS[0],
            "--set-resources",  # last: it takes every word up to the next option
            "sweep_shard:mem_mb=60",
            env=env,
        ),
    }
    killed: list[str] = []
    killer = threading.Thread(target=_kill_first_step, args=(cluster, runs["killed"], killed))
    killer.start()
    for run in runs.values():
        run.wait()
    killer.join(timeout=10)
    runs["killed"].killed = killed
    for name in ("local", "slurm", "generic", "killed"):
        assert runs[name].proc.returncode == 0, f"{name}:\n{runs[name].log[-5000:]}"
    seconds = {name: round(run.seconds, 1) for name, run in runs.items()}
    print(f"slurm runs, seconds: {seconds}", file=sys.stderr)
    return runs


@pytest.mark.slow
def test_slurm_and_cluster_generic_runs_are_byte_identical_to_local(runs) -> None:
    for name in ("slurm", "generic"):
        assert_same_results(runs[name].project, runs["local"].project, STUDY)
    assert "SLURM run ID" in runs["slurm"].log
    assert "sbatch" not in runs["local"].log


@pytest.mark.slow
def test_slurm_records_each_rules_threads_memory_and_time_limit(runs, cluster) -> None:
    run = runs["slurm"]
    declared = _declared_jobs(runs["local"].project)
    expected = {
        f"rule_{job['rule']}"
        + ("_wildcards_" + "_".join(job["wildcards"]) if job["wildcards"] else ""): job
        for job in declared
    }
    jobs = cluster.jobs(run.run_id())
    assert sorted(job["Comment"] for job in jobs) == sorted(expected)  # each job once
    for job in jobs:
        want = expected[job["Comment"]]
        assert job["JobState"] == "COMPLETED", job
        assert job["NumCPUs"] == str(want["threads"]) == job["CPUs/Task"], job
        assert job["MinMemoryNode"] == f"{want['mem_mb']}M", job
        hours, minutes = divmod(int(want["runtime"]), 60)
        assert job["TimeLimit"] == f"{hours:02d}:{minutes:02d}:00", job
        assert job["WorkDir"] == str(run.project)
    # The study-wide figures and Findings ran beside Snakemake, never in the queue.
    local = local_rules()
    assert local == {
        "plot_trajectories",
        "plot_arc_lengths",
        "plot_summary",
        "findings_general",
        "findings",
        "remove_stale_outputs",
        "keep_sweeps",
    }
    assert not {j["Comment"].split("_wildcards_")[0][5:] for j in jobs} & local
    # keep_sweeps runs only in a study that thins its sweeps, the cleanup only over stale files
    for rule in local - {"keep_sweeps", "remove_stale_outputs"}:
        assert f"localrule {rule}:" in run.log


@pytest.mark.slow
def test_a_killed_job_step_is_retried_and_gives_the_same_bytes(runs, cluster) -> None:
    run = runs["killed"]
    assert len(run.killed) == 1, "the step was never seen running"
    (killed,) = run.killed
    assert f"SLURM-job '{killed}' failed" in run.log
    states = cluster.states(run.run_id())
    assert states[killed] == "FAILED", states
    assert sorted(states.values()) == ["COMPLETED", "COMPLETED", "FAILED"], states
    for path in SHARDS:
        assert (run.project / path).read_bytes() == (runs["local"].project / path).read_bytes()


@pytest.mark.slow
def test_a_job_over_its_memory_limit_ends_the_run_naming_rule_log_and_limit(runs) -> None:
    run = runs["memory"]
    assert run.proc.returncode != 0
    log = run.log
    assert "Error in rule sweep_shard:" in log
    assert "logs/cluster/sweep_shard/model=vacuum/shard-0000.log" in log
    # The step is killed by slurmstepd; the job then fails (squeue: FAILED).
    assert re.search(r"SLURM status is: '(FAILED|OUT_OF_MEMORY)'", log), log[-3000:]
    assert "mem_mb=60" in log  # the job's limit, as submitted
    # SLURM's log of the job, named in the error, says which limit and by how much (bytes).
    slurm_log = re.search(r"(\S+/slurm_logs/rule_sweep_shard/\S+\.log)", log).group(1)
    assert re.search(r"exceeded memory limit \(\d+ > 62914560\)", Path(slurm_log).read_text())
    for path in SHARDS[:2]:
        assert not (run.project / path).exists(), path
    assert list((run.project / "results").rglob(".*")) == []


@pytest.mark.slow
def test_sigint_cancels_running_and_queued_jobs_and_leaves_nothing_half_written(
    runs, cluster, tmp_path: Path
) -> None:
    # Two CPUs a shard job: one runs, the other waits for the node's two CPUs.
    args = (*SLURM, *SHARDS, "--set-threads", "sweep_shard=2")
    run = _start(tmp_path, "sigint", *args, env=_env(cluster))

    def one_running_one_queued() -> bool:
        name = run.run_id()
        states = sorted(cluster.states(name).values()) if name else []
        return states == ["PENDING", "RUNNING"]

    assert wait_for(one_running_one_queued, timeout=120, interval=0.2), run.log[-3000:]
    # Held, the queued job stays queued until the run is stopped, however slowly a loaded
    # machine lets Snakemake handle the signal.
    queued = [j for j, s in cluster.states(run.run_id()).items() if s == "PENDING"]
    cluster.run("scontrol", "hold", *queued)
    run.proc.send_signal(signal.SIGINT)
    code = run.wait(timeout=120)
    assert code != 0
    name = run.run_id()
    assert wait_for(
        lambda: set(cluster.states(name).values()) <= {"CANCELLED", "COMPLETED"}, timeout=60
    ), cluster.states(name)
    assert "CANCELLED" in cluster.states(name).values()
    assert "scancel" in run.log or "Cancelling" in run.log or "cancel" in run.log.lower()
    for path in SHARDS:
        target = run.project / path
        if target.exists():  # whole, or not there at all
            assert target.read_bytes() == (runs["local"].project / path).read_bytes(), path
    assert list((run.project / "results").rglob(".*")) == []


@pytest.mark.slow
def test_a_drained_node_holds_the_jobs_until_resumed(runs, cluster, tmp_path: Path) -> None:
    node = cluster.node
    cluster.run("scontrol", "update", f"nodename={node}", "state=drain", "reason=arcmax-test")
    try:
        run = _start(tmp_path, "drain", *SLURM, *SHARDS, env=_env(cluster))

        def both_pending() -> bool:
            name = run.run_id()
            return bool(name) and sorted(cluster.states(name).values()) == ["PENDING"] * 2

        assert wait_for(both_pending, timeout=120, interval=0.2), run.log[-3000:]
        time.sleep(3)
        assert sorted(cluster.states(run.run_id()).values()) == ["PENDING"] * 2
        assert cluster.node_state() == "drained"
    finally:
        cluster.run("scontrol", "update", f"nodename={node}", "state=resume")
    assert run.wait() == 0, run.log[-3000:]
    for path in SHARDS:
        assert (run.project / path).read_bytes() == (runs["local"].project / path).read_bytes()


@pytest.mark.slow
def test_a_run_with_sacct_status_and_no_accounting_stops_at_once(cluster, tmp_path) -> None:
    project = make_project(tmp_path / "trap1")
    began = time.monotonic()
    done = subprocess.run(
        snakemake_command(
            "--profile",
            "profiles/slurm",
            "--slurm-status-command",
            "sacct",
            *TARGETS,
            configfile=CONFIG,
        ),
        cwd=project,
        capture_output=True,
        text=True,
        env=_env(cluster),
        timeout=120,
    )
    assert done.returncode == 1, done.stderr[-3000:]
    lines = [line for line in done.stderr.splitlines() if "arcmax: cluster error" in line]
    assert len(lines) == 1, done.stderr[-3000:]
    assert "--slurm-status-command squeue" in lines[0]
    assert "accounting storage is disabled" in lines[0]
    assert "hang" in lines[0]
    assert "has been submitted" not in done.stderr
    assert not [j for j in cluster.jobs() if j.get("WorkDir") == str(project)]
    assert time.monotonic() - began < 60


# --- the trap-1 check without a cluster ------------------------------------------------------


class _Sacct:
    """A stand-in for subprocess.run answering sacct and scontrol as a cluster would."""

    def __init__(self, sacct: tuple[int, str, str], min_job_age: int | None = 300) -> None:
        self.sacct, self.age, self.calls = sacct, min_job_age, []

    def __call__(self, argv, **kwargs):
        self.calls.append(argv[0])
        if argv[0] == "sacct":
            code, out, err = self.sacct
            return subprocess.CompletedProcess(argv, code, out, err)
        text = f"MinJobAge               = {self.age} sec\n" if self.age is not None else ""
        return subprocess.CompletedProcess(argv, 0, text, "")


DISABLED = (1, "", "Slurm accounting storage is disabled\n")
WORKING = (0, "", "")


def test_trap1_check_names_the_fix_only_where_sacct_would_be_used_without_accounting() -> None:
    problem = cluster_check.slurm_status_problem
    message = problem("slurm", None, run=_Sacct(DISABLED))
    assert message and "--slurm-status-command squeue" in message and "hang" in message
    assert problem("slurm", "sacct", run=_Sacct(DISABLED)) == message
    # squeue with a MinJobAge the plugin accepts (>= 3 x first check): no problem, no sacct.
    stand_in = _Sacct(DISABLED, min_job_age=300)
    assert problem("slurm", "squeue", init_seconds=40, run=stand_in) is None
    assert stand_in.calls == ["scontrol"]
    # squeue asked for, but MinJobAge below 3 x 40 s: the plugin polls with sacct anyway.
    low = problem("slurm", "squeue", init_seconds=40, run=_Sacct(DISABLED, min_job_age=100))
    assert low and "MinJobAge (100 s)" in low and "--slurm-init-seconds" in low
    # With accounting, or on another executor, nothing to say.
    assert problem("slurm", None, run=_Sacct(WORKING)) is None
    assert problem("local", None, run=_Sacct(DISABLED)) is None
    assert problem("cluster-generic", "sacct", run=_Sacct(DISABLED)) is None


def test_trap1_check_passes_where_sacct_is_missing() -> None:
    def missing(argv, **kwargs):
        raise FileNotFoundError(argv[0])

    assert cluster_check.slurm_status_problem("slurm", None, run=missing) is None


def test_the_slurm_profile_polls_with_squeue_within_min_job_age() -> None:
    import yaml

    profile = yaml.safe_load((REPO / "profiles" / "slurm" / "config.yaml").read_text())
    assert profile["executor"] == "slurm"
    assert profile["slurm-status-command"] == "squeue"  # traps 1 and 2 (docs/how-to/slurm.md)
    first = profile["slurm-init-seconds-before-status-checks"]
    assert 1 <= first <= 300 // cluster_check.SQUEUE_MIN_AGE_FACTOR  # squeue stays usable
