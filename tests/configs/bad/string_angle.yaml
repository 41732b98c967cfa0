# Bad config: A string for an angle.  Merged onto config/config.yaml; must stop the run.
angles:
  start: small
  stop: 81.0
  step: 0.9
