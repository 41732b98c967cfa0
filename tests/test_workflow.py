"""End to end: the workflow on a small study, its files, columns and numbers.

The study (tests/configs/small.yaml) sweeps the paper's angle grid, 1.8 to 81 degrees by 0.9,
for vacuum, linear, quadratic and power (p = 1.5) drag at n = v0 = g = 1.
Published values (strength 2) are the paper's: vacuum 56.4658 degrees (its 56.46, to the engine's
precision), linear 60.2995 refined and 60.30 on the grid, the cubic's 56.73 degrees.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.dataset as ds
import pyarrow.parquet as pq
import pytest
from workflow_fixtures import SMALL_CONFIG
from workflow_helpers import REPO, run_fresh_python, run_snakemake

from arcmax.api import SWEEP_COLUMNS
from arcmax.data.columns import (
    MAXIMA_COLUMNS,
    OPTIMA_SHARD_COLUMNS,
    SWEEP_SHARD_COLUMNS,
)
from arcmax.data.shards import engine_method, read_sweeps

POINTS = [
    ("vacuum", "0.0", "1.0", "0.0"),
    ("linear", "1.0", "1.0", "1.0"),
    ("quadratic", "1.0", "1.0", "2.0"),
    ("power", "1.0", "1.0", "1.5"),
]
#: One point per model: one shard per model, shard-0000.
MODELS = [point[0] for point in POINTS]
FIGURES = [
    "fig2_trajectories_linear",
    "fig3_trajectories_quadratic",
    "trajectories_power_p1.5",
    "fig4_trajectories_side_by_side",
    "fig5_arc_length_linear",
    "fig6_arc_length_quadratic",
    "arc_length_power_p1.5",
    "fig7_arc_length_together",
    "fig8_theta_max_vs_exponent",
    "fig9_fits",
    "fig10_theta_max_vs_beta",
    "fig12_arc_vs_range",
]


def _shard(table: str, model: str) -> str:
    return f"{table}/model={model}/shard-0000.parquet"


def test_every_output_exists(small_results: Path) -> None:
    for model in MODELS:
        assert (small_results / _shard("sweeps", model)).is_file()
        assert (small_results / _shard("optima", model)).is_file()
    for name in (
        "fits/fits.parquet",
        "fits/fits.csv",
        "maxima.parquet",
        "maxima.csv",
        "maxima.html",
    ):
        assert (small_results / name).is_file()
    for stem in FIGURES:
        for ext in ("png", "pdf"):
            path = small_results / "figures" / f"{stem}.{ext}"
            assert path.is_file() and path.stat().st_size > 5000, path
    assert (small_results.parent / "small.tar.gz").is_file()
    # Nothing else: no stray temporary files, exactly one file per declared output.
    sweeps = sorted(p.relative_to(small_results) for p in small_results.rglob("*") if p.is_file())
    findings = 3 + 7 + 3  # findings.md, .rst and general.md, 7 tables, 3 figures
    assert len(sweeps) == 2 * len(POINTS) + 5 + 2 * len(FIGURES) + findings


def test_every_rule_logged(small_run: Path) -> None:
    logs = small_run / "logs" / "small"
    for rule in (
        "fit_polynomials",
        "collect_maxima",
        "plot_trajectories",
        "plot_arc_lengths",
        "plot_summary",
        "build_archive",
    ):
        assert (logs / f"{rule}.log").is_file()
    shard_logs = sorted((logs / "sweep_shard").rglob("*.log"))
    assert len(shard_logs) == len(MODELS)
    # A shard job logs its progress: points done out of points.
    assert all("1/1 points done" in path.read_text() for path in shard_logs)
    # ... and Snakemake's benchmark records every job's time and peak memory.  (It samples
    # memory now and then: a shard job of a third of a second may show 0 MB, so the memory
    # is checked on the run's longest job, of seconds, and its value by the benchmark.)
    benches = [pd.read_csv(path, sep="\t") for path in sorted(logs.rglob("*.benchmark.tsv"))]
    assert len(benches) == len(MODELS) + 7
    for bench in benches:
        assert {"s", "max_rss", "max_vms"} <= set(bench.columns)
        assert bench["s"].iloc[0] > 0
    longest = max(benches, key=lambda bench: bench["s"].iloc[0])
    assert longest["s"].iloc[0] > 1 and longest["max_rss"].iloc[0] > 0


def test_maxima_columns_and_paper_numbers(small_results: Path) -> None:
    """Strength 2: the paper's maximising angles, from the maxima table."""
    maxima = pd.read_parquet(small_results / "maxima.parquet")
    assert list(maxima.columns) == [
        *MAXIMA_COLUMNS,
        "fit_d3_theta_max_deg",
        "fit_d5_theta_max_deg",
        "fit_d8_theta_max_deg",
    ]
    assert len(maxima) == len(POINTS)
    rows = maxima.set_index(["model", "v0"])
    vacuum = rows.loc[("vacuum", 1.0)]
    assert round(vacuum["theta_max_deg"], 4) == 56.4658
    assert vacuum["n"] == 0.0 and vacuum["p"] == 0.0 and vacuum["beta"] == 0.0
    linear = rows.loc[("linear", 1.0)]
    assert round(linear["theta_max_deg"], 4) == 60.2995
    assert f"{linear['grid_theta_max_deg']:.2f}" == "60.30"
    assert round(linear["grid_arc_length_max"], 6) == 0.646849
    assert round(linear["fit_d3_theta_max_deg"], 2) == 56.73
    # The grid maximum is within half a step of the refined one, whose arc length is larger;
    # at the paper's beta = 1 the degree-8 fit agrees with it to 0.01 degrees.
    for row in maxima.itertuples():
        assert abs(row.grid_theta_max_deg - row.theta_max_deg) <= 0.45 + 1e-9
        assert row.arc_length_max >= row.grid_arc_length_max
        if row.beta <= 1.0:
            assert abs(row.fit_d8_theta_max_deg - row.theta_max_deg) < 0.01
    # Scaling law: theta* depends on beta alone (vacuum: on nothing).
    vac = maxima[maxima["model"] == "vacuum"]["theta_max_deg"]
    assert vac.max() - vac.min() < 1e-9


