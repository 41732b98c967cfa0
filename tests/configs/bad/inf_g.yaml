# Bad config: Infinite g.  Merged onto config/config.yaml; must stop the run.
g: .inf
