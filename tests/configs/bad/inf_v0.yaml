# Bad config: Infinity where a number belongs.  Merged onto config/config.yaml; must stop the run.
grid:
  v0: [.inf]