def test_csv_matches_parquet_exactly(small_results: Path) -> None:
    """CSV floats are written in round-trip form: reading the CSV gives the same numbers."""
    for name in ("maxima", "fits/fits"):
        from_csv = pd.read_csv(small_results / f"{name}.csv")
        from_parquet = pd.read_parquet(small_results / f"{name}.parquet")
        pd.testing.assert_frame_equal(from_csv, from_parquet, check_exact=True)
    text = (small_results / "maxima.csv").read_text()
    assert ",60.3," in text and "0.30000000000000004" not in text


def test_fits_table(small_results: Path) -> None:
    fits = pd.read_parquet(small_results / "fits" / "fits.parquet")
    assert len(fits) == 3 * len(POINTS)
    for col in (
        "degree",
        "coef_0",
        "coef_8",
        "rms_residual",
        "r_squared",
        "fit_theta_max_deg",
        "theta_max_deg",
        "fit_theta_max_error_deg",
    ):
        assert col in fits.columns
    cubic = fits[(fits["model"] == "linear") & (fits["v0"] == 1.0) & (fits["degree"] == 3)].iloc[0]
    assert round(cubic["coef_2"], 5) == -1.43487  # the paper's c
    assert np.isnan(cubic["coef_4"])
    np.testing.assert_allclose(
        cubic[["coef_0", "coef_1", "coef_2", "coef_3"]].to_numpy(float),
        [0.0267165336, 1.6446743988, -1.4348697885, 0.4069049995],
        atol=1e-9,
    )
    assert (fits.groupby("degree")["rms_residual"].max().sort_index().diff().dropna() < 0).all()
    assert (fits["r_squared"] > 0.99).all()


