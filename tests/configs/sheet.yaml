# A grid given as a sheet (tests/configs/sheets/good.tsv) instead of grid lists.
study: sheet
grid_sheet: tests/configs/sheets/good.tsv
angles:
  start: 10.0
  stop: 80.0
  step: 10.0
fit:
  degrees: [3]
