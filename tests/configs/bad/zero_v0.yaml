# Bad config: v0 = 0.  Merged onto config/config.yaml; must stop the run.
grid:
  v0: [0.0]
