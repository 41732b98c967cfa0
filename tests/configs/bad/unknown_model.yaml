# Bad config: An unknown model.  Merged onto config/config.yaml; must stop the run.
grid:
  model: [vacuum, plasma]
