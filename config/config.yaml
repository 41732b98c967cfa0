# The default study: the paper's (../shared/reference/paper.md).
# Run it with `uv run snakemake --cores 2`; every key is checked against
# workflow/schemas/config.schema.yaml before any job starts.

# Name of the study: outputs go to results/<study>/ (and results/<study>.tar.gz).
# A plain name: letters, digits, '_' and '-'.
study: paper

# Gravitational acceleration g, m/s^2 (> 0).  The paper sets v0 = g = 1.
g: 1.0

# The grid of launch problems: the cross product of the lists below, one sweep job per point.
# A vacuum row ignores n (one job per v0, with n = 0).  Drag is F/m = -n |v|^(p-1) v:
# linear has p = 1, quadratic p = 2, and model `power` takes its exponents from `p`.
# Instead of `grid`, a sheet may list the points one per row:
#   grid_sheet: config/grid.tsv   # TSV with columns model, n, v0, p (see config/grid.tsv)
grid:
  model: [vacuum, linear, quadratic]   # also: power, with the exponents in p
  n: [1.0]                             # drag strength, >= 0 (1/s for linear, 1/m for quadratic)
  v0: [1.0]                            # launch speed, m/s, > 0
  # p: [1.5, 3.0]                      # exponents of model power, > 0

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
  # n and v0 of the grid points drawn in the single-point figures (Figs. 2-7 and 9).
  # By default the first n and the first v0 of the grid.
  # featured: {n: 1.0, v0: 1.0}
