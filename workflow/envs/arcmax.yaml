# Software of every rule, for `--software-deployment-method conda` only.  The default (and
# tested) environment is uv's: `uv sync` installs exactly what uv.lock pins, and
# `uv run snakemake` runs the rules in it.  This file mirrors pyproject.toml's dependencies
# and installs arcmax itself from the repository root with pip.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python >=3.11
  - pip
  - pip:
      - -e ../..
