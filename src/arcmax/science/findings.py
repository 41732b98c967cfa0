# ruff: noqa: RUF001 - the report text uses Unicode math symbols on purpose
"""The Findings section of a study's report, generated from its data and the engine.

The section has two parts.

The general results, the same for every study: the weak-drag table, the strong-drag laws
and the convergence of polynomial fits.  :func:`build_general` computes them from the engine
alone into one folder:

- ``weak_drag.csv`` (``p``, ``c1_deg``, ``c2_deg``, ``c2_error_deg``, ``c1_fd_deg``) and
  ``critical_exponents.csv``;
- ``asymptotics.csv``: the strong-drag law per p with fitted constants and uncertainties;
- ``convergence.csv`` (error of a fit's maximum by case, basis and degree) and
  ``degrees_needed.csv``;
- figures ``weak_drag_c1.png``, ``asymptotics.png``, ``convergence.png``;
- ``general.md``: their text.

They depend on nothing but arcmax's code and the inputs named in :func:`general_key` (the
exponents and betas of the tables), so :func:`cached_general` computes them once per key
into a shared cache folder (the workflow's ``results/_shared/findings/<key>/``) and copies
them to each study that asks.  The cache is filled atomically (computed in a temporary
folder, then renamed into place), so two studies that run at once both get complete files,
whichever computes them first.

The study's own results: :func:`build_findings` writes into the study's folder

- ``approx_errors.csv``: ``approx_theta_max`` against the study's own optima, one row per point
  in the formula's range (``model``, ``n``, ``v0``, ``p``, ``beta``, ``theta_max_deg``,
  ``approx_deg``, ``error_deg``);
- ``range.csv`` when the maxima table has ``range_theta_max_deg``;
- ``findings.md`` and ``findings.rst``: the whole section (general text, then the study's;
  Markdown, and reStructuredText for the Snakemake report).

Everything is computed, from the engine and the study's ``maxima`` table; nothing is typed
in.  The tables' columns (unit, meaning) are described in :data:`arcmax.data.columns.FINDINGS`.
A study without a (p, beta) map, or without range optima, gets a line saying what cannot be
computed and why.  Cost: the general part a few seconds on one core (the engine's optima of
the weak- and strong-drag tables, batched over every exponent, and three figures), once per
key; the study's part well under a second for a small study.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np

#: The exponents of the published weak-drag table (the Findings).
WEAK_DRAG_P = (0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0)
#: The exponents of the strong-drag table, and the beta windows of their fits.
ASYMPTOTIC_P = (0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0)
#: A study is a map when it has at least this many distinct p and beta values.
MAP_MIN_P, MAP_MIN_BETA = 5, 20
#: The beta sample for the strong-drag fits, per regime.
_BETAS_FAST = np.geomspace(0.5, 20.0, 30)  # p < 1: theta* reaches 90 within a few units
_BETAS_MID = np.geomspace(5.0, 1e6, 30)  # 1 <= p < 2 (the engine's BETA_MAX is 1e6)
_BETAS_SLOW = np.geomspace(10.0, 1e6, 21)  # p >= 2


def _table_md(rows: list[dict], cols: list[tuple[str, str, str]]) -> str:
    head = "| " + " | ".join(c[1] for c in cols) + " |"
    sep = "|" + "|".join("---:" for _ in cols) + "|"
    body = []
    for r in rows:
        cells = []
        for key, _, fmt in cols:
            v = r.get(key)
            if v is None or (isinstance(v, float) and math.isnan(v)):
                cells.append("—")
            elif isinstance(v, str):
                cells.append(v)
            else:
                cells.append(format(v, fmt))
        body.append("| " + " | ".join(cells) + " |")
    return "\n".join([head, sep, *body])


def _write_csv(rows: list[dict], path: Path, columns: list[str] | None = None) -> None:
    """Write ``rows`` as CSV; with no rows, the header of ``columns`` alone (a declared output
    always exists, so a study without the data still has the file, saying it is empty)."""
    import pandas as pd

    from arcmax.io import write_text

    frame = pd.DataFrame(rows, columns=columns) if columns else pd.DataFrame(rows)
    write_text(frame.to_csv(index=False, float_format="%.12g"), path)


def _save_png(fig, path: Path) -> None:
    """Save a findings figure atomically, with the pipeline's reproducible PNG metadata."""
    from arcmax.io import atomic_output
    from arcmax.plots import PNG_METADATA

    with atomic_output(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110, metadata=PNG_METADATA)


