"""Old home of :mod:`arcmax.data.archive`: this name is that module.

Kept only while ``arcmax.cli`` and ``workflow/scripts/build_archive.py`` import it from here.
"""

import sys

from arcmax.data import archive

sys.modules[__name__] = archive
