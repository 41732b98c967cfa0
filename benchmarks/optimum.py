"""Optimum benchmark: the batched optimum against a 180-angle sweep and a scalar loop.

Run as ``uv run python benchmarks/optimum.py`` (the lead, on a quiet machine) or with
``--small`` (fewer points, one repetition: a minute or so on a busy 2-core machine; it writes
no record unless ``-o FILE`` is given, so as not to overwrite the full one).  For each
model (``power`` at p = 0.5 and 1.5) it takes ``N`` points of one ``(model, p)`` with
``beta = n`` log-spaced from 1e-3 to 1e3 (``v0 = g = 1``) and measures, in one run, the time
per point of

- ``sweep``: a 180-angle sweep (0.5 to 90 degrees in steps of 0.5), one
  :func:`arcmax.sweep_arrays` call per point, as the pipeline computes it;
- ``batched``: :func:`arcmax.optima` over all points, built-in bracket grid;
- ``batched_sweep``: the same, bracketed by the sweep's angles and arc lengths;
- ``scalar``: a per-point scalar optimiser (``tests/references/optimum_reference.py``), on a
  subset;

and the largest difference in ``theta*`` between the batched and the scalar optimiser on that
subset, over the points whose maximum is resolved (uncertainty < 1e-8 degrees) and over the
rest (near the vertical, where the reported uncertainty bounds it).  Each time is the best of
``--repeat`` runs.  It prints a table and writes ``benchmarks/optimum.json``.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np

import arcmax

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from provenance import provenance
from references.optimum_reference import reference_optimum

CASES = [("vacuum", None), ("linear", None), ("quadratic", None), ("power", 0.5), ("power", 1.5)]
ANGLES = np.radians(np.arange(0.5, 90.01, 0.5))  # 180 angles


def _best(repeat: int, run):
    times, out = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        out = run()
        times.append(time.perf_counter() - start)
    return min(times), out


def measure(model: str, p: float | None, points: int, scalar_points: int, repeat: int) -> dict:
    """Per-point times (ms) and the batched-vs-scalar agreement of one ``(model, p)``."""
    n = np.zeros(points) if model == "vacuum" else np.logspace(-3, 3, points)
    t_sweep, values = _best(
        repeat,
        lambda: np.array([arcmax.sweep_arrays(model, ANGLES, n=x, p=p)["arc_length"] for x in n]),
    )
    t_batched, plain = _best(repeat, lambda: arcmax.optima(model, n=n, v0=1.0, p=p))
    t_swept, swept = _best(
        repeat,
        lambda: arcmax.optima(model, n=n, v0=1.0, p=p, theta_rad=ANGLES, values=values),
    )
    subset = np.linspace(0, points - 1, scalar_points).round().astype(int)
    t_scalar, ref = _best(
        repeat, lambda: np.array([reference_optimum(model, n=n[i], p=p) for i in subset])
    )
    resolved = ref[:, 1] < 1e-8

    def worst(out, mask):
        d = np.abs(out["theta_max_rad"][subset][mask] - ref[mask, 0])
        return float(np.degrees(d.max())) if mask.any() else None

    per = lambda t, k: 1e3 * t / k  # noqa: E731
    row = {
        "model": model,
        "p": p,
        "points": points,
        "scalar_points": scalar_points,
        "sweep_ms": per(t_sweep, points),
        "batched_ms": per(t_batched, points),
        "batched_sweep_ms": per(t_swept, points),
        "scalar_ms": per(t_scalar, scalar_points),
        "max_dtheta_deg_resolved": max(worst(plain, resolved) or 0, worst(swept, resolved) or 0),
        "max_dtheta_deg_near_vertical": max(
            worst(plain, ~resolved) or 0, worst(swept, ~resolved) or 0
        ),
        "max_uncertainty_deg_near_vertical": float(ref[~resolved, 1].max(initial=0.0)),
    }
    row["batched_over_sweep"] = row["batched_ms"] / row["sweep_ms"]
    row["batched_sweep_over_sweep"] = row["batched_sweep_ms"] / row["sweep_ms"]
    row["scalar_over_batched_sweep"] = row["scalar_ms"] / row["batched_sweep_ms"]
    return row


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--small", action="store_true", help="100 points, 20 scalar, 1 run")
    parser.add_argument("--points", type=int, help="points per (model, p); default 1000")
    parser.add_argument("--repeat", type=int, help="best of this many runs; default 3")
    parser.add_argument(
        "-o",
        "--output",
        help="the record to write; default benchmarks/optimum.json, none with --small (which"
        " would overwrite it)",
    )
    args = parser.parse_args(argv)
    started = provenance(None if argv is None else [sys.argv[0], *argv])
    points = args.points or (100 if args.small else 1000)
    repeat = args.repeat or (1 if args.small else 3)
    scalar_points = min(points, 20 if args.small else 100)
    rows = []
    print(
        f"{'model':>9} {'p':>4} {'sweep':>8} {'batched':>8} {'+sweep':>8} {'scalar':>8}"
        f" {'b/sw':>5} {'b+s/sw':>6} {'sc/b+s':>6}  ms per point; dtheta deg"
    )
    for model, p in CASES:
        row = measure(model, p, points, scalar_points, repeat)
        rows.append(row)
        print(
            f"{model:>9} {p or '':>4} {row['sweep_ms']:8.3f} {row['batched_ms']:8.3f}"
            f" {row['batched_sweep_ms']:8.3f} {row['scalar_ms']:8.3f}"
            f" {row['batched_over_sweep']:5.2f} {row['batched_sweep_over_sweep']:6.2f}"
            f" {row['scalar_over_batched_sweep']:6.1f}"
            f"  resolved {row['max_dtheta_deg_resolved']:.1e}"
            f" near-vertical {row['max_dtheta_deg_near_vertical']:.1e}"
            f" (uncertainty <= {row['max_uncertainty_deg_near_vertical']:.1e})",
            flush=True,
        )
    result = {
        "benchmark": "optimum",
        "provenance": started,
        "small": args.small,
        "points": points,
        "repeat": repeat,
        "sweep_angles": int(ANGLES.size),
        "arcmax": arcmax.__version__,
        "numpy": np.__version__,
        "python": platform.python_version(),
        "machine": platform.machine(),
        "processor": platform.processor(),
        "cases": rows,
    }
    output = args.output or (None if args.small else str(Path(__file__).with_suffix(".json")))
    if output is None:
        print("--small: no record written (-o FILE keeps one)")
    else:
        Path(output).write_text(json.dumps(result, indent=2) + "\n")
        print(f"wrote {output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
