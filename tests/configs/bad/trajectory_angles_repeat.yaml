# Bad config: a trajectory angle twice.  Merged onto config/config.yaml; must stop the run.
plots:
  trajectory_angles: [30, 30]