def test_shard_schema_metadata(small_results: Path) -> None:
    """Each shard records version, model, points, g, angle grid, method, accuracy; no times."""
    import arcmax
    from arcmax.study import angle_grid_deg, angles_digest

    angles = angle_grid_deg(1.8, 81.0, 0.9)
    for model, n, v0, p in POINTS:
        for table, columns in (("sweeps", SWEEP_SHARD_COLUMNS), ("optima", OPTIMA_SHARD_COLUMNS)):
            path = small_results / _shard(table, model)
            schema = pq.read_schema(path)
            assert schema.names == list(columns)
            assert all(str(schema.field(c).type) == "double" for c in columns)
            meta = {k.decode(): v.decode() for k, v in schema.metadata.items()}
            assert meta["arcmax.version"] == arcmax.__version__
            assert meta["arcmax.table"] == table and meta["arcmax.model"] == model
            assert json.loads(meta["arcmax.points"]) == [f"{model}/{n}/{v0}/{p}"]
            assert meta["arcmax.points_count"] == "1"
            assert meta["arcmax.g"] == "1.0"
            assert meta["arcmax.angles_count"] == "89"
            assert meta["arcmax.angles_sha256"] == angles_digest(angles)
            method, accuracy = engine_method(model)
            assert meta["arcmax.method"] == method
            assert float(meta["arcmax.stated_relative_accuracy"]) == accuracy
            assert not any("time" in k or "date" in k for k in meta), meta.keys()
        sweep = pq.read_table(small_results / _shard("sweeps", model))
        assert sweep.num_rows == 89
        assert sweep.column("theta_deg").to_pylist()[65] == 60.3
        assert set(sweep.column("p").to_pylist()) == {float(p)}


def test_read_sweeps_with_pandas_pyarrow_and_duckdb(small_results: Path) -> None:
    """The sweeps folder is one typed table for pandas, pyarrow.dataset and DuckDB."""
    import duckdb

    folder = small_results / "sweeps"
    keys = ["model", "n", "v0", "p", "theta_deg"]
    columns = [*keys, "g", "beta", *[c for c in SWEEP_COLUMNS if c != "theta_deg"]]

    def ordered(frame: pd.DataFrame) -> pd.DataFrame:
        # Only the partition column model comes back as a category (pandas, pyarrow) or a
        # string (DuckDB); n, v0, p, g and beta are float64 columns in every reader.
        for col in ("n", "v0", "p", "g", "beta", "theta_deg", "arc_length"):
            assert frame[col].dtype == np.float64, (col, frame[col].dtype)
        frame = frame.astype({"model": str})
        return frame[columns].sort_values(keys, ignore_index=True)

    with_pandas = ordered(pd.read_parquet(folder))
    with_arrow = ordered(
        ds.dataset(folder, format="parquet", partitioning="hive").to_table().to_pandas()
    )
    query = f"read_parquet('{folder}/*/*.parquet', hive_partitioning = true)"
    with_duckdb = ordered(duckdb.sql(f"SELECT * FROM {query}").df())
    with_helper = ordered(read_sweeps(folder))
    assert len(with_pandas) == 89 * len(POINTS)
    for other in (with_arrow, with_duckdb, with_helper):
        pd.testing.assert_frame_equal(with_pandas, other, check_exact=True)
    assert set(zip(with_pandas["model"], with_pandas["p"], strict=True)) == {
        ("vacuum", 0.0),
        ("linear", 1.0),
        ("quadratic", 2.0),
        ("power", 1.5),
    }
    # Filters on the typed columns: pandas, pyarrow and a filtered DuckDB query agree.
    filtered_pandas = pd.read_parquet(folder, filters=[("p", ">", 1.0), ("v0", "==", 1.0)])
    assert set(filtered_pandas["p"]) == {1.5, 2.0}
    dataset = ds.dataset(folder, format="parquet", partitioning="hive")
    filtered_arrow = dataset.to_table(filter=(ds.field("p") > 1.0) & (ds.field("v0") == 1.0))
    assert filtered_arrow.num_rows == len(filtered_pandas) == 2 * 89
    best = duckdb.sql(
        f"SELECT model, p, max(arc_length) AS l FROM {query} "
        "WHERE n = 1.0 AND v0 = 1.0 AND p > 1.0 GROUP BY ALL ORDER BY p"
    ).fetchall()
    assert [(m, p) for m, p, _ in best] == [("power", 1.5), ("quadratic", 2.0)]
    maxima = pd.read_parquet(small_results / "maxima.parquet").set_index("model")
    assert best[0][2] == maxima.loc["power", "grid_arc_length_max"]
    # The same numbers as the file read on its own.
    one = pd.read_parquet(folder / "model=linear" / "shard-0000.parquet")
    part = with_pandas[(with_pandas["model"] == "linear") & (with_pandas["v0"] == 1.0)]
    np.testing.assert_array_equal(part["arc_length"].to_numpy(), one["arc_length"].to_numpy())


