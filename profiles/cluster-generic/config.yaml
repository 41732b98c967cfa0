# Run a study on any batch scheduler through snakemake-executor-plugin-cluster-generic:
# Snakemake writes a job script per job and submits it with `cluster-generic-submit-cmd`,
# followed by the script's path.  The command is a template: {rule}, {threads},
# {resources.mem_mb} and {resources.runtime} (minutes) come from each rule.
#
#   uv run --group cluster snakemake --profile profiles/cluster-generic --configfile <study.yaml>
#
# (--group cluster: the executor plugins, installed where missing.)
#
# The submit command below is for PBS/Torque (qsub); for another scheduler replace it, e.g.
# LSF:   bsub -n {threads} -M {resources.mem_mb} -W {resources.runtime} -J arcmax.{rule}
#        -o logs/cluster/%J.out
# SLURM: sbatch --parsable --job-name=arcmax.{rule} --cpus-per-task={threads}
#        --mem={resources.mem_mb} --time={resources.runtime} --output=.snakemake/slurm-%j.out
#        with --cluster-generic-status-cmd profiles/cluster-generic/slurm-status.sh
#        (tests/test_slurm.py runs the study so on a real SLURM; docs/how-to/slurm.md)
# Snakemake learns that a job ended from marker files the job script writes on the shared
# file system; a `cluster-generic-status-cmd` (given the job id, prints running, success or
# failed) is more robust against jobs killed by the scheduler: add one if your site has it.
executor: cluster-generic
cluster-generic-submit-cmd: >-
  qsub -N arcmax.{rule} -l nodes=1:ppn={threads},mem={resources.mem_mb}mb,walltime=00:{resources.runtime}:00
  -j oe -o logs/cluster/

# At most this many jobs queued or running at once.
jobs: 100
# Seconds to wait for an output to appear after its job ended (network file systems).
latency-wait: 60
# Resubmit a failed job this many times before the run stops with an error.
retries: 2
# Keep going with independent jobs when one fails; the run still ends non-zero.
keep-going: true
# Only for rules lacking one: every rule declares threads, mem_mb and runtime.
default-resources:
  mem_mb: 1000
  runtime: 30
printshellcmds: true
