# Bad config: a grid sheet whose vacuum row gives a drag strength (vacuum has no drag).
grid_sheet: tests/configs/sheets/vacuum_with_n.tsv
