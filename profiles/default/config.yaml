# Defaults of every run of this workflow: Snakemake reads profiles/default/ next to the
# Snakefile by itself (override with --workflow-profile none).
#
# A job cut off by Ctrl-C, kill or a crash leaves its outputs marked incomplete; rerun those
# jobs on the next plain `snakemake --cores 2` instead of stopping with an
# IncompleteFilesException.  (Outputs are only ever renamed into place when complete, so a
# marked file is either absent or whole, but Snakemake cannot know which.)
rerun-incomplete: true
