# Bad config: n < 0.  Merged onto config/config.yaml; must stop the run.
grid:
  n: [-1.0]
