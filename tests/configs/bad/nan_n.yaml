# Bad config: NaN where a number belongs.  Merged onto config/config.yaml; must stop the run.
grid:
  n: [.nan]
