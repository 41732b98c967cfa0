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


#: glibc's ``mallopt`` parameters (malloc.h) and the values :func:`keep_freed_memory` sets.
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
#: Blocks up to this size come from the heap, not from a fresh ``mmap`` (glibc's maximum).
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
#: Free memory at the top of the heap that is kept rather than returned to the system.
TRIM_THRESHOLD_BYTES = 256 * 1024 * 1024


def keep_freed_memory() -> bool:
    """Let this process reuse the memory it frees instead of returning it to the system.

    A job's numerics and its tables work on temporary arrays of a few MB.  glibc's malloc
    serves blocks above its mmap threshold with a fresh ``mmap`` and returns free memory at
    the top of the heap to the system, so temporaries keep costing page faults and page
    zeroing in the kernel.  With blocks up to :data:`MMAP_THRESHOLD_BYTES` served from the
    heap and up to :data:`TRIM_THRESHOLD_BYTES` of free heap kept, a 402-point, 180-angle
    power-law shard takes 0.69 of the page faults (6,700 against 9,800) at the same peak
    memory.  The engine itself keeps its work arrays between panels
    (:meth:`arcmax.core.panels._Panels.scratch`), so the time gained is small (about 1%).

    Returns ``True`` where it took effect: Linux with glibc, through ``ctypes``.  Elsewhere
    (macOS, Windows, musl) it returns ``False`` and changes nothing.  Under an allocator
    preloaded in place of glibc's (jemalloc, tcmalloc) glibc's settings have no effect.
    """
    import ctypes
    import platform

    if not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc":
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt  # the process's own symbols: glibc's malloc
    except (AttributeError, OSError):
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    ok = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1
    return bool(mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES) == 1 and ok)


def start_job(smk: Any) -> None:
    """Begin a pipeline job described by the ``snakemake`` object ``smk``.

    Sends ``stdout`` and ``stderr`` to the job's log (line-buffered, so a long job's progress
    can be followed), limits the thread pools to ``smk.threads``, makes SIGTERM unwind and
    lets the job reuse the memory it frees (:func:`keep_freed_memory`).
    """
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)
    limit_threads(smk.threads)
    exit_on_sigterm()
    keep_freed_memory()
