# The end-to-end test study: the paper's grid point (n = v0 = g = 1) and angle grid, so that
# the paper's numbers can be checked, for all four models (4 sweep jobs).  Keys not given
# come from config/config.yaml.
study: small
g: 1.0
grid:
  model: [vacuum, linear, quadratic, power]
  n: [1.0]
  v0: [1.0]
  p: [1.5]
angles:
  start: 1.8
  stop: 81.0
  step: 0.9
fit:
  degrees: [3, 5, 8]
plots:
  trajectory_angles: [30, 48, 66, 84]
