# Bad config: A grid sheet with a duplicated row.  Merged onto config/config.yaml; must stop the run.
grid_sheet: tests/configs/sheets/duplicate_row.tsv
