"""Engine benchmark: angles per second against a per-angle ``solve_ivp`` baseline.

Run as ``uv run python benchmarks/engine.py``.  For each model (n = v0 = g = 1; ``power`` at
p = 1.5, 0.5 and 3) it measures, in one run on this machine:

- the engine's rate on a sweep of 20,000 angles from 0.5 to 90 degrees (best of 3);
- the baseline a careful user would write: one ``scipy.integrate.solve_ivp(method="DOP853",
  rtol=1e-10, atol=1e-12)`` per angle with a landing event and the arc length as an extra
  state, timed on 200 of those angles;
- the largest relative error in arc length, flight time and range of both, against the
  reference: DOP853 at ``rtol=1e-13`` with flight-scaled absolute tolerances
  (``tests/references/dop853_reference.py``), on the same 200 angles.

It also measures the batched entry point :func:`arcmax.engine.dimensionless_flights` on
100 log-spaced drag numbers (1e-3 to 1e3) x 180 angles per model (pairs per second), and the
sweep rate under strong drag (beta = 1e3 and 1e6).

It prints a table and writes ``benchmarks/engine.json``, whose ``provenance`` block
(``benchmarks/provenance.py``) gives the commit, the machine, its load and the command: the
speeds are this machine's at this load, the ratios are what carries over.  ``--small``
runs every measurement on a tenth of the sizes, once, and writes nothing (a smoke run for a
busy machine).
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import arcmax
from arcmax.engine import dimensionless_flights

# The DOP853 oracle is test code, not part of the package: import it from the tests.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from provenance import provenance
from references.dop853_reference import reference_sweep

CASES = [
    ("vacuum", None),
    ("linear", None),
    ("quadratic", None),
    ("power", 1.5),
    ("power", 0.5),
    ("power", 3.0),
]
SWEEP_SIZE = 20_000
BASELINE_SIZE = 200
KEYS = ("arc_length", "flight_time", "range")


def baseline(model: str, theta: np.ndarray, p: float | None) -> dict[str, np.ndarray]:
    """One DOP853 solve per angle at rtol 1e-10, atol 1e-12 (v0 = g = n = 1)."""
    n = 0.0 if model == "vacuum" else 1.0
    exponent = {"vacuum": 1.0, "linear": 1.0, "quadratic": 2.0}.get(model, p)

    def rhs(_t, y):
        speed = np.hypot(y[2], y[3])
        drag = n * speed ** (exponent - 1.0)
        return [y[2], y[3], -drag * y[2], -1.0 - drag * y[3], speed]

    def land(_t, y):
        return y[1]

    land.terminal, land.direction = True, -1.0
    out = {key: np.empty(len(theta)) for key in KEYS}
    for i, t in enumerate(theta):
        sol = solve_ivp(
            rhs,
            (0.0, 10.0),
            [0.0, 0.0, np.cos(t), np.sin(t), 0.0],
            method="DOP853",
            rtol=1e-10,
            atol=1e-12,
            events=land,
        )
        state = sol.y_events[0][0]
        out["arc_length"][i], out["flight_time"][i], out["range"][i] = (
            state[4],
            sol.t_events[0][0],
            state[0],
        )
    return out


def max_rel_error(got, ref) -> float:
    """Largest relative error over KEYS; range at 90 deg is compared absolutely."""
    worst = 0.0
    for key in KEYS:
        g, r = np.asarray(got[key]), np.asarray(ref[key])
        scale = np.where(np.abs(r) > 1e-9, np.abs(r), 1.0)
        worst = max(worst, float(np.max(np.abs(g - r) / scale)))
    return worst


def best_time(call, repeats: int) -> float:
    """Best wall time of ``repeats`` calls."""
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        best = min(best, time.perf_counter() - start)
    return best


def pair_rates(repeats: int, betas: int) -> list[dict]:
    """Pairs per second of ``dimensionless_flights`` on (beta, theta) grids of 180 angles."""
    angles = np.radians(np.arange(0.5, 90.01, 0.5))
    beta = np.repeat(np.logspace(-3, 3, betas), angles.size)
    theta = np.tile(angles, betas)
    rows = []
    for model, p in CASES[1:]:
        exponent = {"linear": 1.0, "quadratic": 2.0}.get(model, p)
        elapsed = best_time(partial(dimensionless_flights, model, exponent, beta, theta), repeats)
        rows.append(
            {"model": model, "p": p, "pairs": beta.size, "pairs_per_s": beta.size / elapsed}
        )
    return rows


def strong_drag_rates(theta: np.ndarray, repeats: int) -> list[dict]:
    """Sweep rates at beta = 1e3 and 1e6 (n = beta, v0 = g = 1)."""
    rows = []
    for model, p in CASES[1:]:
        for beta in (1e3, 1e6):
            elapsed = best_time(partial(arcmax.sweep, model, theta, n=beta, p=p), repeats)
            rows.append(
                {"model": model, "p": p, "beta": beta, "angles_per_s": theta.size / elapsed}
            )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--small", action="store_true", help="a tenth of the sizes, no record")
    args = parser.parse_args()
    size, base_size, repeats = SWEEP_SIZE, BASELINE_SIZE, 3
    if args.small:
        size, base_size, repeats = SWEEP_SIZE // 10, BASELINE_SIZE // 10, 1
    started = provenance()
    theta = np.radians(np.linspace(0.5, 90.0, size))
    subset = theta[:: size // base_size][:base_size]
    rows = []
    for model, p in CASES:
        n = 0.0 if model == "vacuum" else 1.0
        arcmax.sweep(model, theta[:100], n=n, p=p)  # warm caches and imports
        best = best_time(partial(arcmax.sweep, model, theta, n=n, p=p), repeats)
        engine_rate = size / best
        start = time.perf_counter()
        base = baseline(model, subset, p)
        base_rate = base_size / (time.perf_counter() - start)
        ref = reference_sweep(model, subset, n=n, p=p, rtol=1e-13, atol=1e-15)
        mine = arcmax.sweep(model, subset, n=n, p=p)
        rows.append(
            {
                "model": model,
                "p": p,
                "engine_angles_per_s": engine_rate,
                "baseline_angles_per_s": base_rate,
                "speedup": engine_rate / base_rate,
                "engine_max_rel_error": max_rel_error(mine, ref),
                "baseline_max_rel_error": max_rel_error(base, ref),
            }
        )
    header = (
        f"{'model':<10} {'engine/s':>12} {'baseline/s':>11} {'speedup':>9}"
        f" {'engine err':>11} {'baseline err':>12}"
    )
    print(header)
    print("-" * len(header))
    for r in rows:
        name = r["model"] if r["p"] is None else f"{r['model']} {r['p']:g}"
        print(
            f"{name:<10} {r['engine_angles_per_s']:>12,.0f}"
            f" {r['baseline_angles_per_s']:>11,.0f} {r['speedup']:>8,.0f}x"
            f" {r['engine_max_rel_error']:>11.1e} {r['baseline_max_rel_error']:>12.1e}"
        )
    pairs = pair_rates(repeats, 10 if args.small else 100)
    strong = strong_drag_rates(theta, repeats)
    for r in pairs:
        print(f"pairs  {r['model']:<10} {r['pairs']:>7} pairs {r['pairs_per_s']:>12,.0f}/s")
    for r in strong:
        print(f"strong {r['model']:<10} beta={r['beta']:<8g} {r['angles_per_s']:>12,.0f} angles/s")
    if args.small:
        return
    record = {
        "benchmark": "engine",
        "provenance": started,
        "sweep_size": SWEEP_SIZE,
        "baseline_size": BASELINE_SIZE,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "machine": platform.machine(),
        "arcmax": arcmax.__version__,
        "results": rows,
        "pairs": pairs,
        "strong_drag": strong,
    }
    path = Path(__file__).with_name("engine.json")
    path.write_text(json.dumps(record, indent=2) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
