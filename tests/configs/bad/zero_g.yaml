# Bad config: g = 0.  Merged onto config/config.yaml; must stop the run.
g: 0
