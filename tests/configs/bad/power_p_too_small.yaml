# Bad config: model power with p = 0.1, below the tested range [0.25, 4].  Merged onto
# config/config.yaml; must stop the run.
grid:
  model: [power]
  p: [0.1]
