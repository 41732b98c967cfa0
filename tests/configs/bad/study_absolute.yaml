# Bad config: An absolute study path.  Merged onto config/config.yaml; must stop the run.
study: /tmp/x
