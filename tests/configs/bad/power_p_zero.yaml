# Bad config: Model power with p = 0.  Merged onto config/config.yaml; must stop the run.
grid:
  model: [power]
  p: [0.0]
