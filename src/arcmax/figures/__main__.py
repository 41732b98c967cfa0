"""``python -m arcmax.figures [folder]``: write the report's caption files from the table."""

import sys

from arcmax.figures import write_captions

for written in write_captions(sys.argv[1] if len(sys.argv) > 1 else "workflow/report/figures"):
    print(written)
