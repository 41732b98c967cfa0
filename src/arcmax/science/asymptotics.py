r"""Strong drag: where the optimum goes as ``beta -> infinity``, and how fast.

Units ``v0 = g = 1``; ``delta = 90 deg - theta``; ``delta* = 90 deg - theta*``.

The near-vertical law (derived in ``docs/explanation/derivations.md``): with the apex speed
``U_a = (1 + beta)^(-1/p)`` in closed form,

.. math:: L(\tfrac{\pi}{2} - \delta) - L(\tfrac{\pi}{2})
    = \delta^2\left[U_a^2 \ln\tfrac{1}{\delta} + C(\beta)\right] + O(\delta^4 \ln\delta),

(vacuum: ``U_a = 1``, ``C = ln 2 - 1/2``), and where ``C < 0`` the maximum sits at
``delta* = exp(C(beta) (1 + beta)^(2/p) - 1/2)`` (``delta* << 1``).

``C(beta)`` is read off the engine's ``L`` at ``delta = 1e-5 .. 3e-3`` rad, where the
difference ``L(delta) - L(90)`` is resolved to ~1e-9 of itself (:func:`near_vertical`); the
fitted ``U_a^2`` is checked against the closed form.  The law then gives ``theta*`` where
the maximum is flatter than double precision resolves (``delta*`` below ~1e-7 degrees), and
agrees with the engine's ``theta*`` where both are resolved (the tests).

The rates: for ``p < 2``, ``theta* -> 90`` with ``ln delta* ~ -a beta^gamma``,
``gamma = 2/p - 1``; at ``p = 2``, ``delta*`` falls as a power of beta; for ``p > 2``,
``theta*`` tends to a limit ``theta_inf(p) < 90``, approached as ``beta^-(1 - 2/p)``.

:func:`strong_drag_law` fits these laws, with ``gamma`` free, and reports the constants with
uncertainties (least-squares standard errors, and the change when the lower half of the fit
window is dropped, whichever is larger).

The limit solved
----------------
For ``p > 2`` the limit is itself a flight, from infinite launch speed
(:mod:`arcmax.core.limit`): :func:`limit_table` gives ``theta_inf`` and ``L_inf`` (in
``v_t^2/g``) from it at :data:`LIMIT_P`, to ~1e-10 degrees and ~1e-14 relative (DOP853 from a
finite speed agrees to 3e-13; the finite-``beta`` optimum approaches it with the predicted
coefficient).  Its angle is reached as ``beta^-(1-2/p)``: at finite ``beta`` the flight
lacks the straight line ``s = beta^-(1-2/p)/(p-2)`` from infinite speed and the last
``s sin theta`` of height of the fall, both dependent on the angle through the second.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

#: Offsets from the vertical (radians) at which L is sampled for the near-vertical
#: coefficients: large enough that L(delta) - L(90) ~ delta^2 beta^(-2/p) stays far above L's
#: 1e-15 resolution, small enough that the O(delta^4) terms are tiny (they are fitted too).
NEAR_VERTICAL_DELTAS = np.logspace(-5, -2.5, 12)
#: The near-vertical law is used where it predicts delta* below this (radians, ~1.1 deg)
#: and the engine does not resolve delta* (law_data_many).  Its error in delta*, against the
#: engine where that resolves it (tests): up to 2e-3 relative for p >= 1 (3e-7 at p = 1,
#: beta = 20), but for p < 1, where the drag's |v|^(p-1), singular at the apex, adds terms
#: of order (delta U)^p that the fit does not model, it grows with delta*: at p = 0.5, 5% at
#: delta* = 0.009 deg, 11% at 0.023 deg, 24% at 0.14 deg; at p = 0.75, 1.6% at 0.03 deg.
NEAR_VERTICAL_MAX_RAD = 0.02


#: Exponents of the limit table (p > 2).
LIMIT_P = (2.5, 3.0, 3.5, 4.0)


def limit_table(ps: tuple[float, ...] = LIMIT_P) -> list[dict[str, float]]:
    """``theta_inf(p)`` and ``L_inf(p)`` from the flight at infinite launch speed.

    Returns
    -------
    list of dict
        Per exponent, :func:`arcmax.core.limit.limit_approach`'s entries: ``p``,
        ``theta_inf_deg`` and its uncertainty ``theta_inf_err_deg`` (the change when the
        slope's difference step is halved, ~1e-10 degrees), ``arc_length_inf`` (``v_t^2/g``,
        relative error ~1e-14), and the approach coefficients ``theta_coeff_deg`` and
        ``length_coeff`` of ``beta^-(1-2/p)``.  About 1 s per exponent.
    """
    from arcmax.core.limit import limit_approach

    return [limit_approach(float(p)) for p in ps]


def apex_speed_squared(p: float, beta: float) -> float:
    """``U_a^2 = (1 + beta)^(-2/p)``: horizontal speed at the apex per unit ``delta``, squared."""
    return (1.0 + beta) ** (-2.0 / p)


def near_vertical(p: float, beta: float) -> dict[str, float]:
    """The near-vertical expansion of ``L`` at ``(p, beta)`` from the engine.

    Fits ``(L(pi/2 - delta) - L(pi/2)) / delta^2 = U2 ln(1/delta) + C + delta^2 (e ln(1/delta)
    + f)`` at :data:`NEAR_VERTICAL_DELTAS`, once with ``U2`` free (returned as
    ``u2_fit``, a check of the expansion) and once with ``U2`` at its closed form, which
    gives ``C``.  Returns ``u2_fit``, ``u2`` (closed form), ``C`` and
    ``delta_star_deg = degrees(exp(C / U2 - 1/2))`` (NaN where ``C >= 0``: then 90 degrees is
    a minimum and the maximum is not near the vertical).
    """
    return near_vertical_many([p], [beta])[0]


def near_vertical_many(ps, betas) -> list[dict[str, float]]:
    """:func:`near_vertical` at each pair ``(ps[i], betas[i])``, the engine's arc lengths of
    all pairs in one batch (:func:`arcmax.science.engine_map.arc_length_pairs`)."""
    from arcmax.science.engine_map import arc_length_pairs

    ps, betas = (np.atleast_1d(x).astype(float) for x in np.broadcast_arrays(ps, betas))
    d = NEAR_VERTICAL_DELTAS
    theta = np.concatenate([[np.pi / 2], np.pi / 2 - d])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        arcs = arc_length_pairs(
            np.repeat(ps, theta.size), np.repeat(betas, theta.size), np.tile(theta, ps.size)
        ).reshape(ps.size, theta.size)
    logs = np.log(1.0 / d)
    free = np.stack([logs, np.ones_like(d), d**2 * logs, d**2], axis=1)
    out = []
    for p, beta, arc in zip(ps.tolist(), betas.tolist(), arcs, strict=True):
        y = (arc[1:] - arc[0]) / d**2
        u2_fit = float(np.linalg.lstsq(free, y, rcond=None)[0][0])
        u2 = apex_speed_squared(p, beta)
        c = float(np.linalg.lstsq(free[:, 1:], y - u2 * logs, rcond=None)[0][0])
        delta = math.exp(c / u2 - 0.5) if c < 0 else float("nan")
        out.append({"u2_fit": u2_fit, "u2": u2, "C": c, "delta_star_deg": math.degrees(delta)})
    return out


def _curve_fit(f, x, y, p0, max_steps: int = 200):
    """Least squares ``min_q sum_i (f(x_i, *q) - y_i)^2`` by Levenberg-Marquardt.

    The Jacobian is taken by complex step (``Im f(q + i h e_j) / h``), exact to rounding for
    the analytic laws fitted here, so the iteration runs to the minimum's own rounding (it
    stops at a step below 1e-14 of the parameters, or a decrease of the sum of squares below
    1e-15 of it): tighter than SciPy's ``curve_fit`` (1.5e-8), which it replaces so that the
    Findings job need not import ``scipy.optimize``.  On the Findings' data the two agree
    within 1e-5 of each parameter's standard error, this one's sum of squares no larger (the
    tests).  Returns the parameters and their covariance ``(J^T J)^+ s^2``,
    ``s^2 = sum r^2 / (n - k)``: as ``curve_fit`` without weights.

    Raises
    ------
    RuntimeError
        Without convergence in ``max_steps`` steps.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    q = np.asarray(p0, dtype=float).copy()
    h = 1e-30

    def jacobian(q):
        cols = []
        for j in range(q.size):
            qc = q.astype(complex)
            qc[j] += 1j * h
            cols.append(np.imag(f(x, *qc)) / h)
        return np.stack(cols, axis=1)

    r = f(x, *q) - y
    cost, damping = float(r @ r), 1e-3
    for _ in range(max_steps):
        jac = jacobian(q)
        normal, grad = jac.T @ jac, jac.T @ r
        while True:
            step = np.linalg.solve(normal + damping * np.diag(np.diag(normal)), -grad)
            with np.errstate(over="ignore", invalid="ignore"):  # a step too far: refused below
                trial_r = f(x, *(q + step)) - y
                trial = float(trial_r @ trial_r)
            if np.isfinite(trial) and trial <= cost:
                break
            damping *= 10.0
            if damping > 1e20:  # no step decreases the sum of squares: at its minimum
                step = np.zeros_like(q)
                break
        if not step.any():
            break
        q, r = q + step, trial_r
        small = np.all(np.abs(step) <= 1e-14 * np.abs(q))
        stalled = cost - trial <= 1e-15 * cost  # the sum of squares at its rounding level
        cost, damping = trial, max(damping / 10.0, 1e-12)
        if small or stalled:
            break
    else:
        raise RuntimeError(f"least squares: no convergence in {max_steps} steps")
    jac = jacobian(q)
    dof = max(x.size - q.size, 1)
    return q, np.linalg.pinv(jac.T @ jac) * cost / dof


