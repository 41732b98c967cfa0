"""arcmax: the launch angle that maximises a projectile's arc length.

The public API is :func:`sweep` (flight quantities over launch angles), :func:`optimum` (the
maximising angle) and :func:`trajectory` (sampled paths for figures).
"""

from importlib.metadata import PackageNotFoundError, version

from arcmax.api import SWEEP_COLUMNS, optimum, sweep
from arcmax.params import MODELS
from arcmax.trajectory import trajectory

try:
    __version__ = version("arcmax")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0+unknown"

__all__ = ["MODELS", "SWEEP_COLUMNS", "__version__", "optimum", "sweep", "trajectory"]
