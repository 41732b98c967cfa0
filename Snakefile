# arcmax: launch angles that maximise a projectile's arc length, as a parameter study.
# Run `uv run snakemake --cores 2` (the paper's study, config/config.yaml), or add
# `--configfile config/studies/survey.yaml`; `uv run snakemake --cores 2 archive` packs the
# results into results/<study>.tar.gz.  The stages are included by workflow/Snakefile.
from snakemake.utils import min_version

min_version("8.20")


# The default study.  A study file given with --configfile is merged onto it by Snakemake,
# except the grid: a study file that gives `grid` or `grid_sheet` replaces the default grid
# as a whole (arcmax.study.replace_grid, in workflow/rules/common.smk).  A YAML syntax error
# in it is reported with file and line (Snakemake's own message names neither).
import sys as _sys

from arcmax.study import yaml_syntax_error as _yaml_syntax_error

if _error := _yaml_syntax_error("config/config.yaml"):
    _sys.exit(f"arcmax: config error: {_error}")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


# Snakemake keeps the default target of the Snakefile that it runs, never one of an included
# file: this file defines `rule all`, and workflow/Snakefile defines it for a module only.
ARCMAX_ENTRY_SNAKEFILE = True


include: "workflow/Snakefile"


rule all:
    default_target: True
    input:
        get_final_targets(),
