"""The engine's reference values and curves that the summary figures draw for context.

The vacuum optima (:data:`THETA_VACUUM_DEG`, :data:`THETA_RANGE_VACUUM_DEG`) and
:func:`reference_theta_max`, theta*(beta) over 1e-3 to 1e3 computed by the engine
(:func:`arcmax.api.optima`) and cached for the process, as Figs. 10 and 12 draw the same
curves.  The only module of :mod:`arcmax.plots` that runs the engine.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from arcmax.models import FREE_EXPONENT_MODELS

#: The vacuum optimum, degrees: the root of dL/dtheta = 0 for L = sin + cos^2 artanh sin
#: (the paper's 56.4658; arcmax.optimum("vacuum") gives 56.46580...).
THETA_VACUUM_DEG = 56.465797
#: The vacuum range optimum, degrees.
THETA_RANGE_VACUUM_DEG = 45.0

#: Betas of the engine's reference curves in Figs. 10 and 12: 1e-3 to 1e3, 12 a decade.  Each
#: is one optimum of the engine (about 5 ms of CPU), so a curve costs about 0.4 s; straight
#: segments between them stay within 0.07 degrees of the curve for p >= 1 (linear drag, where
#: theta* climbs fastest; 0.02 at p = 1.5), 0.5 at p = 0.5 and 2.5 at p = 0.25, at the corner
#: where theta* reaches 90 degrees (measured against 32 a decade).
_REFERENCE_BETAS = 10.0 ** np.linspace(-3.0, 3.0, 73)
#: A (model, p) with fewer betas than this in a study gets the engine's reference curves.
REFERENCE_BELOW = 5


def reference_theta_max(
    model: str, p: float, betas: Any = _REFERENCE_BETAS, objective: str = "arc_length"
) -> pd.DataFrame:
    """The engine's theta*(beta) for one model at unit ``v0`` and ``g`` (``n = beta``).

    ``objective`` is ``"arc_length"`` or ``"range"`` (:func:`arcmax.api.optima`).  Returns a
    table with ``beta`` and ``theta_max_deg``; betas the engine refuses or cannot solve are
    left out (and printed), never filled in.
    """
    betas = np.asarray(betas, dtype=float)
    key = (model, float(p), objective, betas.tobytes())
    if key not in _REFERENCE_CACHE:  # Figs. 10 and 12 draw the same arc-length curves
        _REFERENCE_CACHE[key] = _reference_theta_max(model, p, betas, objective)
    return _REFERENCE_CACHE[key].copy()


#: The reference curves computed in this process, by (model, p, objective, betas).
_REFERENCE_CACHE: dict[tuple, pd.DataFrame] = {}


def _reference_theta_max(model: str, p: float, betas: np.ndarray, objective: str) -> pd.DataFrame:
    from arcmax.api import optima

    kwargs: dict[str, Any] = {"p": p} if model in FREE_EXPONENT_MODELS else {}
    try:
        out = optima(model, n=betas, v0=1.0, g=1.0, objective=objective, **kwargs)
        return pd.DataFrame({"beta": betas, "theta_max_deg": out["theta_max_deg"]})
    except (ValueError, RuntimeError):  # one bad beta: solve them one by one
        rows = []
        for beta in betas:
            try:
                one = optima(model, n=[beta], v0=1.0, g=1.0, objective=objective, **kwargs)
                rows.append((beta, float(one["theta_max_deg"][0])))
            except (ValueError, RuntimeError) as err:
                print(f"reference curve {model} p = {p:g}: beta = {beta:.3g} left out: {err}")
        return pd.DataFrame(rows, columns=["beta", "theta_max_deg"])