_APPROX_COLUMNS = ["model", "n", "v0", "p", "beta", "theta_max_deg", "approx_deg", "error_deg"]
_RANGE_COLUMNS = ["model", "p", "beta", "arc", "range"]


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


def _asymptotics_figure(data: dict, laws: list[dict], path: Path, plt) -> None:
    """The strong-drag figure: ``90° - theta*`` on log axes for the exponents whose optimum
    goes to the vertical (``p < 2``; dots the engine where it resolves ``delta*``, lines the
    near-vertical law), and ``theta*`` itself for ``p >= 2`` (dots the engine, lines the
    fitted law of :func:`arcmax.science.asymptotics.strong_drag_law`, dashed its limit
    ``theta_inf`` for ``p > 2``)."""
    fig, (low, high) = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    for k, (p, law) in enumerate(zip(ASYMPTOTIC_P, laws, strict=True)):
        d, colour = data[p], f"C{k}"
        if p < 2:
            delta = 90.0 - d["theta_deg"]
            ok = delta > 10 * d["uncertainty_deg"]
            low.loglog(d["beta"][ok], delta[ok], "o", ms=3, color=colour, label=f"p = {p:g}")
            nv = np.isfinite(d["nv_delta_deg"])
            if nv.any():
                low.loglog(d["beta"][nv], d["nv_delta_deg"][nv], "-", color=colour, lw=1)
            continue
        high.semilogx(d["beta"], d["theta_deg"], "o", ms=3, color=colour, label=f"p = {p:g}")
        beta = np.geomspace(d["beta"].min(), d["beta"].max(), 200)
        if "k" in law:  # p = 2
            fitted = 90.0 - np.degrees(np.exp(law["b"] - law["k"] * np.log(beta)))
        else:  # p > 2
            fitted = law["theta_inf_deg"] - law["A"] * beta ** (-law["gamma"])
            high.axhline(law["theta_inf_fixed_deg"], color=colour, ls="--", lw=0.8)
        high.semilogx(beta, fitted, "-", color=colour, lw=1)
    low.axhline(1e-7, color="0.5", ls=":", lw=1)
    low.annotate("engine resolution (~1e-7°)", (0.6, 1.3e-7), color="0.4", fontsize=8)
    low.set(
        xlabel="β",
        ylabel="90° − θ* (deg)",
        ylim=(1e-12, 100),
        title="p < 2: θ* → 90° (dots engine, lines near-vertical law)",
    )
    low.legend(fontsize=8, loc="lower left")
    high.axhline(90.0, color="0.5", ls=":", lw=1)
    high.set(
        xlabel="β",
        ylabel="θ* (deg)",
        title="p ≥ 2: dots engine, lines fitted law, dashed its limit",
    )
    high.legend(fontsize=8, loc="center right")
    _save_png(fig, path)
    plt.close(fig)


