# ruff: noqa: RUF001 - the report text uses Unicode math symbols on purpose
"""The Findings' part on the study's own results: the formula ``approx_theta_max`` against
the study's optima, and the range optimum beside the arc-length optimum."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from arcmax.science.findings_format import _table_md, _write_csv

#: A study is a map when it has at least this many distinct p and beta values.
MAP_MIN_P, MAP_MIN_BETA = 5, 20
_APPROX_COLUMNS = ["model", "n", "v0", "p", "beta", "theta_max_deg", "approx_deg", "error_deg"]
_RANGE_COLUMNS = ["model", "p", "beta", "arc", "range"]


def _model_p(maxima):
    from arcmax.params import MODEL_EXPONENTS

    return np.array(
        [
            MODEL_EXPONENTS.get(m) if MODEL_EXPONENTS.get(m) is not None else p
            for m, p in zip(maxima["model"], maxima["p"], strict=True)
        ],
        dtype=float,
    )


def approx_section(out: Path, maxima) -> str:
    """``approx_theta_max`` against the study's own optima."""
    import json

    from arcmax.science import approx

    meta = json.loads(approx.COEFFICIENTS_FILE.read_text())
    text = [
        "### A formula for θ*(p, β)",
        "",
        "`arcmax.approx_theta_max(p, beta)`: two tensor Chebyshev series, split at "
        f"p = {meta['p_split']}: below it of degrees {tuple(meta['degrees_low'])} in p and "
        "y′ = log10 β rescaled to the saturation line L(p) beyond which θ* is within "
        f"{meta['saturation_deg']}° of 90° (and 90° beyond it); above it of degrees "
        f"{tuple(meta['degrees_high'])} in p and log10 β. Fitted on {meta['map_points']} "
        "engine optima "
        f"({meta['p_values']} p × {meta['beta_values']} β). Recorded at fitting: max error "
        f"{meta['max_error_map_deg']:.4f}° (RMS {meta['rms_error_map_deg']:.4f}°) over that "
        f"map, {meta['max_error_heldout_deg']:.4f}° (RMS {meta['rms_error_heldout_deg']:.4f}°) "
        f"on {meta['heldout_points']} held-out points. The target, 0.1° everywhere, is "
        + ("met." if meta["max_error_heldout_deg"] <= 0.1 else "**not met**."),
    ]
    if maxima is None:
        _write_csv([], out / "approx_errors.csv", _APPROX_COLUMNS)
        text.append("\nThis study has no maxima table: its own error cannot be computed.")
        return "\n".join(text)
    p = _model_p(maxima)
    beta = np.asarray(maxima["beta"], dtype=float)
    theta = np.asarray(maxima["theta_max_deg"], dtype=float)
    inside = (p >= 0.25) & (p <= 4) & (beta >= 1e-3) & (beta <= 1e3) & np.isfinite(theta)
    if not inside.any():
        _write_csv([], out / "approx_errors.csv", _APPROX_COLUMNS)
        text.append(
            "\nNo point of this study lies in the formula's range "
            "(0.25 ≤ p ≤ 4, 1e-3 ≤ β ≤ 1e3): its error on the study cannot be computed."
        )
        return "\n".join(text)
    est = approx.approx_theta_max(p[inside], beta[inside])
    err = np.abs(est - theta[inside])
    # One row per point of the study, told apart by its model, n and v0 (points of several
    # launch speeds share their (p, beta)).
    where = {
        key: (np.asarray(maxima[key])[inside] if key in maxima else np.full(inside.sum(), ""))
        for key in ("model", "n", "v0")
    }
    columns = [*where.values(), p[inside], beta[inside], theta[inside], est, err]
    _write_csv(
        [dict(zip(_APPROX_COLUMNS, row, strict=True)) for row in zip(*columns, strict=True)],
        out / "approx_errors.csv",
    )
    k = int(np.argmax(err))
    is_map = (
        len(np.unique(p[inside])) >= MAP_MIN_P and len(np.unique(beta[inside])) >= MAP_MIN_BETA
    )
    what = "this study's map" if is_map else "this study's points (not a map)"
    text.append(
        f"\nOn {what}, {int(inside.sum())} point{'s' if inside.sum() != 1 else ''}: "
        f"**max error {err[k]:.4f}°** "
        f"(at p = {p[inside][k]:g}, β = {beta[inside][k]:.4g}), RMS "
        f"{math.sqrt(float(np.mean(err**2))):.4f}°."
    )
    return "\n".join(text)


def range_section(out: Path, maxima) -> str:
    """Arc-length optimum beside the range optimum, when the study has both."""
    head = ["### Range optimum beside the arc-length optimum", ""]
    if maxima is None or "range_theta_max_deg" not in maxima:
        _write_csv([], out / "range.csv", _RANGE_COLUMNS)
        return "\n".join(
            [
                *head,
                "This study's maxima table has no `range_theta_max_deg` "
                "column (range optima not computed): no comparison.",
            ]
        )
    rows = []
    for _, r in maxima.sort_values(["model", "p", "beta"]).iterrows():
        rows.append(
            {
                "model": r["model"],
                "p": float(r["p"]),
                "beta": float(r["beta"]),
                "arc": float(r["theta_max_deg"]),
                "range": float(r["range_theta_max_deg"]),
            }
        )
    _write_csv(rows, out / "range.csv")
    shown = rows if len(rows) <= 30 else rows[:: max(1, len(rows) // 30)]
    return "\n".join(
        [
            *head,
            "θ*_arc rises towards the vertical as drag grows; θ*_range falls.",
            "",
            _table_md(
                shown,
                [
                    ("model", "model", "s"),
                    ("p", "p", "g"),
                    ("beta", "β", ".4g"),
                    ("arc", "θ*_arc (°)", ".4f"),
                    ("range", "θ*_range (°)", ".4f"),
                ],
            ),
        ]
    )