def test_optima_shard(small_results: Path) -> None:
    optima = pd.read_parquet(small_results / "optima")
    assert len(optima) == len(POINTS)
    linear = optima[optima["model"] == "linear"].iloc[0]
    assert round(linear["theta_max_deg"], 4) == 60.2995
    assert round(linear["arc_length_max"], 6) == 0.646849
    assert linear["beta"] == 1.0 and linear["g"] == 1.0


def test_report(small_run: Path) -> None:
    """`snakemake --report` works and holds every figure and the maxima table."""
    done = run_snakemake(
        small_run, "--report", "results/small/report.html", configfile=SMALL_CONFIG
    )
    assert done.returncode == 0, done.stderr[-2000:]
    html = (small_run / "results" / "small" / "report.html").read_text(errors="replace")
    for stem in FIGURES:
        assert f"{stem}.png" in html
    assert "maxima.html" in html  # captions and labels: tests/test_report.py


def test_sweep_job_starts_lean() -> None:
    """The sweep script (and arcmax.shard_job, which it calls) imports neither matplotlib
    nor the plotting module."""
    script = REPO / "workflow" / "scripts" / "sweep_shard.py"
    job = REPO / "src" / "arcmax" / "shard_job.py"
    imported = set()
    for node in ast.walk(ast.parse(script.read_text() + job.read_text())):
        if isinstance(node, ast.ImportFrom):
            imported.add(node.module or "")
        elif isinstance(node, ast.Import):
            imported.update(alias.name for alias in node.names)
    assert imported <= {
        "__future__",
        "sys",
        "time",
        "typing",
        "arcmax.shard_job",
        "arcmax.job",
        "arcmax.data.compute",
        "arcmax.study",
    }, imported
    code = (
        "import sys, arcmax.job, arcmax.data.compute, arcmax.study, arcmax.shard_job\n"
        "from arcmax.study import make_point\n"
        "from arcmax.data.compute import compute_shard\n"
        "pt = make_point('linear', 1.0, 1.0, None)\n"
        "compute_shard('linear', '0000', [pt], 1.0, [10.0, 20.0])\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in ('matplotlib', 'snakemake',\n"
        "       'pandas') or m == 'arcmax.plots']\n"
        "assert not bad, bad\n"
    )
    run_fresh_python(code)


def test_every_rule_declares_threads_resources_and_log() -> None:
    """Each rule file's rules have log, threads and resources (mem_mb, runtime)."""
    for path in sorted((REPO / "workflow" / "rules").glob("*.smk")):
        if path.name == "common.smk":
            continue
        blocks = path.read_text().split("\nrule ")
        for block in blocks:
            if "script:" not in block:
                continue
            for word in ("log:", "threads:", "resources:", "mem_mb=", "runtime="):
                assert word in block, (path.name, block.splitlines()[0], word)


