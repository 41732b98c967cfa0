# The default study: the paper's (Sarafian, Am. J. Comput. Math. 11, 71-82, 2021; doi:10.4236/ajcm.2021.112007).
# Run it with `uv run snakemake --cores 2`; every key is checked against
# workflow/schemas/config.schema.yaml before any job starts.

# Name of the study: outputs go to results/<study>/ (and results/<study>.tar.gz).
# A plain name: a letter or digit, then letters, digits, '_' and '-', short enough that every
# path the study writes fits the file system (checked before any job runs).
study: paper

# Gravitational acceleration g, m/s^2 (> 0): 9.81 for a study in SI units (n in 1/s or 1/m,
# v0 in m/s; `arcmax drag` gives n for a ball in air).  The paper sets v0 = g = 1, its
# dimensionless units, where n is the drag number beta.  Set it in a config
# file: Snakemake's --config takes only keys of two characters or more ("--config g=9.81"
# stops with "Config entry must start with a valid identifier").
g: 1.0

# The grid of launch problems: the cross product of the axes below.
# Drag is F/m = -n |v|^(p-1) v: linear has p = 1, quadratic p = 2, and model `power` takes its
# exponents from `p`.  A vacuum row ignores n and beta (one point per v0, with n = 0).
#
# Every axis (n, beta, v0, p) is either a list or a range:
#   n: [0.01, 0.1, 1.0]
#   n: {start: 1e-3, stop: 1e3, num: 61, scale: log}   # 61 values, 10 per decade, ends included
#   p: {start: 0.25, stop: 4.0, num: 16}               # scale: linear is the default
# Range keys: start and stop (numbers, start <= stop, both included), num (integer >= 1;
# num = 1 needs stop = start), scale (linear or log; log needs start > 0).  Each value keeps
# 12 significant digits (that spelling is the one in paths); values that are equal at 12
# digits are an error.  Numbers like 1e-3 (no dot, a string to YAML 1.1) are read as numbers.
#
# Give the drag either as n or as the drag number beta = n v0^p / g, which decides the
# optimum: exactly one of the two.  With beta, each point gets n = beta g / v0^p:
#   beta: {start: 1e-3, stop: 1e3, num: 61, scale: log}
# Give an exponent study (several p) in beta: n's unit, m^(1-p) s^(p-2), changes with p, so
# one n is another medium at each p and the map of Fig. 11 degenerates to a few diagonals
# (a grid that crosses p with fixed n warns, unless v0 = 1 makes beta = n / g at every p).
# beta must stay within arcmax.params.BETA_MAX (the engine's promised range).
# At most 1,000,000 points; the study's size is printed before any job runs.
#
# A study file given with --configfile that has `grid` (or `grid_sheet`) replaces this grid
# as a whole: grid keys are never merged, so a study never inherits an axis from here.
# Its other keys (g, angles, fit, plots) are merged onto this file's, and the keys it
# inherits are named in the study summary printed before any job runs.
#
# Instead of `grid`, a sheet may list the points one per row:
#   grid_sheet: config/grid.tsv   # TSV with columns model, n, v0, p (see config/grid.tsv)
grid:
  model: [vacuum, linear, quadratic]   # also: power, with the exponents in p
  n: [1.0]                             # drag strength, >= 0 (1/s for linear, 1/m for quadratic)
  v0: [1.0]                            # launch speed, m/s, > 0
  # beta: [1.0]                        # drag number n v0^p / g >= 0, instead of n
  # p: [1.5, 3.0]                      # exponents of model power, 0.25 to 4

# The swept launch angles in degrees: start, start + step, ..., stop (stop included).
# The paper's grid, 0.01 pi to 0.45 pi in steps of 0.005 pi, is 1.8 to 81 degrees by 0.9.
angles:
  start: 1.8    # degrees, in (0, 90]
  stop: 81.0    # degrees, in (0, 90], start + a whole number of steps
  step: 0.9     # degrees, > 0

# Polynomials fitted to each sweep: arc length (m) against launch angle (rad).
# The paper's cubic is a + b theta + c theta^2 + d theta^3.  Each degree must be below the
# number of swept angles.
fit:
  degrees: [3, 5, 8]

plots:
  # Launch angles of the trajectory figures (Figs. 2-4), degrees: the paper's pi/6 + k pi/10.
  trajectory_angles: [30, 48, 66, 84]
  # The single-point figures (Figs. 2-7 and 9) draw one point per medium (drag model, and
  # each p of model power, at most 3 of them: the first, a middle and the last): the points
  # at this n (or beta) and v0.  By default the first n
  # (or beta) and the first v0 of the grid; with a grid sheet, the first row of each medium.
  # A medium with no point there is left out, with a warning naming the figures it loses.
  # featured: {n: 1.0, v0: 1.0}     # or {beta: 1.0, v0: 1.0}

# Grid points per sweep job, as a target (>= 1; default 800): each model's points are hashed
# into a power of two of shards at or above points / shard_size, so changing one grid value
# reruns only the shards that hold it.  Lower it for more, smaller jobs (e.g. on a cluster).
# shard_size: 800

# Which points' sweeps (one row per angle: most of a study's disk) stay in sweeps/ (>= 0;
# default 1): 1 keeps every point's, k > 1 those of every k-th grid point, 0 none.  The
# optima, fits, maxima, figures and Findings are of every point whatever it is
# (workflow/README.md, "Disk use").
# keep_sweeps: 1
