"""Workarounds of two behaviours of Snakemake's job scheduler, in one place.

Both touch the scheduler's internals (``snakemake.scheduling.job_scheduler.JobScheduler``),
so each is applied only where those internals are as described, and
``tests/test_snakemake_workarounds.py`` fails when an installed Snakemake no longer has them:
then check whether the workaround is still needed, and update or remove it.

Checked on Snakemake :data:`CHECKED_ON`.  No upstream report of either behaviour was found
(searched 2026-12); the text to file is in the documentation's page on the workflow's
guarantees.

1. :func:`sigterm_off_the_main_thread`: a SIGTERM could hang the run forever.
2. :func:`cancel_scheduler_timers`: the run's process outlived its last job by up to 1 s.
"""

from __future__ import annotations

import signal
import threading
from typing import Any

#: The Snakemake versions whose scheduler these workarounds were checked against.
CHECKED_ON = ("9.27.1",)

#: The scheduler's method that starts its re-check timers (sic: Snakemake's spelling).
TIMER_METHOD = "_schedule_reevalutation"


def sigterm_off_the_main_thread(workflow: Any) -> bool:
    """Let SIGTERM stop the run gracefully at any moment, not hang it.

    Snakemake's scheduler handles SIGTERM with its ``exit_gracefully``, which takes the
    scheduler's ``threading.Lock``.  A signal handler runs on the main thread, inside whatever
    it was doing, and the main thread holds that (non-reentrant) lock while it post-processes
    finished jobs (``_finish_jobs``): a SIGTERM arriving then waits for itself forever (1 run
    in 6-8 of the interrupt tests, located with py-spy).  Here the same ``exit_gracefully``
    runs on a thread of its own, which takes the lock once the main thread lets go of it.
    Called at ``onstart``, when the scheduler exists and has set its handler.

    Returns
    -------
    bool
        Whether the handler was replaced (False where SIGTERM is not the scheduler's
        ``exit_gracefully``: another Snakemake or executor, left as it is).
    """
    scheduler = getattr(workflow, "scheduler", None)
    graceful = getattr(scheduler, "exit_gracefully", None)
    if graceful is None or signal.getsignal(signal.SIGTERM) != graceful:
        return False

    def on_sigterm(signum: int, frame: Any) -> None:
        threading.Thread(target=graceful, name="arcmax-sigterm", daemon=True).start()

    signal.signal(signal.SIGTERM, on_sigterm)
    return True


def cancel_scheduler_timers() -> int:
    """Let the run end as soon as its last job has: cancel the scheduler's pending re-checks.

    The scheduler re-checks its queue once per ``--max-jobs-per-timespan`` (1 s) with a
    ``threading.Timer`` started by :data:`TIMER_METHOD`; a Timer is not a daemon thread, so
    the process waited up to a second after the run was over for the last one to fire (about
    10% of the paper study's wall time).  By ``onsuccess``/``onerror`` the scheduler has
    finished, and its timers only wake a loop that has ended.  Only the scheduler's own timers
    are cancelled (their function is defined in :data:`TIMER_METHOD`), never another Timer.

    Returns
    -------
    int
        The number of timers cancelled.
    """
    cancelled = 0
    for thread in threading.enumerate():
        function = getattr(thread, "function", None)
        if isinstance(thread, threading.Timer) and TIMER_METHOD in getattr(
            function, "__qualname__", ""
        ):
            thread.cancel()
            cancelled += 1
    return cancelled
