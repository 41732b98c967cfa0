# The run's hooks.  At the start: the cluster's status command checked, --touch refused over
# another study's data, the study folder claimed.  At the end: the stale outputs removed and
# where the results are printed.  Throughout: the workarounds of two behaviours of Snakemake's
# scheduler (arcmax.snakemake_workarounds: what each does, why, and the versions it was
# checked on).
from arcmax.snakemake_workarounds import (
    cancel_scheduler_timers,
    sigterm_off_the_main_thread,
)


def arcmax_onstart(log=None):
    # A SLURM run whose status command would never see a job end (rules/cluster.smk).
    _check_cluster_status(workflow)
    # Only here is the executor known: `--touch` would bless whatever the folder holds.
    if workflow.touch:
        _refuse_touch_over_other_data()
    _claim_study_folder()
    sigterm_off_the_main_thread(workflow)


def arcmax_onsuccess(log=None):
    _remove_stale()
    cancel_scheduler_timers()
    print_where_results()


def arcmax_onerror(log=None):
    cancel_scheduler_timers()


onstart:
    arcmax_onstart()


onsuccess:
    arcmax_onsuccess()


onerror:
    arcmax_onerror()


def _attach_handlers_to_the_host():
    """Used as a module, run these handlers with the host's run.

    Snakemake keeps the onstart/onsuccess/onerror of the main Snakefile only, so a module's
    are dropped, and its stale shards would stay.  Each is chained before the host's handler as
    registered so far; a host that defines its own handler after the `module` statement
    replaces it.
    """
    for name, ours in (
        ("_onstart", arcmax_onstart),
        ("_onsuccess", arcmax_onsuccess),
        ("_onerror", arcmax_onerror),
    ):
        theirs = getattr(workflow, name, None)
        if theirs is None:  # another Snakemake: nothing to attach to
            return

        def both(log, ours=ours, theirs=theirs):
            ours(log)
            theirs(log)

        setattr(workflow, name, both)


if not workflow.modifier.is_main_snakefile():
    _attach_handlers_to_the_host()