def asymptotics_section(out: Path, plt) -> str:
    """The strong-drag laws per p, a table and a figure."""
    from arcmax.science import asymptotics as asy

    laws = []
    data = asy.law_data_many(
        {p: _BETAS_FAST if p < 1 else (_BETAS_MID if p < 2 else _BETAS_SLOW) for p in ASYMPTOTIC_P}
    )
    for p in ASYMPTOTIC_P:
        d = data[p]
        if p < 2:
            sel = np.isfinite(d["E"]) & (d["E"] < math.log(asy.NEAR_VERTICAL_MAX_RAD))
            if sel.sum() < 4:
                laws.append({"p": p, "regime": "too few points in the asymptotic regime"})
                continue
            law = asy.strong_drag_law(p, d["beta"][sel], d["theta_deg"][sel], d["E"][sel])
        else:
            law = asy.strong_drag_law(p, d["beta"], d["theta_deg"])
        resolved = d["uncertainty_deg"] * 10 < 90 - d["theta_deg"]
        law["last_resolved_beta"] = float(d["beta"][resolved].max()) if resolved.any() else None
        laws.append(law)
    _write_csv(laws, out / "asymptotics.csv")
    _asymptotics_figure(data, laws, out / "asymptotics.png", plt)

    def law_text(r):
        if "a" in r:
            return (
                f"ln δ* = {r['b']:.3f}(±{r['b_err']:.3f}) − {r['a']:.4f}(±{r['a_err']:.4f})"
                f" β^{r['gamma']:.4f}(±{r['gamma_err']:.4f}); theory γ = 2/p − 1 = "
                f"{r['gamma_theory']:.4f}"
            )
        if "k" in r:
            return (
                f"δ* = e^{r['b']:.3f}(±{r['b_err']:.3f}) β^−{r['k']:.4f}(±{r['k_err']:.4f})"
                " (radians) over the betas; the local slope still rises at their end"
            )
        if "theta_inf_deg" in r:
            return (
                f"θ* → {r['theta_inf_fixed_deg']:.3f}(±{r['theta_inf_fixed_deg_err']:.3f})° "
                f"(fitted with the theory's γ = 1 − 2/p = {r['gamma_theory']:.3f}); over the "
                f"betas: θ* = {r['theta_inf_deg']:.3f}(±{r['theta_inf_deg_err']:.3f})° − "
                f"{r['A']:.3f}(±{r['A_err']:.3f}) β^−{r['gamma']:.3f}(±{r['gamma_err']:.3f})"
            )
        return r.get("regime", "")  # pragma: no cover

    rows = [
        {
            "p": r["p"],
            "regime": r.get("regime", ""),
            "law": law_text(r),
            "window": f"{r.get('beta_min', math.nan):.3g}–{r.get('beta_max', math.nan):.3g}",
            "resolved": r.get("last_resolved_beta"),
        }
        for r in laws
    ]
    text = [
        "### Strong drag",
        "",
        "δ* = 90° − θ*. For p < 2 the optimum goes to the vertical: near it, "
        "L(90° − δ) − L(90°) = δ²[U² ln(1/δ) + C(β)] with the apex speed U² = (1+β)^(−2/p) "
        "(closed form), so δ* = exp(C (1+β)^(2/p) − 1/2), with C read off the engine's L "
        "a few thousandths of a radian from the vertical. That law carries θ* beyond the "
        "engine's resolution (δ* ≲ 1e-7°), where the maximum is flatter than double "
        "precision. For p = 2 δ* falls as a power of β; for p > 2 θ* tends to a limit below "
        "90°. Fitted on the window shown; ± is the larger of the standard error and the "
        "change when the lower half of the window is dropped; 'resolved' is the largest β "
        "of the window at which the engine still resolves δ* (10× its uncertainty).",
        "",
        _table_md(
            rows,
            [
                ("p", "p", "g"),
                ("regime", "regime", "s"),
                ("law", "law", "s"),
                ("window", "β window", "s"),
                ("resolved", "resolved to β", ".3g"),
            ],
        ),
        "",
        "![strong drag](asymptotics.png)",
        "",
        limit_markdown(asy.limit_table(), {r["p"]: r for r in laws}),
    ]
    return "\n".join(text)


def limit_markdown(limits: list[dict], laws: dict[float, dict]) -> str:
    """The ``p > 2`` limit solved (:mod:`arcmax.core.limit`) beside the fitted law."""
    rows = []
    for r in limits:
        law = laws.get(r["p"], {})
        fitted = (
            f"{law['theta_inf_fixed_deg']:.3f} ± {law['theta_inf_fixed_deg_err']:.3f}"
            if "theta_inf_fixed_deg" in law
            else "–"
        )
        rows.append(
            {
                "p": r["p"],
                "theta": f"{r['theta_inf_deg']:.7f} ± {max(r['theta_inf_err_deg'], 1e-9):.0e}",
                "length": f"{r['arc_length_inf']:.12f}",
                "fitted": fitted,
                "a": f"{r['theta_coeff_deg']:.4f}",
                "b": f"{r['length_coeff']:.4f}",
            }
        )
    text = [
        "#### The limit for p > 2, solved",
        "",
        "The flight from infinite launch speed, in units of the terminal speed "
        "(v_t = β^(−1/p) v0, lengths v_t²/g): u^(−p) = p ∫ cosh^p from the launch direction, "
        "integrable at the launch for p > 2. θ∞ is the root of dL∞/dθ (± the change when the "
        "difference step is halved); L∞ to ~1e-14 (DOP853 started at a finite speed V with "
        "the straight line V^(2−p)/(p−2) added agrees to 3e-13). At finite β the flight "
        "lacks that line, s = β^−(1−2/p)/(p−2), and the last s·sin θ of height of its fall, "
        "so θ*(β) = θ∞ + a β^−(1−2/p) and L* β^(2/p) = L∞ + b β^−(1−2/p), to first order; "
        "the engine's θ* at β = 1e4–1e6 approaches θ∞ with that a (within 1% at 1e6 for "
        "p ≥ 3). The fitted θ∞ is the strong-drag law above.",
        "",
        _table_md(
            rows,
            [
                ("p", "p", "g"),
                ("theta", "θ∞ (deg)", "s"),
                ("length", "L∞ (v_t²/g)", "s"),
                ("fitted", "fitted θ∞ (deg)", "s"),
                ("a", "a (deg)", "s"),
                ("b", "b", "s"),
            ],
        ),
    ]
    return "\n".join(text)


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


