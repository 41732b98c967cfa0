"""The columns of the Findings tables (``results/<study>/findings/*.csv``): summary numbers of
the science notes rather than quantities of a flight, each with its unit and meaning."""

from __future__ import annotations

from arcmax.data.column_type import Column, column_table

#: Every column of the Findings tables (``findings/*.csv``): summary numbers of the science
#: notes, each with its unit and meaning.
FINDINGS: dict[str, Column] = column_table(
    Column(
        "n",
        "double",
        "1/s for linear, 1/m for quadratic, m^(1-p) s^(p-2) in general",
        "drag strength in F/m = -n |v|^(p-1) v",
    ),
    Column("v0", "double", "m/s", "launch speed"),
    Column("p", "double", "-", "velocity exponent of the drag F/m = -n |v|^(p-1) v"),
    Column("beta", "double", "-", "drag number n v0^p / g"),
    Column("model", "string", "-", "drag model"),
    Column("theta0_deg", "double", "degrees", "vacuum optimum theta0"),
    Column(
        "c1_deg",
        "double",
        "degrees",
        "weak-drag slope c1 of theta* = theta0 + c1 beta + c2 beta^2, perturbative",
    ),
    Column(
        "c1_fd_deg",
        "double",
        "degrees",
        "c1 from Richardson-extrapolated differences of the engine's theta*",
    ),
    Column("c1_fd_error_deg", "double", "degrees", "error bound of c1_fd_deg"),
    Column(
        "c2_deg",
        "double",
        "degrees",
        "weak-drag curvature c2, from the engine by Richardson extrapolation",
    ),
    Column("c2_error_deg", "double", "degrees", "error bound of c2_deg"),
    Column("p_c", "double", "-", "critical exponent: c1 changes sign there"),
    Column("c1_at_p_c_deg", "double", "degrees", "c1 at p_c (zero to the root's precision)"),
    Column("beta_min", "double", "-", "smallest drag number of the strong-drag fit"),
    Column("beta_max", "double", "-", "largest drag number of the strong-drag fit"),
    Column("regime", "string", "-", "the strong-drag law fitted"),
    Column("gamma_theory", "double", "-", "the law's exponent gamma from the asymptotic argument"),
    Column("a", "double", "-", "coefficient a of ln(delta*) = b - a beta^gamma"),
    Column("a_err", "double", "-", "uncertainty of a"),
    Column(
        "b",
        "double",
        "-",
        "constant b of ln(delta*) = b - a beta^gamma, or of delta* = e^b beta^-k",
    ),
    Column("b_err", "double", "-", "uncertainty of b"),
    Column("gamma", "double", "-", "fitted exponent gamma"),
    Column("gamma_err", "double", "-", "uncertainty of gamma"),
    Column(
        "last_resolved_beta",
        "double",
        "-",
        "largest beta at which the engine still resolves 90 - theta*",
    ),
    Column(
        "k",
        "double",
        "-",
        "exponent k of delta* = e^b beta^-k (p = 2), over the fitted betas (the local slope "
        "still rises at their end)",
    ),
    Column("k_err", "double", "-", "uncertainty of k"),
    Column(
        "theta_inf_deg",
        "double",
        "degrees",
        "theta_inf of the law theta_inf - A beta^-gamma fitted with gamma free (p > 2): the "
        "law over the fitted betas; the limit is theta_inf_fixed_deg",
    ),
    Column("theta_inf_deg_err", "double", "degrees", "uncertainty of theta_inf_deg"),
    Column("A", "double", "degrees", "amplitude A of theta* = theta_inf - A beta^-gamma"),
    Column("A_err", "double", "degrees", "uncertainty of A"),
    Column(
        "theta_inf_fixed_deg",
        "double",
        "degrees",
        "the limit of theta* as beta -> infinity (p > 2): theta_inf - A x - B x^2 fitted "
        "with x = beta^-(1 - 2/p), the theory's exponent",
    ),
    Column(
        "theta_inf_fixed_deg_err",
        "double",
        "degrees",
        "uncertainty of theta_inf_fixed_deg: its fit's, or its distance from theta_inf_deg, "
        "the larger",
    ),
    Column("case", "string", "-", "model and drag number of the fit-convergence case"),
    Column("basis", "string", "-", "polynomial basis of the fit"),
    Column("degree", "int64", "-", "polynomial degree"),
    Column("theta_fit_deg", "double", "degrees", "maximising angle of the fitted polynomial"),
    Column("theta_exact_deg", "double", "degrees", "the engine's refined optimum"),
    Column("error_deg", "double", "degrees", "absolute error of the angle"),
    Column(
        "degree_for_0.1_deg",
        "int64",
        "-",
        "lowest degree whose fit maximum is within 0.1 degrees",
    ),
    Column(
        "degree_for_0.01_deg",
        "int64",
        "-",
        "lowest degree whose fit maximum is within 0.01 degrees",
    ),
    Column(
        "degree_for_0.001_deg",
        "int64",
        "-",
        "lowest degree whose fit maximum is within 0.001 degrees",
    ),
    Column("theta_max_deg", "double", "degrees", "the engine's refined arc-length optimum"),
    Column("approx_deg", "double", "degrees", "approx_theta_max(p, beta)"),
    Column("arc", "double", "degrees", "arc-length optimum theta*_arc"),
    Column("range", "double", "degrees", "range optimum theta*_range"),
)