@pytest.mark.parametrize("ext", ["png", "pdf"])
def test_figure_metadata_is_fixed(small_results: Path, ext: str) -> None:
    data = (small_results / "figures" / f"fig5_arc_length_linear.{ext}").read_bytes()
    if ext == "pdf":
        assert b"CreationDate" not in data and b"arcmax" in data
    else:
        assert b"arcmax" in data


def test_shard_numbers_are_the_per_point_engine_and_optimum() -> None:
    """A shard's rows are arcmax.sweep_arrays and arcmax.optimum of each point.

    The shard evaluates all its (point, angle) pairs in one engine call, which may round the
    last bit differently from a call per point (arcmax.engine.dimensionless_flights), so the
    sweeps agree to a few ulps and the optima to far inside their 1e-5 degree promise.
    """
    from arcmax import optimum, sweep_arrays
    from arcmax.data.compute import compute_shard
    from arcmax.study import angle_grid_deg, make_point

    points = [make_point("power", n, v0, p) for n, v0, p in [(0.5, 1.0, 0.5), (2.0, 3.0, 1.5)]]
    angles = angle_grid_deg(5.0, 85.0, 5.0)
    sweep, optima = compute_shard("power", "0000", points, 9.81, angles)
    arc = sweep.column("arc_length").to_numpy().reshape(2, len(angles))
    for i, pt in enumerate(points):
        kwargs = pt.engine_kwargs(9.81)
        want = sweep_arrays(theta_rad=np.radians(angles), **kwargs)["arc_length"]
        np.testing.assert_allclose(arc[i], want, rtol=1e-14, atol=0)
        best = optimum(**kwargs)
        assert abs(optima.column("theta_max_deg")[i].as_py() - best["theta_max_deg"]) < 1e-9
        assert optima.column("beta")[i].as_py() == best["beta"]
        far = optimum(**kwargs, objective="range")
        assert abs(optima.column("range_theta_max_deg")[i].as_py() - far["theta_max_deg"]) < 1e-9
        assert optima.column("range_max")[i].as_py() == pytest.approx(far["range"], rel=1e-13)


def test_a_beta_grid_keeps_its_configured_betas(tmp_path: Path) -> None:
    """A grid in beta: the data's beta column is the configured beta, to the bit.

    Each point's n is derived from its beta (n = beta g / v0^p) and rounded to 12 digits, so
    n v0^p / g gives beta back only to ~1e-12: in tests/configs/beta_grid.yaml for 70 of its 81
    points.  Filtering the maxima on a configured beta must still find every point of it.
    """
    import yaml
    from workflow_helpers import make_project

    from arcmax.study import canonical_number, load_study

    project = make_project(tmp_path / "p")
    done = run_snakemake(
        project,
        "--cores",
        "2",
        "results/betas/maxima.parquet",
        configfile="tests/configs/beta_grid.yaml",
    )
    assert done.returncode == 0, (done.stdout + done.stderr)[-3000:]
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config.update(yaml.safe_load((REPO / "tests" / "configs" / "beta_grid.yaml").read_text()))
    study = load_study(config, REPO / "workflow" / "schemas" / "config.schema.yaml")
    assert sum(pt.beta(study.g) != b for pt, b in zip(study.points, study.betas, strict=True))
    want = {pt.key: b for pt, b in zip(study.points, study.betas, strict=True)}
    maxima = pd.read_parquet(project / "results" / "betas" / "maxima.parquet")
    got = {
        f"{m}/{canonical_number(n)}/{canonical_number(v0)}/{canonical_number(p)}": b
        for m, n, v0, p, b in maxima[["model", "n", "v0", "p", "beta"]].itertuples(index=False)
    }
    assert got == want
    assert (maxima.beta == 1.0).sum() == 3 * 3  # beta = 1: 3 media x 3 launch speeds
    sweeps = pd.read_parquet(project / "results" / "betas" / "sweeps")
    assert set(sweeps.beta) == set(study.betas)


