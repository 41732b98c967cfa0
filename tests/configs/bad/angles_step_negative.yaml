# Bad config: step < 0.  Merged onto config/config.yaml; must stop the run.
angles:
  start: 1.8
  stop: 81.0
  step: -0.9
