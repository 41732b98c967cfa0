# Bad config: no fit degree at all.  Merged onto config/config.yaml; must stop the run.
fit:
  degrees: []