def test_maxima_flag_a_refined_optimum_beaten_by_the_grid() -> None:
    """A refined optimum with less arc length than a swept angle is reported, not hidden."""
    from arcmax.data.study_tables import check_maxima

    table = pd.DataFrame(
        {
            "model": ["linear", "linear"],
            "n": [100.0, 1.0],
            "v0": [1.0, 1.0],
            "p": [1.0, 1.0],
            "theta_max_deg": [89.5, 60.2995],
            "arc_length_max": [0.0190766, 0.646849311560421],
            "grid_theta_max_deg": [90.0, 60.3],
            "grid_arc_length_max": [0.0190770, 0.6468493115],
        }
    )
    problems = check_maxima(table)
    assert len(problems) == 1 and "n=100.0" in problems[0] and "90.0 deg" in problems[0]


def test_map_study_config() -> None:
    """config/studies/map.yaml: p in [0.25, 4] (>= 40 values, 1 and 2 among them), beta from
    1e-3 to 1e3 (>= 100 log-spaced values), >= 4000 points, in at most 16 shard jobs."""
    import yaml

    from arcmax.study import ConfigError, load_study

    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config.update(yaml.safe_load((REPO / "config" / "studies" / "map.yaml").read_text()))
    try:
        study = load_study(config, REPO / "workflow" / "schemas" / "config.schema.yaml")
    except ConfigError as err:
        if "beta" in str(err) or "grid.p" in str(err):
            pytest.skip(f"range and beta axes come with the config branch: {err}")
        raise
    ps = sorted({pt.p for pt in study.points})
    betas = np.array(study.distinct_beta)
    assert len(study.points) >= 4000
    assert len(ps) >= 40 and ps[0] == 0.25 and ps[-1] == 4.0 and 1.0 in ps and 2.0 in ps
    assert len(betas) >= 100
    np.testing.assert_allclose(betas[[0, -1]], [1e-3, 1e3], rtol=1e-9)
    np.testing.assert_allclose(np.diff(np.log10(betas)), 0.06, rtol=1e-6)
    assert "fig11_theta_max_map" in study.figure_stems()["plot_summary"]
    assert len(study.shards) <= 16


def test_batched_fits_are_the_one_point_fits() -> None:
    """fit_polynomials over many sweeps gives fit_polynomial's coefficients and maxima."""
    from arcmax import sweep_arrays
    from arcmax.fit import fit_polynomial, fit_polynomials

    theta = np.radians(np.arange(1.8, 81.01, 0.9))
    arcs = np.array(
        [
            sweep_arrays(model, theta, n=n, p=p)["arc_length"]
            for model, p in (("linear", None), ("power", 0.3), ("quadratic", None))
            for n in (0.0, 0.1, 1.0, 10.0, 100.0)
        ]
    )
    for degree in (1, 2, 3, 5, 8):
        batch = fit_polynomials(theta, arcs, degree)
        for i, arc in enumerate(arcs):
            one = fit_polynomial(theta, arc, degree)
            np.testing.assert_allclose(
                batch.coefficients[i], one.coefficients, rtol=1e-8, atol=1e-12
            )
            np.testing.assert_allclose(
                batch.rms_residual[i], one.rms_residual, rtol=1e-8, atol=1e-15
            )
            if np.isnan(one.theta_max_rad):
                assert np.isnan(batch.theta_max_rad[i])
            else:
                assert abs(batch.theta_max_rad[i] - one.theta_max_rad) < 1e-10
    assert round(float(fit_polynomials(theta, arcs[[2]], 3).theta_max_deg[0]), 2) == 56.73
