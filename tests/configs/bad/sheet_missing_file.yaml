# Bad config: A grid sheet that does not exist.  Merged onto config/config.yaml; must stop the run.
grid_sheet: tests/configs/sheets/nope.tsv
