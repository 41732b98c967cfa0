"""The study-wide tables: ``maxima`` (one row per grid point) and ``fits`` (per point, degree).

Both are built shard by shard from :func:`arcmax.data.shards.iter_shards` (one shard in memory
at a time), and both take their polynomial fits from :func:`shard_fits`, so the fit maxima of
``maxima`` and ``fits`` are the same numbers.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from arcmax.data.columns import MAXIMA_COLUMNS, PARAMETER_COLUMNS, maxima_columns

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np
    import pandas as pd

    from arcmax.fit import BatchFit
    from arcmax.study import GridPoint


#: The sweep columns :func:`maxima_table` and :func:`fit_table` use (what their jobs read).
FIT_SWEEP_COLUMNS = ("theta_rad", "arc_length")
MAXIMA_SWEEP_COLUMNS = ("theta_rad", "theta_deg", "arc_length")


def shard_fits(sweep: Mapping[str, np.ndarray], degrees: Sequence[int]) -> dict[int, BatchFit]:
    """The polynomial fits of a shard's sweeps, by degree (:func:`arcmax.fit.fit_polynomials`).

    The one place the pipeline fits: ``maxima`` and ``fits`` both take their fits from here.
    """
    from arcmax.fit import fit_polynomials

    theta = sweep["theta_rad"][0]
    return {degree: fit_polynomials(theta, sweep["arc_length"], degree) for degree in degrees}


def maxima_rows(
    points: Sequence[GridPoint],
    sweep: Mapping[str, np.ndarray],
    best: Mapping[str, np.ndarray],
    degrees: Sequence[int],
) -> dict[str, list[Any]]:
    """The maxima columns of one shard (see :func:`maxima_table`)."""
    import numpy as np

    arc = sweep["arc_length"]
    k = np.argmax(arc, axis=1)
    rows = np.arange(len(points))
    out: dict[str, list[Any]] = {
        "model": [pt.model for pt in points],
        **{name: best[name].tolist() for name in ("n", "v0", "g", "p", "beta")},
        **{
            name: best[name].tolist()
            for name in MAXIMA_COLUMNS
            if name in best and name not in PARAMETER_COLUMNS
        },
        "grid_theta_max_deg": sweep["theta_deg"][rows, k].tolist(),
        "grid_arc_length_max": arc[rows, k].tolist(),
    }
    for degree, fit in shard_fits(sweep, degrees).items():
        out[f"fit_d{degree}_theta_max_deg"] = fit.theta_max_deg.tolist()
    return out


def maxima_table(
    shards: Iterator[tuple[list[GridPoint], dict[str, np.ndarray], dict[str, np.ndarray]]],
    degrees: Sequence[int],
) -> pd.DataFrame:
    """One row per grid point: refined optimum, grid maximum (the paper's method), fit maxima.

    The fit maxima come from :func:`shard_fits`, the function behind ``fits.parquet``, so
    the two agree to the bit; computing them here rather than reading
    ``fits.parquet`` lets the maxima job run alongside the fit job.

    Parameters
    ----------
    shards : iterator
        :func:`arcmax.data.shards.iter_shards`: each shard's points, sweep arrays and optima,
        one at a time.
    degrees : sequence of int
        The fitted degrees, for the ``fit_d<d>_theta_max_deg`` columns.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`MAXIMA_COLUMNS` then ``fit_d<d>_theta_max_deg`` for each degree, sorted
        by model (in :data:`arcmax.params.MODELS` order), n, v0, p.
    """
    import pandas as pd

    from arcmax.params import MODELS

    columns = maxima_columns(degrees)
    parts = [
        pd.DataFrame(maxima_rows(points, sweep, best, degrees), columns=columns)
        for points, sweep, best in shards
    ]
    table = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=columns)
    table["_order"] = table["model"].map(MODELS.index)
    table = table.sort_values(["_order", "n", "v0", "p"], ignore_index=True, kind="stable")
    table = table.drop(columns="_order")
    for problem in check_maxima(table):
        warnings.warn(problem, RuntimeWarning, stacklevel=2)
    return table


#: Relative margin by which a swept arc length may exceed the refined maximum (the engine's
#: stated accuracy is far tighter; this only catches a refined optimum that is not a maximum).
_GRID_BEATS_REFINED_RTOL = 1e-9


def check_maxima(maxima: pd.DataFrame) -> list[str]:
    """Rows where a swept angle has a longer arc than the refined optimum: a wrong optimum."""
    problems = []
    for row in maxima.itertuples():
        if row.grid_arc_length_max > row.arc_length_max * (1 + _GRID_BEATS_REFINED_RTOL):
            problems.append(
                f"{row.model} n={row.n!r} v0={row.v0!r} p={row.p!r}: the swept angle "
                f"{row.grid_theta_max_deg!r} deg has arc length {row.grid_arc_length_max!r}, "
                f"longer than the refined optimum's {row.arc_length_max!r} at "
                f"{row.theta_max_deg!r} deg"
            )
    return problems


def fit_rows(
    points: Sequence[GridPoint],
    sweep: Mapping[str, np.ndarray],
    best: Mapping[str, np.ndarray],
    degrees: Sequence[int],
) -> pd.DataFrame:
    """The :func:`fit_table` rows of one shard (sweep arrays of shape (points, angles))."""
    import numpy as np
    import pandas as pd

    top = max(degrees)
    count = len(points)
    parts = []
    for degree, fit in shard_fits(sweep, degrees).items():
        frame: dict[str, Any] = {
            "model": [pt.model for pt in points],
            **{name: best[name] for name in ("n", "v0", "g", "p", "beta")},
            "degree": np.full(count, degree),
        }
        for k in range(top + 1):
            frame[f"coef_{k}"] = fit.coefficients[:, k] if k <= degree else np.full(count, np.nan)
        refined = best["theta_max_deg"]
        frame.update(
            {
                "rms_residual": fit.rms_residual,
                "r_squared": fit.r_squared,
                "fit_theta_max_deg": fit.theta_max_deg,
                "fit_arc_length_max": fit.arc_length_max,
                "theta_max_deg": refined,
                "fit_theta_max_error_deg": fit.theta_max_deg - refined,
            }
        )
        parts.append(pd.DataFrame(frame))
    return pd.concat(parts, ignore_index=True)


def fit_table(
    shards: Iterable[tuple[list[GridPoint], Mapping[str, np.ndarray], Mapping[str, np.ndarray]]],
    degrees: Sequence[int],
) -> pd.DataFrame:
    """Fit every sweep with every degree: one row per (grid point, degree).

    ``shards`` is :func:`arcmax.data.shards.iter_shards` (one shard in memory at a time); the
    fits are :func:`shard_fits`, vectorised over the shard's points.
    Columns: ``model, n, v0, g, p, beta, degree``, the monomial coefficients ``coef_0`` ..
    ``coef_<max degree>`` (``coef_k`` multiplies ``theta^k``, theta in rad; NaN above the
    row's degree), ``rms_residual`` (m), ``r_squared``, ``fit_theta_max_deg``,
    ``fit_arc_length_max`` (m), the refined ``theta_max_deg`` and
    ``fit_theta_max_error_deg`` (fit minus refined).  Sorted by model (in
    :data:`arcmax.params.MODELS` order), n, v0, p, degree.
    """
    import pandas as pd

    from arcmax.params import MODELS

    parts = [fit_rows(points, sweep, best, degrees) for points, sweep, best in shards]
    table = pd.concat(parts, ignore_index=True)
    order = table["model"].map(MODELS.index)
    table = table.assign(_order=order).sort_values(
        ["_order", "n", "v0", "p", "degree"], ignore_index=True, kind="stable"
    )
    return table.drop(columns="_order")
