# Bad config: An empty grid.  Merged onto config/config.yaml; must stop the run.
grid:
  model: []
