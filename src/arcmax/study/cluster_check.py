"""A check at the start of a run on SLURM: can the executor plugin see its jobs finish?

``snakemake-executor-plugin-slurm`` (2.8) learns that a job has ended from ``sacct`` whenever
``sacct`` is installed, which it always is with SLURM's client tools.  On a cluster without
accounting (``AccountingStorageType=accounting_storage/none``, no slurmdbd) ``sacct`` answers
every query with "Slurm accounting storage is disabled" and exit status 1, which the plugin
logs only at debug level: every submitted job stays "active" forever and the run hangs with
no message.  ``squeue --states=all`` does see finished jobs, for ``MinJobAge`` seconds after
they end (300 by default).  The plugin also switches from squeue back to sacct by itself when
``MinJobAge`` is below three times its first status check.

:func:`slurm_status_problem` finds that case before any job is submitted and says what to do;
the workflow calls :func:`check_workflow` when its run starts (``onstart``), where the
executor and its settings are known.
"""

from __future__ import annotations

import re
import subprocess
import sys
from collections.abc import Callable
from typing import Any

#: What ``sacct`` prints where the cluster keeps no accounting (SLURM 20.11 to 24.11).
ACCOUNTING_DISABLED = "accounting storage is disabled"
#: The plugin's first status check, seconds, when the run does not set it (its default).
PLUGIN_INIT_SECONDS = 40
#: The plugin uses squeue only when MinJobAge is at least this many first status checks.
SQUEUE_MIN_AGE_FACTOR = 3

Runner = Callable[..., subprocess.CompletedProcess]


def _output(run: Runner, argv: list[str]) -> str | None:
    """Standard output and error of ``argv``, or None where it cannot run."""
    try:
        done = run(argv, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return (done.stdout or "") + (done.stderr or "")


def min_job_age(run: Runner = subprocess.run) -> int | None:
    """The cluster's ``MinJobAge`` (seconds) from ``scontrol show config``, None if unknown."""
    text = _output(run, ["scontrol", "show", "config"]) or ""
    match = re.search(r"^\s*MinJobAge\s*=\s*(\d+)", text, re.M)
    return int(match.group(1)) if match else None


def slurm_status_problem(
    executor: str | None,
    status_command: str | None,
    init_seconds: int | None = None,
    run: Runner = subprocess.run,
) -> str | None:
    """One line saying why a SLURM run would hang and how to avoid it, or None.

    Parameters
    ----------
    executor : str or None
        The run's executor plugin (``slurm`` is checked; any other passes).
    status_command : str or None
        The plugin's ``status_command`` setting: ``sacct``, ``squeue`` or None (its default,
        sacct where installed).
    init_seconds : int, optional
        The plugin's ``init_seconds_before_status_checks``.
    run : callable
        ``subprocess.run`` or a stand-in with its signature (for the tests).

    Returns
    -------
    str or None
        The message; None when the status command will see the jobs, or when ``sacct``
        cannot be run at all (the plugin then uses squeue by itself).
    """
    if executor != "slurm":
        return None
    effective = status_command or "sacct"
    if effective == "squeue":
        age = min_job_age(run)
        init = init_seconds or PLUGIN_INIT_SECONDS
        if age is not None and age >= SQUEUE_MIN_AGE_FACTOR * init:
            return None
        effective = "sacct"  # the plugin's own fallback
        why_sacct = (
            f"the plugin polls with sacct although squeue was asked for, because MinJobAge "
            f"({age if age is not None else 'unknown'} s) is below {SQUEUE_MIN_AGE_FACTOR} x "
            f"its first status check ({init} s)"
        )
    else:
        why_sacct = "the slurm executor plugin polls job states with sacct"
    probe = _output(run, ["sacct", "--noheader", "-X", "--format=JobIDRaw", "--starttime=now"])
    if probe is None or ACCOUNTING_DISABLED not in probe.lower():
        return None
    fix = "add --slurm-status-command squeue (or `slurm-status-command: squeue` in the profile)"
    if status_command == "squeue":
        fix = (
            "lower --slurm-init-seconds-before-status-checks below MinJobAge / "
            f"{SQUEUE_MIN_AGE_FACTOR}, or ask the admins for a longer MinJobAge"
        )
    return (
        "arcmax: cluster error: this SLURM cluster keeps no accounting (sacct: 'Slurm "
        f"accounting storage is disabled') and {why_sacct}, so it would never see a job "
        f"finish and the run would hang without a message; {fix}"
    )


def check_workflow(workflow: Any) -> None:
    """Stop the run (exit status 1, the message on stderr) where :func:`slurm_status_problem`
    finds one, from the executor and settings of Snakemake's ``workflow`` object."""
    plugin = getattr(workflow, "executor_plugin", None)
    settings = getattr(workflow, "executor_settings", None)
    problem = slurm_status_problem(
        getattr(plugin, "name", None),
        getattr(settings, "status_command", None),
        getattr(settings, "init_seconds_before_status_checks", None),
    )
    if problem:
        print(problem, file=sys.stderr)
        sys.exit(1)
