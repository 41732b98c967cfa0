"""Pipeline benchmark: whole studies from clean, against the engine alone on the same points.

Run as ``uv run python benchmarks/pipeline.py`` (about 10^2, 10^3, 10^4 and 10^5 points, plus
the paper's study), or small with ``--max-points 1000`` (no record unless ``--output FILE``),
after ``uv sync --compile-bytecode`` (recorded as ``bytecode``: without it every job compiles
its imports afresh), in the default environment: that sync leaves out the cluster group,
whose executor plugins Snakemake would import at every start (the plugins present are recorded
as ``snakemake_plugins``).  For each study, in one run on this machine:

- a copy of the workflow (``Snakefile``, ``workflow/``, ``config/``, ``profiles/``,
  ``uv.lock``) in a temporary folder, and a study of power-law drag over ``p`` x ``n`` (``v0 =
  g = 1``, so ``beta = n``, from 1e-3 to 100) at 180 angles (0.5 to 90 degrees by 0.5);
- the dry run's wall time (DAG build) and job count, then ``snakemake --cores <cores>`` from
  clean with every output (sweeps, optima, fits, maxima, figures; not the archive): wall
  time, per rule the number of jobs and the peak resident memory of its largest job (from
  the rules' ``benchmark:`` files), and the time per point;
- the engine alone on the same points in one process: ``arcmax.data.compute.compute_shard``
  of all points, the numerics a shard job runs, without Snakemake, files or study-wide jobs.
  ``--engine-sample K`` times K points drawn at random (seeded) instead and scales to all points
  (recorded as ``engine_points_timed``).  It runs twice, each time in a fresh process: with
  one BLAS/OpenMP thread, as every pipeline job runs (``engine_only_s``, the baseline of
  ``pipeline_over_engine``), and with the libraries' default threads
  (``engine_only_default_threads_s``, ``pipeline_over_engine_default_threads``).

It prints a table and writes ``benchmarks/pipeline.json``, whose ``provenance`` block
(``benchmarks/provenance.py``) gives the commit, the machine, its load and the command.  The
performance targets: 10^4 points <= 60 s, 10^5 <= 10 min, time per point flat within 2x from
10^3 to 10^5, the paper study <= 8 s, pipeline within 1.5x of the engine alone at >= 10^4
points.
"""

from __future__ import annotations

import argparse
import compileall
import csv
import itertools
import json
import math
import os
import platform
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml
from provenance import provenance

REPO = Path(__file__).resolve().parents[1]
PROJECT_FILES = ("Snakefile", "workflow", "config", "profiles", "uv.lock")
#: (points, number of p values, number of n values): p x n = points.
SIZES = [(100, 10, 10), (1_000, 20, 50), (10_000, 50, 200), (100_000, 100, 1_000)]
ANGLES = {"start": 0.5, "stop": 90.0, "step": 0.5}  # 180 angles


def study_config(name: str, num_p: int, num_n: int, p_min: float = 0.25) -> dict:
    """A power-law study of ``num_p`` exponents in [p_min, 4] by ``num_n`` drag numbers."""
    ps = [round(p_min + (4.0 - p_min) * j / max(1, num_p - 1), 10) for j in range(num_p)]
    ns = [float(f"{10 ** (-3 + 5 * i / max(1, num_n - 1)):.6g}") for i in range(num_n)]
    return {
        "study": name,
        "g": 1.0,
        "grid": {"model": ["power"], "n": ns, "v0": [1.0], "p": ps},
        "angles": dict(ANGLES),
        "plots": {"featured": {"n": ns[0], "v0": 1.0}},
    }


def make_project(where: Path) -> Path:
    where.mkdir(parents=True, exist_ok=True)
    for name in PROJECT_FILES:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, where / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, where / name)
    return where


def snakemake(
    project: Path, *args: str, check: bool = True
) -> tuple[float, subprocess.CompletedProcess[str]]:
    env = {k: v for k, v in os.environ.items() if k != "SNAKEMAKE_PROFILE"}
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", *args],
        cwd=project,
        capture_output=True,
        text=True,
        env=env,
    )
    elapsed = time.perf_counter() - start
    if check and done.returncode != 0:
        raise RuntimeError(f"snakemake {' '.join(args)} failed:\n{done.stderr[-3000:]}")
    return elapsed, done