def markdown_to_rst(md: str) -> str:
    """The small subset of Markdown used here (headings, tables, images) as reST."""
    out = io.StringIO()
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            title = line.lstrip("# ").strip()
            out.write(f"{title}\n{'=~-^'[min(level - 2, 3)] * max(len(title), 4)}\n")
        elif line.startswith("!["):
            path = line[line.index("(") + 1 : line.index(")")]
            out.write(f".. image:: {path}\n")
        elif line.startswith("|"):
            table = []
            while i < len(lines) and lines[i].startswith("|"):
                if not set(lines[i]) <= set("|-: "):
                    table.append([c.strip() for c in lines[i].strip("|").split("|")])
                i += 1
            out.write(".. list-table::\n   :header-rows: 1\n\n")
            for row in table:
                for j, cell in enumerate(row):
                    out.write(("   * - " if j == 0 else "     - ") + (cell or "..") + "\n")
            out.write("\n")
            continue
        else:
            out.write(line.replace("**", "**").replace("`", "``") + "\n")
        i += 1
    return out.getvalue()


def main(argv: list[str] | None = None) -> int:
    """``python -m arcmax.science.findings --readme``: print the README's weak-drag block."""
    import sys

    if argv is None:
        argv = sys.argv[1:]
    if argv != ["--readme"]:
        print("usage: python -m arcmax.science.findings --readme", file=sys.stderr)
        return 2
    print(weak_drag_markdown())
    return 0


#: The general results' files, as :func:`build_general` writes them; ``general.md`` last.
GENERAL_FILES = (
    "weak_drag.csv",
    "critical_exponents.csv",
    "asymptotics.csv",
    "convergence.csv",
    "degrees_needed.csv",
    "weak_drag_c1.png",
    "asymptotics.png",
    "convergence.png",
    "general.md",
)
#: The study's own files, as :func:`build_findings` writes them.
STUDY_FILES = ("approx_errors.csv", "range.csv", "findings.md", "findings.rst")


