# Bad config: a grid sheet whose header names n twice (pandas renamed the second n.1).  Merged onto config/config.yaml; must stop the run.
grid_sheet: tests/configs/sheets/column_twice.tsv