def job_stats(output: str) -> dict[str, int]:
    counts: dict[str, int] = {}
    table = output.split("Job stats:", 1)[-1]
    for line in table.splitlines()[3:]:
        match = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if not match:
            break
        counts[match.group(1)] = int(match.group(2))
    return counts


def peak_memory(project: Path, study: str) -> dict[str, dict[str, float]]:
    """Per rule: jobs, largest max_rss (MB), longest and summed wall time and summed CPU time
    (s) of its jobs' benchmark files."""
    out: dict[str, dict[str, float]] = {}
    for path in sorted((project / "logs" / study).rglob("*.benchmark.tsv")):
        rule = path.relative_to(project / "logs" / study).parts[0].removesuffix(".benchmark.tsv")
        with path.open() as handle:
            row = next(csv.DictReader(handle, delimiter="\t"))
        entry = out.setdefault(
            rule, {"jobs": 0, "max_rss_mb": 0.0, "max_s": 0.0, "sum_s": 0.0, "sum_cpu_s": 0.0}
        )
        entry["jobs"] += 1
        entry["max_rss_mb"] = max(entry["max_rss_mb"], float(row["max_rss"]))
        entry["max_s"] = max(entry["max_s"], float(row["s"]))
        entry["sum_s"] = round(entry["sum_s"] + float(row["s"]), 3)
        entry["sum_cpu_s"] = round(entry["sum_cpu_s"] + float(row["cpu_time"]), 3)
    return out


def _engine_only_here(config: dict, sample: int | None) -> tuple[float, int]:
    """Seconds of compute_shard over the study's points in this process (scaled if sampled)."""
    from arcmax.data.compute import compute_shard
    from arcmax.job import keep_freed_memory
    from arcmax.study import angle_grid_deg, make_point

    keep_freed_memory()  # as every pipeline job does (arcmax.job.start_job)

    grid = config["grid"]
    points = [
        make_point("power", n, v0, p) for n in grid["n"] for v0 in grid["v0"] for p in grid["p"]
    ]
    total = len(points)
    if sample and sample < total:
        # A seeded random sample: a strided one aliases with the grid's order (every 5th
        # point of an n-major grid of 50 p values holds only 10 of them).
        points = random.Random(0).sample(points, sample)
    points.sort(key=lambda pt: (pt.n, pt.v0, pt.p))
    angles = angle_grid_deg(ANGLES["start"], ANGLES["stop"], ANGLES["step"])
    start = time.perf_counter()
    # Calls of 500 points (bounded memory; what a shard's numerics do, whatever its size):
    # the baseline of every run since the shards were introduced.
    for i in range(0, len(points), 500):
        compute_shard("power", "0000", points[i : i + 500], float(config["g"]), angles)
    elapsed = time.perf_counter() - start
    return elapsed * total / len(points), len(points)


def engine_only(config: dict, sample: int | None, threads: int | None) -> tuple[float, int]:
    """:func:`_engine_only_here` in a fresh process, with ``threads`` BLAS/OpenMP threads.

    ``threads=1`` is what every pipeline job runs with (``arcmax.job.limit_threads`` sizes
    the pools to the rule's ``threads: 1``), so it times the same numerics the jobs run, with
    the same malloc settings (``arcmax.job.keep_freed_memory``);
    ``None`` leaves the pools at the libraries' default (one thread per core here), which
    speeds the engine's matrix-vector products on an idle machine and slows them on a busy
    one, so that baseline varies with what else the machine runs (on the quiet machine the
    two agreed within 15%).  A fresh process each time: the thread pools are sized
    once, when NumPy is first imported.
    """
    from arcmax.job import THREAD_VARIABLES  # the pools a job sizes (limit_threads)

    env = dict(os.environ)
    for name in THREAD_VARIABLES:
        env.pop(name, None)
        if threads is not None:
            env[name] = str(threads)
    done = subprocess.run(
        [
            sys.executable,
            __file__,
            "--engine-only",
            json.dumps({"config": config, "sample": sample}),
        ],
        capture_output=True,
        text=True,
        env=env,
        check=True,
    )
    seconds, timed = json.loads(done.stdout.strip().splitlines()[-1])
    return float(seconds), int(timed)


