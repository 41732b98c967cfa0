"""Where a run ran, when the process is a SLURM job of it: the executor, the cluster and the
ids of the run's jobs, for the crate's ``CreateAction`` (:mod:`arcmax.data.crate`)."""

from __future__ import annotations

import os
import subprocess
from collections.abc import Mapping
from typing import Any


def slurm_run(
    environ: Mapping[str, str] | None = None, run: Any = subprocess.run
) -> dict[str, Any] | None:
    """Where the run ran, when this process is a SLURM job of it; None otherwise.

    ``snakemake-executor-plugin-slurm`` names every job of a run by the run's id (this
    job's name, asked of ``squeue``, else ``sacct``, else ``SLURM_JOB_NAME``); the jobs of the
    run so far are asked of ``sacct`` (kept by slurmdbd)
    and, where it keeps no accounting, of ``squeue --states=all`` (which knows a job until
    ``MinJobAge`` seconds after it ended, 300 by default).  This job's own id is always
    among them.

    Returns
    -------
    dict or None
        ``executor`` ("slurm"), ``cluster`` (``SLURM_CLUSTER_NAME``, may be empty),
        ``run_id`` (the job name) and ``job_ids`` (sorted by number).
    """
    env = os.environ if environ is None else environ
    own, name = env.get("SLURM_JOB_ID", "").strip(), env.get("SLURM_JOB_NAME", "").strip()
    if not own:
        return None

    def lines(argv: list[str]) -> set[str]:
        try:
            done = run(argv, capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired):
            return set()
        if done.returncode != 0:
            return set()
        return {line.strip() for line in (done.stdout or "").splitlines() if line.strip()}

    # Inside a job step SLURM_JOB_NAME is the step's name (srun names it after its command,
    # "python"), not the job's: ask for the job's.
    for query in (
        ["squeue", "--noheader", "--states=all", f"--jobs={own}", "--format=%j"],
        [
            "sacct",
            "--noheader",
            "--allocations",
            "--parsable2",
            f"--jobs={own}",
            "--format=JobName",
        ],
    ):
        if len(found := lines(query)) == 1:
            name = found.pop()
            break
    ids = {own}
    queries = (
        ["sacct", "--noheader", "--allocations", "--parsable2", "--format=JobIDRaw"],
        ["squeue", "--noheader", "--states=all", "--format=%i"],
    )
    for query in queries if name else ():
        if found := lines([*query, f"--name={name}"]):
            ids |= found
            break
    return {
        "executor": "slurm",
        "cluster": env.get("SLURM_CLUSTER_NAME", ""),
        "run_id": name,
        "job_ids": sorted(ids, key=lambda i: (len(i), i)),
    }
