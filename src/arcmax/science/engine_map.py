"""The engine's ``theta*`` over a (p, beta) grid: the data behind the approximation and the
asymptotics, computed when no study's maxima table is at hand.

``uv run python -m arcmax.science.engine_map OUT.parquet [--p-num 46] [--beta-num 121]``
(or ``--offset-p``, or ``--refine MAP ...``: see :func:`main`) writes one row per
(p, beta) with ``p``, ``beta``, ``theta_max_deg``, ``theta_max_uncertainty_deg`` and
``ok`` (False where the engine refused or failed; the row's angle is then NaN).  The grid
is the map study's (p from 0.25 to 4 linear, with 1 and 2 on it; beta log-spaced from 1e-3
to 1e3), so it is reproducible from its two sizes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from arcmax.models import DRAG_MODELS, FREE_MODEL


def model_of(p: float) -> str:
    """The model that computes exponent ``p``: the model of the models table whose drag has
    that fixed exponent (``linear`` for 1, ``quadratic`` for 2), else the free-exponent one
    (``power``)."""
    for model in DRAG_MODELS:
        if model.has_drag and model.exponent == p:
            return model.name
    return FREE_MODEL


def model_args(p: float) -> dict:
    """``optimum`` keyword arguments for exponent ``p`` (:func:`model_of`)."""
    model = model_of(p)
    return {"model": model} if model != FREE_MODEL else {"model": model, "p": float(p)}


def optima_pairs(ps, betas, objective: str = "arc_length") -> dict[str, np.ndarray]:
    """The engine's optima at many ``(p[i], beta[i])`` pairs, ``v0 = g = 1`` (``n = beta``).

    ``ps`` and ``betas`` broadcast to one 1-D shape.  One batched :func:`arcmax.api.optima`
    call per model, not per pair or per p: ``p = 1`` and ``p = 2`` go to the linear and
    quadratic models (as :func:`model_args`), every other exponent to one ``"power"`` call
    with ``p`` per point.  Returns ``theta_max_deg`` and ``theta_max_uncertainty_deg``
    (degrees), aligned with the pairs; accuracy as :func:`arcmax.optimum`.

    Raises
    ------
    ValueError
        As :func:`arcmax.api.optima`, for a pair out of range.
    """
    from arcmax.api import optima

    ps, betas = (np.atleast_1d(x).astype(float) for x in np.broadcast_arrays(ps, betas))
    theta = np.full(ps.shape, np.nan)
    uncertainty = np.full(ps.shape, np.nan)
    for model, sel in _by_model(ps):
        kwargs = {"p": ps[sel]} if model == "power" else {}
        out = optima(model, n=betas[sel], v0=1.0, g=1.0, objective=objective, **kwargs)
        theta[sel] = out["theta_max_deg"]
        uncertainty[sel] = out["theta_max_uncertainty_deg"]
    return {"theta_max_deg": theta, "theta_max_uncertainty_deg": uncertainty}


def arc_length_pairs(ps, betas, theta_rad) -> np.ndarray:
    """The engine's arc length at elementwise ``(p[i], beta[i], theta[i])``, ``v0 = g = 1``.

    The three broadcast to one 1-D shape (``theta`` in radians, ``0 < theta <= pi/2``,
    ``0 <= beta <= 1e6``, ``0.25 <= p <= 4``, not checked here); one engine call
    (:func:`arcmax.engine.dimensionless_flights`) per model, as :func:`optima_pairs`.
    Relative accuracy :data:`arcmax.engine.ACCURACY`.
    """
    from arcmax.engine import dimensionless_flights

    arrays = np.broadcast_arrays(ps, betas, theta_rad)
    ps, betas, theta = (np.atleast_1d(x).astype(float) for x in arrays)
    arc = np.full(ps.shape, np.nan)
    for model, sel in _by_model(ps):
        exponent = ps[sel] if model == "power" else float(ps[sel][0])
        arc[sel] = dimensionless_flights(model, exponent, betas[sel], theta[sel]).arc_length
    return arc


def _by_model(ps: np.ndarray):
    """``(model, mask)`` of the non-empty groups of exponents ``ps``, as :func:`model_of`."""
    models = np.array([model_of(float(p)) for p in ps])
    for model in dict.fromkeys(models.tolist()):
        yield model, models == model


def theta_max(p: float, beta: float) -> tuple[float, float, bool]:
    """The engine's ``(theta*, uncertainty, ok)`` in degrees at ``v0 = g = 1``, ``n = beta``."""
    from arcmax.api import optimum

    try:
        res = optimum(n=float(beta), **model_args(p))
    except (RuntimeError, FloatingPointError):  # engine failures (p < 0.7, strong drag)
        return float("nan"), float("nan"), False
    return res["theta_max_deg"], res["theta_max_uncertainty_deg"], True


def map_grid(p_num: int = 46, beta_num: int = 121, beta_range=(1e-3, 1e3)):
    """The map grid: ``p_num`` linear values of p on [0.25, 4], ``beta_num`` log values of beta."""
    ps = np.round(np.linspace(0.25, 4.0, p_num), 12)
    betas = np.logspace(np.log10(beta_range[0]), np.log10(beta_range[1]), beta_num)
    return ps, betas


