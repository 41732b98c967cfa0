# Bad config: a grid sheet with a negative drag strength; the message shows the number.
grid_sheet: tests/configs/sheets/negative_n.tsv
