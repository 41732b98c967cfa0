# Bad config: A fit degree not below the number of swept angles (5).  Merged onto config/config.yaml; must stop the run.
angles:
  start: 10.0
  stop: 50.0
  step: 10.0
fit:
  degrees: [3, 5]