def compute(ps, betas, progress=None):
    """A table (dict of arrays) of the engine's theta* at every (p, beta) pair.

    Once the engine fails at some beta for a given p (today: p < 0.7 under strong drag,
    where a failure costs ~10 s), the larger betas of that p are not attempted and are
    recorded as not ok, like the failure itself.
    """
    import warnings

    rows = {k: [] for k in ("p", "beta", "theta_max_deg", "theta_max_uncertainty_deg", "ok")}
    for i, p in enumerate(ps):
        failed = False
        for b in np.sort(betas):
            if failed:
                t, u, ok = float("nan"), float("nan"), False
            else:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    t, u, ok = theta_max(float(p), float(b))
                failed = not ok
            for k, v in zip(rows, (float(p), float(b), t, u, ok), strict=True):
                rows[k].append(v)
        if progress:
            progress(f"p {i + 1}/{len(ps)}")
    return {k: np.array(v) for k, v in rows.items()}


def refine_near_saturation(
    tables, p_split: float = 1.5, window: float = 0.6, progress=None, offset: float = 0.025
):
    """Extra optima where theta* climbs to 90 degrees: betas between the map's, near the
    saturation line.

    For each ``p < p_split`` of the given map tables, the log-beta values ``offset`` above the
    map grid's (step 0.05; 0.025: the midpoints) within ``window`` decades below the
    saturation line of :mod:`arcmax.science.approx` (and 0.05 above it).
    """
    import pandas as pd

    from arcmax.science import approx

    t = pd.concat([pd.DataFrame(x) for x in tables], ignore_index=True)
    t = t[t["p"] < p_split]
    ps, lines = approx._saturation_line(
        t["p"].to_numpy(), t["beta"].to_numpy(), t["theta_max_deg"].to_numpy()
    )
    rows = {k: [] for k in ("p", "beta", "theta_max_deg", "theta_max_uncertainty_deg", "ok")}
    mids = np.arange(-3 + offset, 3, 0.05)
    for q, line in zip(ps, lines, strict=True):
        for lb in mids[(mids > line - window) & (mids < line + 0.05)]:
            th, u, ok = theta_max(float(q), float(10**lb))
            for k, v in zip(rows, (float(q), float(10**lb), th, u, ok), strict=True):
                rows[k].append(v)
        if progress:
            progress(f"refined p = {q:g}")
    return {k: np.array(v) for k, v in rows.items()}


#: ``log10 beta`` offsets from the map's lower edge (1e-3) of the ``--edge`` map: the map's
#: betas are evenly spaced in ``log10 beta`` (0.05 apart), and a series of high degree fitted
#: to evenly spaced points swings between them at the edge of its domain (0.13 deg at
#: beta = 1.03e-3, where theta* changes by 1e-4 deg); points clustered there hold it.
EDGE_OFFSETS = (0.003, 0.00625, 0.0125, 0.01875, 0.025, 0.0375)


def offset_ps() -> np.ndarray:
    """The ``--offset-p`` exponents: p = 0.25 + (2k+1)/24, k < 15 (halfway between the map's)."""
    return np.round(0.25 + (2 * np.arange(15) + 1) / 24, 12)


def main(argv: list[str] | None = None) -> int:
    """The CLI: the map grid, an offset set of p values, the weak-drag edge, or the
    refinement of given maps.

    The shipped approximation was fitted on ``map.parquet`` (default grid),
    ``extra.parquet`` (``--offset-p``: p = 0.25 + (2k+1)/24, k < 15, on the same betas),
    ``dense.parquet`` (``--refine map.parquet extra.parquet``), ``dense2.parquet`` (the same
    with ``--refine-offset 0.0125``: a quarter step, where the climb of small p is steepest)
    and ``edge.parquet`` (``--edge``: the p values of both at the betas of
    :data:`EDGE_OFFSETS`).
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--p-num", type=int, default=46)
    ap.add_argument("--beta-num", type=int, default=121)
    ap.add_argument("--offset-p", action="store_true", help="p halfway between grid values < 1.5")
    ap.add_argument("--refine", nargs="+", metavar="MAP", help="refine these maps near 90 deg")
    ap.add_argument("--edge", action="store_true", help="betas just above 1e-3, all p values")
    ap.add_argument(
        "--refine-offset",
        type=float,
        default=0.025,
        help="with --refine: log10 beta above the map's grid values (default 0.025, halfway)",
    )
    args = ap.parse_args(argv)
    import pandas as pd

    def log(m):
        print(m, file=sys.stderr, flush=True)

    ps, betas = map_grid(args.p_num, args.beta_num)
    if args.refine:
        table = refine_near_saturation(
            [pd.read_parquet(m) for m in args.refine], progress=log, offset=args.refine_offset
        )
    else:
        if args.offset_p:
            ps = offset_ps()
        elif args.edge:
            ps = np.unique(np.concatenate([ps, offset_ps()]))
            betas = 10 ** (np.log10(betas[0]) + np.array(EDGE_OFFSETS))
        table = compute(ps, betas, progress=log)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(table).to_parquet(args.out, index=False)
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
