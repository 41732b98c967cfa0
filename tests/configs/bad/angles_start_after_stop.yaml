# Bad config: start > stop.  Merged onto config/config.yaml; must stop the run.
angles:
  start: 60.0
  stop: 30.0
  step: 1.0
