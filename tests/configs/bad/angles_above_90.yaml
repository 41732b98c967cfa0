# Bad config: An angle range beyond 90 degrees.  Merged onto config/config.yaml; must stop the run.
angles:
  start: 1.8
  stop: 91.8
  step: 0.9
