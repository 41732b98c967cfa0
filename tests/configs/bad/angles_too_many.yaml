# Bad config: a step so small the grid would hold 8e10 angles.  Merged onto config/config.yaml;
# must stop the run at once.
angles:
  start: 1.0
  stop: 81.0
  step: 1.0e-9
