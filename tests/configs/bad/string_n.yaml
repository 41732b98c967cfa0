# Bad config: A string where a number belongs.  Merged onto config/config.yaml; must stop the run.
grid:
  n: [fast]
