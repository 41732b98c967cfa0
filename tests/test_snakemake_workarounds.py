"""The Snakemake workarounds (arcmax.snakemake_workarounds) against the installed Snakemake.

The first tests fail when a Snakemake no longer has the scheduler internals the workarounds
touch: then check whether each is still needed, and update or remove it (and CHECKED_ON).
"""

from __future__ import annotations

import inspect
import os
import signal
import threading
import time
import types

import snakemake
from snakemake.scheduling.job_scheduler import JobScheduler

from arcmax import snakemake_workarounds as wa


def test_the_scheduler_still_handles_sigterm_under_its_lock() -> None:
    """What sigterm_off_the_main_thread works round: SIGTERM's handler is exit_gracefully,
    which takes the scheduler's non-reentrant lock, held by the main thread between jobs."""
    init = inspect.getsource(JobScheduler.__init__)
    assert "signal.signal(signal.SIGTERM, self.exit_gracefully)" in init, snakemake.__version__
    assert "self._lock = threading.Lock()" in init
    assert "with self._lock" in inspect.getsource(JobScheduler.exit_gracefully)
    assert "must be called from within lock" in inspect.getsource(JobScheduler._finish_jobs)


def test_the_scheduler_still_rechecks_with_a_timer() -> None:
    """What cancel_scheduler_timers works round: the re-check is a (non-daemon) Timer."""
    method = getattr(JobScheduler, wa.TIMER_METHOD)
    assert "threading.Timer(" in inspect.getsource(method), snakemake.__version__


def test_only_the_schedulers_timers_are_cancelled() -> None:
    class Fake:
        def _schedule_reevalutation(self):
            return threading.Timer(60, lambda: None)

    ours = Fake()._schedule_reevalutation()
    other = threading.Timer(60, lambda: None)
    ours.start()
    other.start()
    try:
        assert wa.cancel_scheduler_timers() == 1
        ours.join(5)
        assert not ours.is_alive() and other.is_alive()
    finally:
        other.cancel()


def test_sigterm_runs_the_graceful_exit_off_the_main_thread() -> None:
    called = []
    lock = threading.Lock()

    def exit_gracefully(*args):
        with lock:
            called.append(threading.current_thread().name)

    previous = signal.signal(signal.SIGTERM, exit_gracefully)
    try:
        workflow = types.SimpleNamespace(
            scheduler=types.SimpleNamespace(exit_gracefully=exit_gracefully)
        )
        assert wa.sigterm_off_the_main_thread(workflow)
        with lock:  # the main thread holds the lock, as it does while finishing jobs
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(0.2)  # the handler has run: a thread now waits for the lock
            assert called == []
        deadline = time.monotonic() + 5
        while not called and time.monotonic() < deadline:
            time.sleep(0.01)
        assert called == ["arcmax-sigterm"]
        # Not Snakemake's handler: left as it is.
        assert not wa.sigterm_off_the_main_thread(types.SimpleNamespace(scheduler=None))
    finally:
        signal.signal(signal.SIGTERM, previous)
