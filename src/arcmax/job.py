"""The start of every pipeline job: its log, its thread budget and a clean SIGTERM.

Each script in ``workflow/scripts/`` begins with :func:`start_job`, before it imports NumPy
or anything that does.  This module imports only the standard library.
"""

from __future__ import annotations

import os
import signal
import sys
from typing import Any

#: The thread pools a job's numerical libraries size from the environment (OpenBLAS, MKL,
#: OpenMP, NumExpr, Apple Accelerate), read once at import.
THREAD_VARIABLES = (
    "OMP_NUM_THREADS",
    "OPENBLAS_NUM_THREADS",
    "MKL_NUM_THREADS",
    "NUMEXPR_NUM_THREADS",
    "VECLIB_MAXIMUM_THREADS",
)


def exit_on_sigterm() -> None:
    """Turn SIGTERM into ``SystemExit(143)`` so that ``finally`` blocks remove temporary files.

    Python's default SIGTERM action ends the process without unwinding; :func:`start_job`
    calls this so that an interrupted job cleans up after itself
    (:func:`arcmax.io.atomic_output`).
    """

    def _raise(signum: int, _frame: object) -> None:
        sys.exit(128 + signum)

    signal.signal(signal.SIGTERM, _raise)


def limit_threads(threads: int) -> None:
    """Size the numerical thread pools of this process to the job's ``threads``.

    Snakemake sets these variables for ``shell:`` jobs but not for ``script:`` jobs, whose
    NumPy would otherwise start one BLAS thread per core in every job, and two jobs on two
    cores would contend for them.  Must run before NumPy is imported.
    """
    if "numpy" in sys.modules:
        raise RuntimeError("limit_threads must run before numpy is imported")
    for name in THREAD_VARIABLES:
        os.environ[name] = str(max(1, int(threads)))


def start_job(smk: Any) -> None:
    """Begin a pipeline job described by the ``snakemake`` object ``smk``.

    Sends ``stdout`` and ``stderr`` to the job's log (line-buffered, so a long job's progress
    can be followed), limits the thread pools to ``smk.threads`` and makes SIGTERM unwind.
    """
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)
    limit_threads(smk.threads)
    exit_on_sigterm()
