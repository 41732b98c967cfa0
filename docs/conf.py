"""Sphinx configuration of the arcmax documentation.

Build it with ``uv run --group docs sphinx-build -W -n -b html docs docs/_build/html``:
offline, every warning an error, every cross-reference resolved.  The reference pages are
generated from the code's own tables by ``docs/_ext/arcmax_reference.py``; the worked examples
in ``docs/examples/`` run at every build (sphinx-gallery).
"""

from __future__ import annotations

import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS / "_ext"))

import arcmax  # noqa: E402

project = "arcmax"
author = "The arcmax developers"
copyright = "2026, The arcmax developers (code MIT, data CC-BY-4.0)"
release = arcmax.__version__
version = ".".join(release.split(".")[:2])

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
    "arcmax_reference",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store", "examples/README.rst"]
myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 3

# The API: numpydoc renders the docstrings; signatures without type hints (they name
# NumPy's and pandas' types, which an offline build has no inventory for).
autodoc_typehints = "none"
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
# Names the docstrings use that no page documents (private helpers, external libraries).
nitpick_ignore_regex = [
    (r"py:.*", r"(numpy|np|pandas|pd|pyarrow|scipy)\..*"),
    (r"py:.*", r"arcmax\.(core|engine|params|study|data|plots|science|io|job|fit)(\..*)?"),
    (r"py:data", r"SWEEP_COLUMNS|MODELS|MAX_RHS_EVALUATIONS"),
    (r"py:func", r"engine_coefficients"),
]

sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "write_computation_times": False,
    "show_signature": False,
    "remove_config_comments": True,
    "within_subsection_order": "sphinx_gallery.sorting.FileNameSortKey",
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
}

html_theme = "furo"
html_title = f"arcmax {release}"
html_static_path = ["_static"]
html_show_sourcelink = False
html_theme_options = {"navigation_with_keys": True}