def build_general(out_dir: str | Path) -> str:
    """Compute the general results (weak drag, strong drag, fit convergence) into ``out_dir``.

    Writes the files of :data:`GENERAL_FILES` and returns the text of ``general.md``.  They
    depend on arcmax's code and the module's inputs alone (:func:`general_key`), never on a
    study.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from arcmax.io import write_text

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with plt.rc_context({"svg.hashsalt": "arcmax", "font.size": 9}):
        weak, _ = weak_drag_section(out, plt)
        strong = asymptotics_section(out, plt)
        conv = convergence_section(out, plt)
    text = "\n".join([weak, "", strong, "", conv, ""])
    write_text(text, out / "general.md")
    return text


def general_key() -> str:
    """The key of the general results: arcmax's version and a hash of what they depend on.

    The hash covers the source of the ``arcmax`` package (every ``.py`` and ``.json`` file
    under it, so that an edited engine in a development install gets a new key even at the
    same version) and the inputs of the tables: :data:`WEAK_DRAG_P`, :data:`ASYMPTOTIC_P`,
    the strong-drag betas and the convergence cases.  Returns ``"<version>-<12 hex digits>"``,
    a plain folder name.
    """
    import hashlib
    import re

    from arcmax import __version__
    from arcmax.science import convergence as cv

    digest = hashlib.sha256()
    package = Path(__file__).resolve().parents[1]
    for path in sorted(package.rglob("*")):
        if path.suffix in (".py", ".json") and "__pycache__" not in path.parts:
            digest.update(path.relative_to(package).as_posix().encode())
            digest.update(path.read_bytes())
    inputs = (
        WEAK_DRAG_P,
        ASYMPTOTIC_P,
        _BETAS_FAST.tolist(),
        _BETAS_MID.tolist(),
        _BETAS_SLOW.tolist(),
        repr(cv.DEFAULT_CASES),
        cv.PAPER_GRID_RAD.tolist(),
    )
    digest.update(repr(inputs).encode())
    version = re.sub(r"[^A-Za-z0-9._-]", "_", __version__)
    return f"{version}-{digest.hexdigest()[:12]}"


#: The file that marks a complete cache folder: written last, before the folder is renamed.
_CACHE_MANIFEST = "manifest.json"


def cached_general(out_dir: str | Path, cache_root: str | Path) -> tuple[str, bool]:
    """The general results in ``out_dir``, computed once per :func:`general_key`.

    Parameters
    ----------
    out_dir : path
        Folder to receive the files of :data:`GENERAL_FILES` (a study's ``findings/``).
    cache_root : path
        Folder of the cache; the results of a key live in ``cache_root/<key>/``.

    Returns
    -------
    text : str
        The text of ``general.md``.
    reused : bool
        True if the key's folder was complete and only copied; False if this call computed
        it.

    Notes
    -----
    A complete cache folder holds every file of :data:`GENERAL_FILES` and ``manifest.json``
    (key, version, file sizes).  A missing or incomplete one is computed in a temporary
    folder beside it and renamed into place in one step; when another process has put a
    complete folder there first, its files are used and the temporary one is removed.  The
    copies are byte for byte the cached files.
    """
    import json
    import os
    import shutil
    import tempfile

    from arcmax import __version__
    from arcmax.io import atomic_output, current_umask

    key = general_key()
    root = Path(cache_root)
    final = root / key
    reused = _complete(final)
    if not reused:
        root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{key}.", dir=root))
        try:
            build_general(tmp)
            manifest = {
                "key": key,
                "arcmax_version": __version__,
                "files": {name: (tmp / name).stat().st_size for name in GENERAL_FILES},
            }
            (tmp / _CACHE_MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n")
            os.chmod(tmp, 0o777 & ~current_umask())  # mkdtemp makes it private
            if final.exists() and not _complete(final):  # a broken folder: set it aside
                shutil.rmtree(final, ignore_errors=True)
            try:
                os.rename(tmp, final)
            except OSError:  # another process was first: its folder is complete, keep it
                if not _complete(final):
                    raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name in GENERAL_FILES:
        with atomic_output(out / name) as part:
            shutil.copyfile(final / name, part)
    return (final / "general.md").read_text(encoding="utf-8"), reused


def _complete(folder: Path) -> bool:
    """Whether ``folder`` is a complete cache folder: its manifest and every file, of the
    sizes the manifest records."""
    import json

    try:
        files = json.loads((folder / _CACHE_MANIFEST).read_text())["files"]
        return set(files) == set(GENERAL_FILES) and all(
            (folder / name).stat().st_size == size for name, size in files.items()
        )
    except (OSError, ValueError, KeyError, TypeError):
        return False


def build_findings(
    maxima, out_dir: str | Path, study: str = "", general: str | None = None
) -> str:
    """Write the Findings section and the study's tables into ``out_dir``; return the text.

    Parameters
    ----------
    maxima : pandas.DataFrame or None
        The study's maxima table (``model``, ``p``, ``beta``, ``theta_max_deg``, optionally
        ``range_theta_max_deg``); None if it has none.
    out_dir : path
        Folder for ``findings.md``, ``findings.rst`` and the study's CSV tables.
    study : str
        The study's name, for the heading.
    general : str, optional
        The text of the general results (``general.md``), already in ``out_dir`` with their
        tables and figures (:func:`cached_general`); computed there by :func:`build_general`
        when not given.
    """
    from arcmax.io import write_text

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if general is None:
        general = build_general(out)
    parts = [
        f"## Findings{': ' + study if study else ''}",
        "",
        "Generated from this study's maxima and the engine "
        "(`arcmax.science.findings`); every number below is computed, none typed in. The "
        "first three parts (weak drag, strong drag, fit convergence) do not depend on the "
        "study: they are computed once per arcmax version and shared by every study.",
        "",
        general,
        range_section(out, maxima),
        "",
        approx_section(out, maxima),
        "",
    ]
    md = "\n".join(parts)
    write_text(md, out / "findings.md")
    write_text(markdown_to_rst(md), out / "findings.rst")
    return md


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
