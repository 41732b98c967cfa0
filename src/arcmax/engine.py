"""Dispatch of a validated :class:`~arcmax.params.Medium` to its numerical method.

PROVISIONAL: delegates to the time-domain reference until the fast core lands.
"""

from __future__ import annotations

import numpy as np

from arcmax.params import Medium
from arcmax.reference import reference_sweep

METHODS = {
    "vacuum": ("reference", 1e-10),
    "linear": ("reference", 1e-10),
    "quadratic": ("reference", 1e-10),
    "power": ("reference", 1e-10),
}


def evaluate(medium: Medium, theta: np.ndarray) -> dict[str, np.ndarray]:
    """Return the sweep quantities in physical units for checked angles ``theta``."""
    return reference_sweep(medium.model, theta, n=medium.n, v0=medium.v0, g=medium.g, p=medium.p)
