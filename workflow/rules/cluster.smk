# Runs on a cluster.  The figures and the Findings are light study-wide jobs: they run on the
# submitting host, beside Snakemake, instead of waiting in the queue as cluster jobs (each of
# which costs seconds of scheduling, polling and Snakemake's start; docs/how-to/slurm.md).
# At the start of a SLURM run, arcmax.study.cluster_check stops a run whose status command
# would never see a job finish (onstart, rules/hooks.smk).
from arcmax.study.cluster_check import check_workflow as _check_cluster_status


localrules:
    plot_trajectories,
    plot_arc_lengths,
    plot_summary,
    findings_general,
    findings,
