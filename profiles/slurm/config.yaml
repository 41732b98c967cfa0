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
# First status check after this many seconds, then as the plugin adapts (at least every 3 min).
slurm-init-seconds-before-status-checks: 20

# Print the shell commands and the reason of each job.
printshellcmds: true
