# Run a study on a SLURM cluster through snakemake-executor-plugin-slurm:
#
#   uv run --group cluster snakemake --profile profiles/slurm --configfile <study.yaml>
#
# (--group cluster: the executor plugins, installed where missing.)
#
# Start it on the login node (in tmux or screen: it runs until the last job ends).  Snakemake
# submits one SLURM job per job of the DAG with sbatch; each job runs its rule through `srun`
# in the same uv environment, on the shared file system.  profiles/default/ (the workflow
# profile, rerun-incomplete) applies as well.

# The executor plugin: sbatch to submit, sacct (or squeue) to poll, scancel on Ctrl-C.
executor: slurm

# At most this many jobs queued or running at once.  Sweep jobs are the unit of work; the
# study-wide jobs (fits, maxima, figures, archive) follow them.
jobs: 100

# Seconds to wait for an output to appear on the submit host after its job ended: network file
# systems show files written on a compute node late.
latency-wait: 60

# Resubmit a failed job this many times before the run stops with an error (a node failure
# or a preempted job is often transient).  Outputs are renamed into place only when complete,
# so a retry never sees half a file.
retries: 2

# Resources of each job.  Every rule declares `threads`, `mem_mb` and `runtime` (minutes); the
# plugin turns them into `sbatch --cpus-per-task=<threads> --mem <mem_mb> -t <runtime>`.
# These defaults only fill in for a rule that lacks one.  Account and partition: the plugin
# takes the user's default account (sacct/sacctmgr) and the default partition (sinfo); give
# them explicitly if your site needs it, e.g.
#   slurm_account: myproject
#   slurm_partition: short
default-resources:
  mem_mb: 1000
  runtime: 30

# Keep going with independent jobs when one fails, so one bad point does not idle the cluster;
# the run still ends non-zero and names the failed job.
keep-going: true

# SLURM writes each job's own log to .snakemake/slurm_logs/rule_<rule>/<wildcards>/<id>.log;
# keep those of failed jobs (the default) and delete those of successful ones.

# Job states from squeue, not sacct (the plugin's default wherever sacct is installed):
# - without accounting (no slurmdbd) sacct sees no job ever finish and the run hangs
#   silently; the workflow stops such a run at its start (arcmax.study.cluster_check);
# - with accounting, sacct reports a cancelled job as "CANCELLED by <uid>", which the plugin
#   (2.8) does not recognise as failed, and the run waits for that job forever.
# squeue shows a finished job for MinJobAge seconds (300 by default); the plugin polls at
# least every 180 s, and falls back to sacct by itself where MinJobAge is below three first
# status checks.  Use `--slurm-status-command sacct` where MinJobAge is short and accounting
# is kept.
slurm-status-command: squeue

# First status check this many seconds after a submission; the plugin then adds 10 s to the
# interval after every check in which no job ended, up to 180 s.  A job costs 10-20 s here
# however small (sbatch, two Snakemake starts, polling: docs/how-to/slurm.md), so the first
# check comes after about one job's cost.
slurm-init-seconds-before-status-checks: 10

# Print the shell commands and the reason of each job.
printshellcmds: true