def _stretched(b, a, c, g):
    """``ln delta* = c - a beta^g``: the law for ``p < 2``."""
    return c - a * b**g


def _to_limit(b, t_inf, a, g):
    """``theta* = theta_inf - a beta^-g``: the law for ``p > 2``."""
    return t_inf - a * b ** (-g)


def _fit_with_error(f, x, y, p0, drop_half=True):
    """A least-squares fit (:func:`_curve_fit`) with an uncertainty: the larger of the
    standard error and the change when the lower half of the points is dropped."""
    popt, pcov = _curve_fit(f, x, y, p0)
    err = np.sqrt(np.abs(np.diag(pcov)))
    if drop_half and len(x) >= 8:
        half = len(x) // 2
        popt2, _ = _curve_fit(f, x[half:], y[half:], popt)
        err = np.maximum(err, np.abs(popt2 - popt))
    return popt, err


def strong_drag_law(p: float, betas: np.ndarray, theta_deg: np.ndarray, exponent=None):
    """Fit the strong-drag law for exponent ``p`` to ``theta*`` (degrees) at ``betas``.

    Parameters
    ----------
    p : float
        Drag exponent.
    betas, theta_deg : numpy.ndarray
        Drag numbers (ascending) and ``theta*`` in degrees: the engine's where resolved, or
        the near-vertical law's beyond (see :func:`law_data`).
    exponent : array_like, optional
        ``E = ln(delta*)`` at ``betas`` (radians inside the log).  Used for ``p < 2``, where
        ``delta*`` spans many decades.

    Returns
    -------
    dict
        ``regime`` ("to 90, ln delta* = b - a beta^gamma", "to 90, power law", "limit below
        90"), ``gamma_theory``, and the fitted constants with ``*_err``: for ``p < 2`` ``a``,
        ``b``, ``gamma``; for ``p = 2`` ``k`` and ``b`` in ``ln delta* = b - k ln beta``; for
        ``p > 2`` ``theta_inf_deg``, ``A``, ``gamma`` in ``theta* = theta_inf - A beta^-gamma``.
    """
    betas = np.asarray(betas, dtype=float)
    theta_deg = np.asarray(theta_deg, dtype=float)
    out: dict[str, float | str] = {"p": float(p), "beta_min": float(betas.min())}
    out["beta_max"] = float(betas.max())
    if p < 2.0:
        e = np.asarray(exponent, dtype=float)
        out["regime"] = "theta* -> 90: ln(delta*) = b - a beta^gamma"
        out["gamma_theory"] = 2.0 / p - 1.0

        g0 = 2.0 / p - 1.0
        a0 = (e[0] - e[-1]) / (betas[-1] ** g0 - betas[0] ** g0)
        popt, err = _fit_with_error(_stretched, betas, e, [a0, e[0] + a0 * betas[0] ** g0, g0])
        for k, name in enumerate(("a", "b", "gamma")):
            out[name], out[name + "_err"] = float(popt[k]), float(err[k])
    elif p == 2.0:
        out["regime"] = "theta* -> 90 as a power law: delta* = e^b beta^-k"
        out["gamma_theory"] = float("nan")
        e = np.log(np.radians(90.0 - theta_deg))
        popt, err = _fit_with_error(lambda b, k, c: c - k * np.log(b), betas, e, [0.2, 0.0])
        out["k"], out["k_err"] = float(popt[0]), float(err[0])
        out["b"], out["b_err"] = float(popt[1]), float(err[1])
    else:
        out["regime"] = "limit below 90: theta* = theta_inf - A beta^-gamma"
        out["gamma_theory"] = 1.0 - 2.0 / p

        popt, err = _fit_with_error(
            _to_limit, betas, theta_deg, [theta_deg[-1] + 5.0, 30.0, 1 - 2 / p]
        )
        for k, name in enumerate(("theta_inf_deg", "A", "gamma")):
            out[name], out[name + "_err"] = float(popt[k]), float(err[k])
        # With the theory's exponent and its next order: theta_inf - A x - B x^2, x = beta^-g.
        g = 1.0 - 2.0 / p
        x = betas ** (-g)
        fixed, ferr = _fit_with_error(
            lambda xx, t, a, b: t - a * xx - b * xx**2, x, theta_deg, [popt[0], popt[1], 0.0]
        )
        # The limit is this fit's: the exponent is the theory's, where the free fit trades
        # it against theta_inf over betas that end at 1e6, 0.07 deg short of the limit at
        # p = 3 (an independent reference to beta = 1e14 puts it 0.042 deg above the free
        # fit's theta_inf, outside that fit's error).  Its uncertainty covers both fits.
        out["theta_inf_fixed_deg"] = float(fixed[0])
        out["theta_inf_fixed_deg_err"] = float(max(ferr[0], abs(fixed[0] - popt[0])))
        out["theta_inf_deg_err"] = float(
            max(out["theta_inf_deg_err"], ferr[0], abs(fixed[0] - popt[0]))
        )
    return out


