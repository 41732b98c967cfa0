# Bad config: A misspelt key.  Merged onto config/config.yaml; must stop the run.
grdi:
  n: [1.0]
