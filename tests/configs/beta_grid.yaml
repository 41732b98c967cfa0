# A small study in the drag number with g and v0 not 1, so that each point's n (derived from
# beta and rounded to 12 digits) gives back n v0^p / g only to ~1e-12: the data's beta column
# must be the configured beta all the same (tests/test_workflow.py).
study: betas
g: 9.81
grid:
  model: [linear, power]
  beta: {start: 1e-2, stop: 1e2, num: 9, scale: log}
  v0: [3.0, 7.0, 20.0]
  p: [0.5, 3.0]
angles:
  start: 10.0
  stop: 80.0
  step: 10.0
fit:
  degrees: [3]
