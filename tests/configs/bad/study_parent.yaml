# Bad config: A study name with '..'.  Merged onto config/config.yaml; must stop the run.
study: ../x
