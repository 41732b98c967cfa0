# Bad config: a grid sheet row with more cells than the header.  Merged onto config/config.yaml; must stop the run.
grid_sheet: tests/configs/sheets/extra_cells.tsv
