# ruff: noqa: RUF001 - the report text uses Unicode math symbols on purpose
"""The Findings' reverse-engineering part: how fast least-squares polynomial fits of L(theta)
on the paper's grid converge to the maximum, by basis and degree
(:mod:`arcmax.science.convergence` computes them)."""

from __future__ import annotations

import math
from pathlib import Path

from arcmax.science.findings_format import _save_png, _table_md, _write_csv


def convergence_section(out: Path, plt) -> str:
    """The fit-convergence table and figure."""
    from arcmax.science import convergence as cv

    rows = cv.convergence_table(cv.DEFAULT_CASES, degrees=range(1, 26))
    need = cv.degrees_needed(rows)
    _write_csv(rows, out / "convergence.csv")
    _write_csv(need, out / "degrees_needed.csv")
    bases = {
        "monomial": "monomial (the paper's)",
        "chebyshev": "Chebyshev in θ",
        "chebyshev_sin": "Chebyshev in sin θ",
    }
    fig, axes = plt.subplots(1, 3, figsize=(12, 4), sharey=True, layout="constrained")
    labels = sorted({(r["case"], r["beta"]) for r in rows}, key=str)
    for ax, (basis, title) in zip(axes, bases.items(), strict=True):
        for k, (case, beta) in enumerate(labels):
            sel = [r for r in rows if (r["case"], r["beta"], r["basis"]) == (case, beta, basis)]
            ax.semilogy(
                [r["degree"] for r in sel],
                [r["error_deg"] for r in sel],
                color=f"C{k}",
                lw=1,
                label=f"{case}, β={beta:g}",
            )
        ax.set(xlabel="polynomial degree", title=title)
    axes[0].set_ylabel("|θ*_fit − θ*| (deg)")
    handles, names = axes[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="outside lower center", ncol=len(labels), fontsize=8)
    fig.suptitle("Fit convergence: error of the fitted maximum on the paper's grid")
    _save_png(fig, out / "convergence.png")
    plt.close(fig)
    rho = cv.predicted_rate(cv.PAPER_GRID_RAD.min(), cv.PAPER_GRID_RAD.max(), math.pi / 2)
    cubic = next(
        r
        for r in rows
        if r["case"] == "linear"
        and r["beta"] == 1.0
        and r["basis"] == "chebyshev"
        and r["degree"] == 3
    )
    text = [
        "### Reverse engineering: fit convergence",
        "",
        f"Least-squares fits of L(θ) on the paper's grid (1.8°–81° by 0.9°). The paper's "
        f"cubic (linear drag, β = 1) puts the maximum at {cubic['theta_fit_deg']:.2f}°, "
        f"{cubic['error_deg']:.2f}° off. Stable basis: Chebyshev polynomials in θ "
        "(`numpy.polynomial.Chebyshev.fit`); the monomial basis (the paper's) agrees at low "
        "degree and loses digits above ~15. The error falls geometrically at the rate set by "
        f"the logarithmic branch point of L at 90°: ρ = {rho:.2f} per degree on this grid; "
        "Chebyshev in sin θ moves that point closer (ρ ≈ 1.26) and converges more slowly. "
        "Smallest degree from which the error stays below each level ('—': not within degree "
        "25, or the optimum lies beyond the grid):",
        "",
        _table_md(
            need,
            [
                ("case", "case", "s"),
                ("beta", "β", "g"),
                ("basis", "basis", "s"),
                ("degree_for_0.1_deg", "0.1°", "d"),
                ("degree_for_0.01_deg", "0.01°", "d"),
                ("degree_for_0.001_deg", "0.001°", "d"),
            ],
        ),
        "",
        "![fit convergence](convergence.png)",
    ]
    return "\n".join(text)
