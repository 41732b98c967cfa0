# Bad config: stop not start plus whole steps.  Merged onto config/config.yaml; must stop the run.
angles:
  start: 1.0
  stop: 10.0
  step: 4.0
