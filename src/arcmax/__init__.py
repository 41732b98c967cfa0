"""arcmax: the launch angle that maximises a projectile's arc length.

The public API is :func:`sweep` (flight quantities over launch angles, a table) and
:func:`sweep_arrays` (the same columns as NumPy arrays), :func:`optimum` (the maximising
angle) and :func:`optima` (the same for many points at once), :func:`trajectory` (sampled
paths for figures), :func:`weak_drag` (the optimum's expansion in a weak drag) and
:func:`approx_theta_max` (a fitted formula for the optimum),
:func:`quadratic_drag_strength` (the drag strength ``n`` of a ball in air) with
:data:`PROJECTILES` (example balls and their sources), with :data:`MODELS` (the drag
models' names), :data:`SWEEP_COLUMNS` (a sweep's columns) and :class:`UnitsWarning` (a
launch speed given without ``g``).  They are imported on first
use, so that ``import arcmax.core`` or ``arcmax.io`` stays light for pipeline jobs; so is
``__version__``, read from the installed package's metadata (``importlib.metadata`` alone
costs a pipeline job ~0.06 s to import).
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

_LAZY = {
    "sweep": "arcmax.api",
    "sweep_arrays": "arcmax.api",
    "optimum": "arcmax.api",
    "optima": "arcmax.api",
    "SWEEP_COLUMNS": "arcmax.api",
    "UnitsWarning": "arcmax.api_input",
    "quadratic_drag_strength": "arcmax.projectiles",
    "PROJECTILES": "arcmax.projectiles",
    "trajectory": "arcmax.flight_paths",
    "MODELS": "arcmax.params",
    "weak_drag": "arcmax.science.weak_drag",
    "approx_theta_max": "arcmax.science.approx",
}

if TYPE_CHECKING:  # pragma: no cover
    from arcmax.api import SWEEP_COLUMNS, optima, optimum, sweep, sweep_arrays
    from arcmax.api_input import UnitsWarning
    from arcmax.flight_paths import trajectory
    from arcmax.params import MODELS
    from arcmax.projectiles import PROJECTILES, quadratic_drag_strength
    from arcmax.science.approx import approx_theta_max
    from arcmax.science.weak_drag import weak_drag

__all__ = [
    "MODELS",
    "PROJECTILES",
    "SWEEP_COLUMNS",
    "UnitsWarning",
    "__version__",
    "approx_theta_max",
    "optima",
    "optimum",
    "quadratic_drag_strength",
    "sweep",
    "sweep_arrays",
    "trajectory",
    "weak_drag",
]


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("arcmax")
    except PackageNotFoundError:  # pragma: no cover - running from a source tree
        return "0.0.0+unknown"


def __getattr__(name: str) -> Any:
    if name == "__version__":
        value = globals()["__version__"] = _version()
        return value
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'arcmax' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
