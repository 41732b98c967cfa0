# arcmax: launch angles that maximise a projectile's arc length, as a parameter study.
# Run `uv run snakemake --cores 2` (the paper's study, config/config.yaml), or add
# `--configfile config/studies/survey.yaml`; `uv run snakemake --cores 2 archive` packs the
# results into results/<study>.tar.gz.  The stages are included by workflow/Snakefile.
from snakemake.utils import min_version

min_version("8.20")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/Snakefile"


rule all:
    default_target: True
    input:
        get_final_targets(),
