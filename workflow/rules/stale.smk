# Stale outputs: after every successful run, results/<study>/sweeps, optima and figures hold
# exactly the current grid's files.  Anything else there (a removed model's shards, shards
# re-cut when a model's point count crossed a power of two, the old per-point layout, figures
# of removed media) is deleted and listed in logs/<study>/stale_outputs.log and on stderr.


onstart:
    # A SLURM run whose status command would never see a job end (rules/cluster.smk).
    _check_cluster_status(workflow)
    # Only here is the executor known: `--touch` would bless whatever the folder holds.
    if workflow.touch:
        _refuse_touch_over_other_data()
    _sigterm_off_the_main_thread()


onsuccess:
    _remove_stale()
    _cancel_scheduler_timers()


onerror:
    _cancel_scheduler_timers()


def _sigterm_off_the_main_thread():
    """Let SIGTERM stop the run gracefully at any moment, not hang it.

    Snakemake's scheduler handles SIGTERM with its ``exit_gracefully``, which takes the
    scheduler's lock.  A signal handler runs on the main thread, inside whatever it was
    doing, and the main thread holds that (non-reentrant) lock while it post-processes
    finished jobs: a SIGTERM arriving then waited for itself forever (seen 1 run in 6-8 in
    tests/test_workflow_hardening.py, py-spy: ``exit_gracefully`` under ``_finish_jobs``).
    The same ``exit_gracefully`` now runs on a thread of its own, which takes the lock once
    the main thread lets go of it.  By onstart the scheduler exists and has set its handler.
    """
    import signal
    import threading

    scheduler = getattr(workflow, "scheduler", None)
    graceful = getattr(scheduler, "exit_gracefully", None)
    if graceful is None or signal.getsignal(signal.SIGTERM) != graceful:
        return  # not Snakemake's handler (another version or executor): leave it

    def on_sigterm(signum, frame):
        threading.Thread(target=graceful, name="arcmax-sigterm", daemon=True).start()

    signal.signal(signal.SIGTERM, on_sigterm)


def _cancel_scheduler_timers():
    """Let the run end as soon as its last job has: cancel the scheduler's pending re-checks.

    Snakemake's scheduler re-checks its queue once per --max-jobs-per-timespan (1 s) with a
    threading.Timer, which is not a daemon thread, so the process waited up to a second after
    the run was over for the last one to fire (about 10% of the paper study's wall time).  By
    onsuccess/onerror the scheduler has finished; its timers only wake a loop that has ended.
    Only the scheduler's own timers are cancelled (their function is defined in its
    _schedule_reevalutation), never another Timer of the process.
    """
    import threading

    for thread in threading.enumerate():
        function = getattr(thread, "function", None)
        if isinstance(thread, threading.Timer) and "_schedule_reevalutation" in getattr(
            function, "__qualname__", ""
        ):
            thread.cancel()


def _remove_stale():
    """Delete the files of the study folder that the current grid does not produce."""
    from pathlib import Path

    from arcmax.data.stale import remove_stale_outputs

    removed = remove_stale_outputs(RESULTS, current_outputs())
    log = Path(f"logs/{STUDY.name}/stale_outputs.log")
    log.parent.mkdir(parents=True, exist_ok=True)
    log.write_text("".join(f"removed stale {path}\n" for path in removed))
    if removed:
        print(
            f"arcmax: removed {len(removed)} stale file(s) of results/{STUDY.name} that the "
            f"current grid does not produce (listed in {log})",
            file=sys.stderr,
        )
