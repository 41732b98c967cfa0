# Bad config: a grid sheet that is a folder.  Merged onto config/config.yaml; must stop the run.
grid_sheet: tests/configs/sheets
