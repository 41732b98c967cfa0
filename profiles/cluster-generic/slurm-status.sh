#!/bin/sh
# Status command of profiles/cluster-generic on SLURM: given a job id, print running, success
# or failed, as snakemake-executor-plugin-cluster-generic expects.
#
#   --cluster-generic-status-cmd profiles/cluster-generic/slurm-status.sh
#
# squeue knows a job until MinJobAge seconds after it ended; sacct (where the cluster keeps
# accounting) after that.  A job neither knows is reported failed, with the reason on stderr,
# so that the run never waits for a job that is gone.
id=${1%%;*}
state=$(squeue --noheader --states=all --jobs="$id" --format=%T 2>/dev/null | head -n 1)
if [ -z "$state" ]; then
    state=$(sacct --noheader --allocations --parsable2 --jobs="$id" --format=State 2>/dev/null \
        | head -n 1 | cut -d' ' -f1)
fi
case "$state" in
COMPLETED) echo success ;;
PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED | REQUEUE_HOLD | \
    REQUEUE_FED | RESIZING | SIGNALING | STAGE_OUT | STOPPED | PREEMPTED) echo running ;;
"")
    echo "slurm-status.sh: job $id is unknown to squeue and sacct" >&2
    echo failed
    ;;
*) echo failed ;;
esac
