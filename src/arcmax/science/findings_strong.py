# ruff: noqa: RUF001 - the report text uses Unicode math symbols on purpose
"""The Findings' strong-drag part: the law of theta* per exponent as beta grows (fitted by
:func:`arcmax.science.asymptotics.strong_drag_law`), its figure, and for p > 2 the limit
solved (:mod:`arcmax.core.limit`) beside the fitted one."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from arcmax.science.findings_format import _save_png, _table_md, _write_csv

#: The exponents of the strong-drag table, and the beta windows of their fits.
ASYMPTOTIC_P = (0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0)
#: The beta sample for the strong-drag fits, per regime.
_BETAS_FAST = np.geomspace(0.5, 20.0, 30)  # p < 1: theta* reaches 90 within a few units
_BETAS_MID = np.geomspace(5.0, 1e6, 30)  # 1 <= p < 2 (the engine's BETA_MAX is 1e6)
_BETAS_SLOW = np.geomspace(10.0, 1e6, 21)  # p >= 2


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

    rows = [
        {
            "p": r["p"],
            "regime": r.get("regime", ""),
            "law": _law_text(r),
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


def _law_text(r: dict) -> str:
    """A fitted law in words, with its constants and their uncertainties."""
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
