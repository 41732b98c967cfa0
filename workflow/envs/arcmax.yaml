# Software of every rule for `--software-deployment-method conda` (the default, and tested,
# environment is uv's: `uv sync` installs what uv.lock pins and `uv run snakemake` runs the
# rules in it).  Conda here provides only Python; every package comes from PyPI at exactly the
# version uv.lock pins: requirements.txt beside this file is generated from uv.lock with
#   uv export --frozen --no-dev --no-emit-project --no-hashes --no-header -o workflow/envs/requirements.txt
# and tests/test_cluster_env.py fails when it drifts from uv.lock.  arcmax itself is installed
# from the repository root (its dependencies are all pinned above): the clone this file sits
# in, also when a host project or a snakedeploy'd folder uses the workflow as a module from a
# local path.
#   uv run snakemake --cores 2 --software-deployment-method conda
# Snakemake itself also reads the config with arcmax and numpy (workflow/Snakefile adds the
# clone's src/ to its path when arcmax is not installed; numpy must be beside Snakemake).
# The conda route needs conda-forge and PyPI, and is not tested offline.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python =3.11
  - pip
  - pip:
      - -r requirements.txt
      - -e ../..
