r"""A closed-form approximation of the optimum, ``theta*(p, beta)``.

Two pieces, each a tensor Chebyshev series (a numerically stable basis), split at
``p = 1.5`` (:data:`P_SPLIT`):

- ``p < 1.5``: :math:`\theta^* \approx 90 - \exp \sum a_{ij} T_i(x) T_j(y')` for
  ``log10 beta <= L(p)`` and 90 degrees beyond, where ``L(p) = sum_k c_k T_k(x)`` is the
  saturation line, the ``log10 beta`` beyond which ``theta*`` is within
  :data:`SATURATION_DEG` of the vertical (``beta`` about 1.4 at ``p = 0.25``, several
  hundred at ``p = 1.5``), and ``y' = 2 (log10 beta + 3) / (L(p) + 3) - 1``.  Rescaling
  ``beta`` to that line puts the sharp, super-exponential arrival at 90 degrees of small
  ``p`` on the boundary of the fitted domain instead of inside it, where no polynomial
  could follow it; and the series gives ``ln(90 - theta*)``, whose fall is smooth where
  ``theta*`` has a knee (a series in ``theta*`` was off by 0.17 deg there, and 0.4 deg near
  the split).  It is fitted weighted by ``90 - theta* +`` :data:`WEIGHT_FLOOR_DEG`, so that
  its error is measured in degrees of ``theta*``.
- ``p >= 1.5``: :math:`\theta^* \approx \sum b_{ij} T_i(x) T_j(\log_{10}\beta / 3)`.

``x`` maps each piece's ``p`` interval linearly to [-1, 1]; each piece is fitted on its
closed interval (the map's points at ``p = 1.5`` in both).

The coefficients ``a_ij`` are shipped in ``approx_coefficients.json`` beside this module and
are produced by :func:`fit` from a map of engine optima (``python -m arcmax.science.approx
MAP.parquet [MORE.parquet ...]``; a map is ``results/<study>/maxima.parquet`` of the map study or
:mod:`arcmax.science.engine_map`'s table).  The file records the map it was fitted on and
the maximum error over it and over held-out points (alternate grid points left out of the
fit).  The tests check the approximation against fresh engine optima at random off-grid
points.

Valid for ``0.25 <= p <= 4`` and ``1e-3 <= beta <= 1e3``; inputs outside raise ValueError.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from numpy.polynomial import chebyshev as C

#: The distance from the vertical (degrees) below which an optimum counts as saturated.
SATURATION_DEG = 0.02
#: The exponent that splits the two pieces: below it theta* reaches the vertical (to
#: SATURATION_DEG) within beta <= 1000, above it not (p = 1.5: 0.0057 deg off at 1000).
P_SPLIT = 1.5
#: Chebyshev degrees (in p, in the beta variable) of the two pieces, and of L(p).
DEGREES_LOW = (12, 40)
DEGREES_HIGH = (12, 34)
L_DEGREE = 10
#: Weights of the smoothing penalty of the two least-squares fits (:func:`_lstsq`): light
#: below P_SPLIT, where theta* climbs steeply to 90 (in the weighted ln(90 - theta*) units
#: of that fit), stronger above, where the map is smooth and the penalty stops the series
#: from ringing at the map's edges (deg^2).
RIDGE_LOW = 1e-5
RIDGE_HIGH = 1e-4
#: The low piece fits ``ln(90 - theta*)``, weighted by ``90 - theta* + WEIGHT_FLOOR_DEG``.
WEIGHT_FLOOR_DEG = 0.05
P_LIMITS = (0.25, 4.0)
BETA_LIMITS = (1e-3, 1e3)
COEFFICIENTS_FILE = Path(__file__).with_name("approx_coefficients.json")
#: The share of the map held out of the first fit, and the seed that picks it.
HOLDOUT_FRACTION = 0.25
HOLDOUT_SEED = 9


def _x(p, lo, hi):
    return (2.0 * np.asarray(p, dtype=float) - (lo + hi)) / (hi - lo)


def _check(name, value, lo, hi):
    arr = np.asarray(value, dtype=float) if not isinstance(value, str | bool) else None
    if arr is None or arr.dtype.kind != "f" or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite real numbers, got {value!r}")
    if np.any(arr < lo) or np.any(arr > hi):
        raise ValueError(f"{name} must be in [{lo:g}, {hi:g}], got {value!r}")
    return arr


_CACHE: dict[str, dict] = {}


def _model() -> dict:
    if "m" not in _CACHE:
        data = json.loads(COEFFICIENTS_FILE.read_text())
        _CACHE["m"] = {
            "low": np.array(data["coefficients_low"], dtype=float),
            "high": np.array(data["coefficients_high"], dtype=float),
            "c_l": np.array(data["saturation_coefficients"], dtype=float),
        }
    return _CACHE["m"]


def _low_variables(c_l, p, beta):
    lb = np.log10(beta)
    big_l = C.chebval(_x(p, P_LIMITS[0], P_SPLIT), c_l)
    return lb, big_l, 2.0 * (lb + 3.0) / (big_l + 3.0) - 1.0


def _evaluate(model: dict, p, beta):
    p, beta = np.broadcast_arrays(np.asarray(p, dtype=float), np.asarray(beta, dtype=float))
    out = np.empty(p.shape)
    low = p < P_SPLIT
    if low.any():
        lb, big_l, y = _low_variables(model["c_l"], p[low], beta[low])
        w = C.chebval2d(_x(p[low], P_LIMITS[0], P_SPLIT), np.minimum(y, 1.0), model["low"])
        out[low] = np.where(lb > big_l, 90.0, 90.0 - np.exp(w))
    if (~low).any():
        x = _x(p[~low], P_SPLIT, P_LIMITS[1])
        out[~low] = C.chebval2d(x, np.log10(beta[~low]) / 3.0, model["high"])
    return np.clip(out, 0.0, 90.0)


def approx_theta_max(p, beta):
    """The arc-length-maximising launch angle, degrees, from a closed-form fit.

    Parameters
    ----------
    p : float or array_like
        Drag exponent in ``F/m = -n |v|^(p-1) v``, ``0.25 <= p <= 4``.
    beta : float or array_like
        Drag number ``n v0^p / g``, ``1e-3 <= beta <= 1e3``; broadcast against ``p``.

    Returns
    -------
    float or numpy.ndarray
        ``theta*`` in degrees.  Error: at most the ``max_error_heldout_deg`` recorded in
        ``approx_coefficients.json`` (held-out points of the fitted map); checked by the
        tests against the engine at random off-grid points.

    Raises
    ------
    ValueError
        For non-numeric input, or ``p`` or ``beta`` outside their ranges.
    """
    pp = _check("p", p, *P_LIMITS)
    bb = _check("beta", beta, *BETA_LIMITS)
    out = _evaluate(_model(), pp, bb)
    return float(out) if np.ndim(out) == 0 else out


def _saturation_line(p, beta, theta):
    """Per p below P_SPLIT: log10 of the beta where 90 - theta* falls to SATURATION_DEG."""
    ps, lines = np.unique(p[p <= P_SPLIT]), []
    for q in ps:
        s = p == q
        order = np.argsort(beta[s])
        lb, dd = np.log10(beta[s])[order], (90.0 - theta[s])[order]
        j = int(np.flatnonzero(dd < SATURATION_DEG)[0])  # p < 1.5 saturates below 1000
        y0, y1 = np.log(dd[j - 1]), np.log(max(dd[j], 1e-300))
        lines.append(lb[j - 1] + (np.log(SATURATION_DEG) - y0) / (y1 - y0) * (lb[j] - lb[j - 1]))
    return ps, np.array(lines)


def _lstsq(v, target, degrees, ridge, weights=None):
    """Least squares with a small smoothing penalty ``ridge (i^2 + j^2)^2 a_ij^2``.

    The penalty (on the Chebyshev coefficients, growing with their degree) keeps the series
    from oscillating where the map is sparse (its corners, between refined patches).
    """
    if weights is not None:
        v, target = v * weights[:, None], target * weights
    i, j = np.meshgrid(np.arange(degrees[0] + 1), np.arange(degrees[1] + 1), indexing="ij")
    pen = np.sqrt(ridge) * (i.ravel() ** 2 + j.ravel() ** 2).astype(float)
    a = np.vstack([v, np.diag(pen)])
    b = np.concatenate([target, np.zeros(len(pen))])
    return np.linalg.lstsq(a, b, rcond=None)[0]


def _fit(p, beta, theta):
    """Least squares (numpy.linalg.lstsq on Chebyshev Vandermonde matrices): the model."""
    ps, lines = _saturation_line(p, beta, theta)
    c_l = C.chebfit(_x(ps, P_LIMITS[0], P_SPLIT), lines, L_DEGREE)
    # Each piece is fitted on its closed p interval: the points at P_SPLIT itself belong to
    # both, so that neither piece extrapolates toward the split (a low piece fitted only up
    # to the map's last p below the split is off by up to 0.46 deg near p = 1.49).
    low = p <= P_SPLIT
    lb, big_l, y = _low_variables(c_l, p[low], beta[low])
    keep = lb <= big_l
    v = C.chebvander2d(_x(p[low][keep], P_LIMITS[0], P_SPLIT), y[keep], list(DEGREES_LOW))
    delta = 90.0 - theta[low][keep]
    a_low = _lstsq(v, np.log(delta), DEGREES_LOW, RIDGE_LOW, weights=delta + WEIGHT_FLOOR_DEG)
    high = p >= P_SPLIT
    v = C.chebvander2d(
        _x(p[high], P_SPLIT, P_LIMITS[1]), np.log10(beta[high]) / 3.0, list(DEGREES_HIGH)
    )
    a_high = _lstsq(v, theta[high], DEGREES_HIGH, RIDGE_HIGH)
    return {
        "low": a_low.reshape(DEGREES_LOW[0] + 1, DEGREES_LOW[1] + 1),
        "high": a_high.reshape(DEGREES_HIGH[0] + 1, DEGREES_HIGH[1] + 1),
        "c_l": c_l,
    }


def fit_map(table) -> dict:
    """Fit on a map table and measure the errors; the content of the coefficients file.

    ``table`` has columns ``p``, ``beta``, ``theta_max_deg`` (rows with NaN, e.g. where the
    engine failed, are left out and counted).  Held-out points: a seeded random
    :data:`HOLDOUT_FRACTION` of the points is left out of a first fit, whose maximum error on
    them is ``max_error_heldout_deg``; the shipped coefficients are then fitted on all
    points, and ``max_error_map_deg`` is their error over the whole map.
    """
    p = np.asarray(table["p"], dtype=float)
    beta = np.asarray(table["beta"], dtype=float)
    theta = np.asarray(table["theta_max_deg"], dtype=float)
    good = np.isfinite(theta) & (p >= P_LIMITS[0]) & (p <= P_LIMITS[1])
    good &= (beta >= BETA_LIMITS[0]) & (beta <= BETA_LIMITS[1])
    ps, bs = np.unique(p[good]), np.unique(beta[good])
    # Held out: a seeded random quarter of the points (the grid may be refined locally).
    held = good & (np.random.default_rng(HOLDOUT_SEED).random(len(p)) < HOLDOUT_FRACTION)
    train = good & ~held
    m_train = _fit(p[train], beta[train], theta[train])
    err_held = np.abs(_evaluate(m_train, p[held], beta[held]) - theta[held])
    m = _fit(p[good], beta[good], theta[good])
    err_map = np.abs(_evaluate(m, p[good], beta[good]) - theta[good])
    k, kh = int(np.argmax(err_map)), int(np.argmax(err_held))
    return {
        "form": (
            "p < 1.5: theta* = 90 - exp(chebval2d(x, y', a_low)) for log10(beta) <= L(p),"
            " else 90;"
            " p >= 1.5: theta* = chebval2d(x, log10(beta)/3, a_high)"
        ),
        "x": "p mapped linearly from [0.25, 1.5] (low) or [1.5, 4] (high) to [-1, 1]",
        "y'": "2 (log10(beta) + 3) / (L(p) + 3) - 1, L(p) = chebval(x, saturation_coefficients)",
        "saturation_deg": SATURATION_DEG,
        "p_split": P_SPLIT,
        "degrees_low": list(DEGREES_LOW),
        "degrees_high": list(DEGREES_HIGH),
        "ridge_low": RIDGE_LOW,
        "ridge_high": RIDGE_HIGH,
        "map_points": int(good.sum()),
        "map_points_missing": int((~good).sum()),
        "p_values": len(ps),
        "beta_values": len(bs),
        "heldout_points": int(held.sum()),
        "max_error_heldout_by_p_deg": {
            f"p>={lo:g}": float(err_held[p[held] >= lo].max())
            for lo in (0.25, 0.5, 0.75, 1.0, 1.5)
        },
        "max_error_heldout_deg": float(err_held.max()),
        "rms_error_heldout_deg": float(np.sqrt(np.mean(err_held**2))),
        "worst_heldout_point": {"p": float(p[held][kh]), "beta": float(beta[held][kh])},
        "max_error_map_deg": float(err_map.max()),
        "rms_error_map_deg": float(np.sqrt(np.mean(err_map**2))),
        "worst_point": {"p": float(p[good][k]), "beta": float(beta[good][k])},
        "saturation_coefficients": m["c_l"].tolist(),
        "coefficients_low": m["low"].tolist(),
        "coefficients_high": m["high"].tolist(),
    }


def main(argv: list[str] | None = None) -> int:
    """Refit the coefficients: ``python -m arcmax.science.approx MAP ... -o OUT``.

    ``OUT`` is required: the shipped file (:data:`COEFFICIENTS_FILE`) was fitted on three maps
    (see :func:`arcmax.science.engine_map.main`), and a fit on fewer would be worse; replacing
    it is a deliberate copy, not this command's default.
    """
    import argparse

    import pandas as pd

    ap = argparse.ArgumentParser(description="Fit approx_theta_max's coefficients on a map.")
    ap.add_argument("maps", nargs="+", help="Parquet tables with p, beta, theta_max_deg")
    ap.add_argument(
        "-o",
        "--out",
        required=True,
        help=f"the JSON file to write (the shipped coefficients are {COEFFICIENTS_FILE.name})",
    )
    args = ap.parse_args(argv)
    tables = []
    for path in args.maps:
        table = pd.read_parquet(path)
        if "model" in table:  # a study's maxima table: the exponent of each row's model
            exps = {"linear": 1.0, "quadratic": 2.0}
            table = table.assign(
                p=[exps.get(m, q) for m, q in zip(table.model, table.p, strict=True)]
            )
        tables.append(table[["p", "beta", "theta_max_deg"]])
    table = pd.concat(tables, ignore_index=True).drop_duplicates(["p", "beta"])
    table = table.sort_values(["p", "beta"], ignore_index=True)
    result = fit_map(table)
    result["sources"] = [Path(m).name for m in args.maps]
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    print(
        f"{result['map_points']} points; max error {result['max_error_map_deg']:.4f} deg over"
        f" the map, {result['max_error_heldout_deg']:.4f} deg on held-out points"
    )
    return 0 if math.isfinite(result["max_error_map_deg"]) else 1


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
