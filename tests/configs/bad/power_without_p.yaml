# Bad config: Model power without p.  Merged onto config/config.yaml; must stop the run.
grid:
  model: [power]
