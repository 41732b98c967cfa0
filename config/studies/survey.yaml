# The survey: all four drag models over a wide grid, to show the scaling law
# theta* = f(beta) with beta = n v0^p / g.  Run it with
#   uv run snakemake --cores 2 --configfile config/studies/survey.yaml
# Its grid replaces the grid of config/config.yaml as a whole (grid keys are never merged);
# any other key not given here would come from config/config.yaml, and would be named in the
# study summary printed before any job runs.  See that file for what every key means.

# Outputs go to results/survey/.
study: survey

# Gravity, m/s^2.
g: 1.0

grid:
  # All four models; power takes its exponents from p.
  model: [vacuum, linear, quadratic, power]
  # A log grid from 0.01 to 100, one value per decade (the same as
  # n: {start: 0.01, stop: 100, num: 5, scale: log}).
  n: [0.01, 0.1, 1.0, 10.0, 100.0]
  # Three launch speeds, m/s.  With p = 3 and n = 100 the largest beta is 100 * 2^3 = 800,
  # well inside the engine's promised range beta <= 1e6.
  v0: [0.5, 1.0, 2.0]
  # Exponents of model power.
  p: [0.5, 1.5, 3.0]

# Launch angles from 0.5 to 90 degrees in steps of 0.5 (180 angles).
angles:
  start: 0.5
  stop: 90.0
  step: 0.5

# Polynomial degrees fitted to each sweep.
fit:
  degrees: [3, 5, 8]

plots:
  # Trajectory figures at the paper's angles.
  trajectory_angles: [30, 48, 66, 84]
  # The single-point figures show n = 1, v0 = 1.
  featured: {n: 1.0, v0: 1.0}
