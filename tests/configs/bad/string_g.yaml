# Bad config: A string for g.  Merged onto config/config.yaml; must stop the run.
g: one
