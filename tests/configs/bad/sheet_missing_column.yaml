# Bad config: A grid sheet without the v0 column.  Merged onto config/config.yaml; must stop the run.
grid_sheet: tests/configs/sheets/missing_column.tsv