def bytecode_state() -> str:
    """Whether the environment's packages are byte-compiled: without it (e.g. with
    ``PYTHONDONTWRITEBYTECODE`` set and no ``uv sync --compile-bytecode``) every job compiles
    its imports afresh, about 3 s a process."""
    import snakemake

    cached = any((Path(snakemake.__file__).parent / "__pycache__").glob("*.pyc"))
    return "compiled" if cached else "not compiled (run uv sync --compile-bytecode)"


def run_study(root: Path, name: str, config: dict | None, cores: int, sample: int | None) -> dict:
    project = make_project(root / name)
    args = ["--cores", str(cores)]
    if config is not None:
        (project / "bench.yaml").write_text(yaml.safe_dump(config))
        args += ["--configfile", "bench.yaml"]
    study = name if config is not None else "paper"
    load_before = os.getloadavg()[0]
    dry_s, dry = snakemake(project, "-n", *args)
    jobs = job_stats(dry.stdout + dry.stderr)
    # --keep-going: a figure whose builder is missing must not stop the timing of the rest.
    wall_s, run = snakemake(project, *args, "--keep-going", check=False)
    failed = sorted(set(re.findall(r"Error in rule (\w+):", run.stderr)))
    record: dict = {
        "study": study,
        "load_average_before": round(load_before, 2),
        "returncode": run.returncode,
        "failed_rules": failed,
        "dry_run_s": round(dry_s, 3),
        "wall_s": round(wall_s, 3),
        "jobs": jobs,
        "per_rule": peak_memory(project, study),
    }
    if config is not None:
        points = len(config["grid"]["n"]) * len(config["grid"]["p"])
        engine_s, timed = engine_only(config, sample, threads=1)
        default_s, _ = engine_only(config, sample, threads=None)
        record.update(
            {
                "points": points,
                "angles": 180,
                "s_per_point": wall_s / points,
                "engine_only_s": round(engine_s, 3),
                "engine_only_default_threads_s": round(default_s, 3),
                "engine_points_timed": timed,
                "pipeline_over_engine": wall_s / engine_s,
                "pipeline_over_engine_default_threads": wall_s / default_s,
            }
        )
    shutil.rmtree(project, ignore_errors=True)
    return record


def scaling(results: list[dict]) -> dict:
    """How the time per point varies with the study's size.

    ``per_point_spread_from_1e3``: largest over smallest wall time per point among the studies
    of 10^3 points and more (the target: within 2x).  ``marginal_ms_per_point``: the extra
    wall time per extra point between consecutive sizes, which removes the fixed cost of a
    study (Snakemake's start, the study-wide jobs) and shows whether the per-point cost grows.
    ``fixed_s``: that fixed cost, the intercept of the first two sizes' line.
    """
    rows = sorted(results, key=lambda r: r["points"])
    out: dict = {}
    big = [r["s_per_point"] for r in rows if r["points"] >= 1_000]
    if len(big) >= 2:
        out["per_point_spread_from_1e3"] = max(big) / min(big)
    marginal = {}
    for a, b in itertools.pairwise(rows):
        slope = (b["wall_s"] - a["wall_s"]) / (b["points"] - a["points"])
        marginal[f"{a['points']}-{b['points']}"] = round(1e3 * slope, 3)
    if marginal:
        out["marginal_ms_per_point"] = marginal
        a, b = rows[0], rows[1]
        slope = (b["wall_s"] - a["wall_s"]) / (b["points"] - a["points"])
        out["fixed_s"] = round(a["wall_s"] - slope * a["points"], 2)
    return out