def law_data(p: float, betas: np.ndarray) -> dict[str, np.ndarray]:
    """``theta*`` at ``betas`` for the law fits, with where each value comes from.

    The engine's ``theta*`` and, where the near-vertical law applies (``delta*`` below
    :data:`NEAR_VERTICAL_MAX_RAD`), also the law's ``delta*`` and ``E = ln delta*``; these
    extend past the engine's resolution.  :func:`law_data_many` of one exponent.
    """
    return law_data_many({p: betas})[p]


def law_data_many(betas_by_p: dict[float, np.ndarray]) -> dict[float, dict[str, np.ndarray]]:
    """:func:`law_data` for each exponent ``p`` and its betas, the engine's optima and
    near-vertical arcs of all of them in one batch each (sorted by beta within each p)."""
    from arcmax.science.engine_map import optima_pairs

    sorted_betas = {p: np.sort(np.asarray(b, dtype=float)) for p, b in betas_by_p.items()}
    ps = np.concatenate([np.full(b.size, p, dtype=float) for p, b in sorted_betas.items()])
    betas = np.concatenate(list(sorted_betas.values()))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        best = optima_pairs(ps, betas)
    laws = near_vertical_many(ps, betas)
    out, start = {}, 0
    for p, b in sorted_betas.items():
        part = slice(start, start + b.size)
        start += b.size
        delta = np.array([law["delta_star_deg"] for law in laws[part]])
        # ln(delta*) from the engine where it resolves delta* (to 1e-3 relative), from the
        # law beyond: for p < 1 the law is 5-25% off at delta* of 0.01-0.1 deg (see
        # NEAR_VERTICAL_MAX_RAD), which the fits of ln(delta*) would have taken in.
        engine = 90.0 - best["theta_max_deg"][part]
        resolved = engine > 1e3 * best["theta_max_uncertainty_deg"][part]
        with np.errstate(invalid="ignore", divide="ignore"):
            e = np.where(delta > 0, np.log(np.radians(delta)), np.nan)
            e = np.where(resolved & (engine > 0), np.log(np.radians(engine)), e)
        out[p] = {
            "beta": b,
            "theta_deg": best["theta_max_deg"][part],
            "uncertainty_deg": best["theta_max_uncertainty_deg"][part],
            "nv_delta_deg": delta,
            "E": e,
        }
    return out
