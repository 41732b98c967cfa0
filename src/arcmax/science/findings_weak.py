"""The Findings' weak-drag part: theta*(beta) = theta0 + c1(p) beta + c2(p) beta^2 + ...,
the table of c1 and c2 over the exponents, the critical exponent p_c where c1 changes sign,
and the figure of c1(p) (:mod:`arcmax.science.weak_drag` computes them)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from arcmax.science.findings_format import _save_png, _table_md, _write_csv

#: The exponents of the published weak-drag table (the Findings).
WEAK_DRAG_P = (0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0)

WEAK_DRAG_COLUMNS = [
    ("p", "p", "g"),
    ("c1_deg", "c1 (°/β)", ".9f"),
    ("c1_fd_deg", "c1, engine (°/β)", ".9f"),
    ("c2_deg", "c2 (°/β²)", ".6f"),
    ("c2_error_deg", "± c2", ".1e"),
]


def weak_drag_markdown(rows: list[dict] | None = None, roots: list[float] | None = None) -> str:
    """The weak-drag table and p_c as Markdown (the README's block is this text)."""
    from arcmax.science import weak_drag as wd

    rows = rows if rows is not None else wd.weak_drag_many(WEAK_DRAG_P, second_order=True)
    roots = roots if roots is not None else wd.critical_exponents()
    pcs = ", ".join(f"{r:.7f}" for r in roots) or "none"
    return (
        _table_md(rows, WEAK_DRAG_COLUMNS)
        + f"\n\nCritical exponent(s) in [0.25, 4], where c1 changes sign: **p_c = {pcs}**."
    )


def weak_drag_section(out: Path, plt) -> tuple[str, list[dict]]:
    """The weak-drag table, ``p_c`` and the c1(p) figure."""
    from arcmax.science import weak_drag as wd

    rows = wd.weak_drag_many(WEAK_DRAG_P, second_order=True)
    roots = wd.critical_exponents()
    _write_csv(rows, out / "weak_drag.csv")
    _write_csv(
        [{"p_c": r, "c1_at_p_c_deg": wd.c1(r)} for r in roots], out / "critical_exponents.csv"
    )
    ps = np.linspace(0.25, 4.0, 151)
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    ax.plot(ps, [wd.c1(float(p)) for p in ps], color="C0", label="c1(p), perturbation")
    ax.plot(
        [r["p"] for r in rows],
        [r["c1_fd_deg"] for r in rows],
        "o",
        mfc="none",
        color="C3",
        label="engine, Richardson",
    )
    ax.axhline(0.0, color="0.5", lw=0.8)
    for r in roots:
        ax.axvline(r, color="C2", ls="--", lw=1)
        ax.annotate(f"p_c = {r:.6f}", (r, 0), xytext=(6, 8), textcoords="offset points")
    ax.set(
        xlabel="drag exponent p",
        ylabel="c1 (° per unit β)",
        title="Weak drag: θ* = 56.4658° + c1 β + c2 β² + …",
    )
    ax.legend(loc="lower right")
    _save_png(fig, out / "weak_drag_c1.png")
    plt.close(fig)
    text = [
        "### Weak drag",
        "",
        "theta*(beta) = theta0 + c1(p) beta + c2(p) beta² + O(beta³), theta0 = "
        f"{wd.THETA0_DEG:.4f}°. c1 from first-order perturbation of the vacuum flight (one "
        "integral, `arcmax.weak_drag`); c1_fd and c2 from Richardson extrapolation of the "
        "engine's theta* at beta = 0.04/2^k. Degrees per unit beta (beta²).",
        "",
        weak_drag_markdown(rows, roots),
        "",
        "Below p_c weak drag lowers the optimum below the vacuum angle, above it raises it.",
        "",
        "![c1(p)](weak_drag_c1.png)",
    ]
    return "\n".join(text), rows
