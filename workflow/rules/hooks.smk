# The run's hooks: the study folder claimed and the --touch check at the start, the stale
# outputs removed at the end, and the workarounds of two behaviours of Snakemake's scheduler
# (arcmax.snakemake_workarounds: what each does, why, and the versions it was checked on).
from arcmax.snakemake_workarounds import (
    cancel_scheduler_timers,
    sigterm_off_the_main_thread,
)


onstart:
    # Only here is the executor known: `--touch` would bless whatever the folder holds.
    if workflow.touch:
        _refuse_touch_over_other_data()
    _claim_study_folder()
    sigterm_off_the_main_thread(workflow)


onsuccess:
    _remove_stale()
    cancel_scheduler_timers()


onerror:
    cancel_scheduler_timers()
