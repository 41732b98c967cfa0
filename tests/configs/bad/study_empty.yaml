# Bad config: An empty study name.  Merged onto config/config.yaml; must stop the run.
study: ''