def snakemake_plugins() -> list[str]:
    """The Snakemake plugin packages in this environment, with their versions.

    Snakemake imports every installed plugin at each start (the slurm executor plugin's
    import, pandas with it, added 0.35-0.6 s to a dry run), so the environment is part of
    what is measured: the default one (``uv sync --compile-bytecode``) has no executor
    plugin.
    """
    from importlib.metadata import distributions

    names = set()
    for dist in distributions():
        name = dist.metadata["Name"].lower().replace("_", "-")
        if re.match(r"snakemake-(executor|storage|logger|report|scheduler)-plugin-", name):
            names.add(f"{name}=={dist.version}")
    return sorted(names)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--max-points", type=int, default=100_000, help="largest study to run")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--engine-sample", type=int, default=None, help="points timed engine-only")
    parser.add_argument(
        "--p-min", type=float, default=0.25, help="smallest exponent of the studies (<= 4)"
    )
    parser.add_argument("--no-paper", action="store_true", help="skip the paper study")
    parser.add_argument(
        "--output",
        type=Path,
        help="the record to write; default benchmarks/pipeline.json for a full run (all sizes"
        " and the paper study), none for a partial one, which would overwrite it",
    )
    parser.add_argument("--engine-only", help=argparse.SUPPRESS)  # internal: engine_only()
    args = parser.parse_args()
    if args.engine_only:
        job = json.loads(args.engine_only)
        print(json.dumps(_engine_only_here(job["config"], job["sample"])))
        return
    import arcmax

    started = provenance()
    # The project's own modules are installed editable: `uv sync --compile-bytecode` compiles
    # only the installed packages, and where PYTHONDONTWRITEBYTECODE is set (as on the
    # benchmark machine) every job would compile src/arcmax afresh, which a normal
    # environment does once, on first import.
    compileall.compile_dir(REPO / "src", quiet=1)
    results = []
    with tempfile.TemporaryDirectory(prefix="arcmax-bench-") as tmp:
        if not args.no_paper:
            results.append(run_study(Path(tmp), "paper", None, args.cores, None))
        for points, num_p, num_n in SIZES:
            if points > args.max_points:
                continue
            name = f"bench{points}"
            config = study_config(name, num_p, num_n, args.p_min)
            results.append(run_study(Path(tmp), name, config, args.cores, args.engine_sample))
            print(json.dumps(results[-1]), flush=True)
    record = {
        "benchmark": "pipeline",
        "provenance": started,
        "cores": args.cores,
        "bytecode": bytecode_state(),
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
        "machine": platform.machine(),
        "arcmax": arcmax.__version__,
        "snakemake_plugins": snakemake_plugins(),
        "p_min": args.p_min,
        "load_average_at_end": os.getloadavg(),
        "results": results,
    }
    record.update(scaling([r for r in results if "points" in r]))
    output = args.output
    if output is None and args.max_points >= SIZES[-1][0] and not args.no_paper:
        output = REPO / "benchmarks" / "pipeline.json"
    if output is None:
        print("a partial run: no record written (--output FILE keeps one)")
    else:
        output.write_text(json.dumps(record, indent=2) + "\n")
        print(f"wrote {output}")
    print(
        "\n| study | points | jobs | DAG s | wall s | ms/point | engine s (1 thread) | ratio "
        "| engine s (default threads) | ratio | peak MB |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in results:
        peak = max((v["max_rss_mb"] for v in r["per_rule"].values()), default=math.nan)
        ms = 1e3 * r["s_per_point"] if "s_per_point" in r else None
        print(
            f"| {r['study']} | {r.get('points', '-')} | {r['jobs'].get('total', 0)} | "
            f"{r['dry_run_s']:.1f} | {r['wall_s']:.1f} | {_cell(ms, '.1f')} | "
            f"{_cell(r.get('engine_only_s'), '.1f')} | "
            f"{_cell(r.get('pipeline_over_engine'), '.2f')} | "
            f"{_cell(r.get('engine_only_default_threads_s'), '.1f')} | "
            f"{_cell(r.get('pipeline_over_engine_default_threads'), '.2f')} | "
            f"{_cell(peak, '.0f')} |"
        )


def _cell(value: float | None, spec: str) -> str:
    """A table cell: the value in ``spec``, or "-" where a study has none (NaN or missing)."""
    return "-" if value is None or not math.isfinite(value) else format(value, spec)


if __name__ == "__main__":
    main()
