# Bad config: An angle range starting at 0.  Merged onto config/config.yaml; must stop the run.
angles:
  start: 0.0
  stop: 81.0
  step: 0.9
