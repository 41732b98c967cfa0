"""The how-to "Add a drag model" (docs/how-to/add-drag-model.md), in a copy of the project.

The new model is cubic drag, F/m = -n |v|^2 v (p = 3): one row of the models table, then
``python -m arcmax.models`` to rewrite the schemas' model enums.  Nothing else is edited, and
the API, the config validation and a whole study (sweeps, optima, fits, maxima, every figure,
the Findings) take it.  Its optimum must equal that of model power at p = 3, which the
engine computes by the same hodograph quadrature (a second path through the API, to 1e-9
degrees), and its row in the study's maxima must match the API's.
"""

from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
PROJECT = ("Snakefile", "workflow", "config", "profiles", "src", "tests", "pyproject.toml")
ROW = """\
    DragModel(
        name="cubic",
        exponent=3.0,
        method="hodograph-quadrature, quadrature speed",
        label="cubic",
        colour="#e66101",
    ),
"""
STUDY = """\
study: cubic
g: 1.0
grid:
  model: [linear, cubic]
  n: [0.5, 2.0]
  v0: [1.0]
angles: {start: 2.0, stop: 88.0, step: 2.0}
fit:
  degrees: [3]
plots:
  trajectory_angles: [30, 60]
  featured: {n: 0.5, v0: 1.0}
"""


def changed_files(a: Path, b: Path) -> list[str]:
    """Files of :data:`PROJECT` that differ between two trees (added, removed or changed)."""
    out = []

    def walk(c: filecmp.dircmp, prefix: str) -> None:
        out.extend(prefix + n for n in c.left_only + c.right_only + c.diff_files)
        for name, sub in c.subdirs.items():
            walk(sub, f"{prefix}{name}/")

    for name in PROJECT:
        if (a / name).is_dir():
            ignore = ["__pycache__", ".hypothesis"]
            walk(filecmp.dircmp(a / name, b / name, ignore=ignore), f"{name}/")
        elif not filecmp.cmp(a / name, b / name, shallow=False):
            out.append(name)
    return sorted(out)


@pytest.fixture(scope="module")
def project(tmp_path_factory) -> Path:
    where = tmp_path_factory.mktemp("add_model")
    for name in PROJECT:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(
                src, where / name, ignore=shutil.ignore_patterns("__pycache__", ".hypothesis")
            )
        else:
            shutil.copy2(src, where / name)
    models = where / "src" / "arcmax" / "models.py"
    text = models.read_text(encoding="utf-8")
    anchor = '    DragModel(\n        name="power",'
    assert text.count(anchor) == 1
    models.write_text(text.replace(anchor, ROW + anchor), encoding="utf-8")
    done = run([sys.executable, "-m", "arcmax.models", str(where)], where)
    assert "rewrote the model enum" in done.stdout, done.stdout + done.stderr
    return where


def run(args: list[str], cwd: Path, timeout: int = 900) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(cwd / "src")}
    env.pop("SNAKEMAKE_PROFILE", None)
    return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)


def test_following_the_readme_touches_one_file_and_the_generated_schemas(project) -> None:
    assert changed_files(ROOT, project) == [
        "src/arcmax/models.py",
        "workflow/schemas/config.schema.yaml",
        "workflow/schemas/grid_sheet.schema.yaml",
    ]


def test_the_models_tests_pass_unedited_with_the_new_row(project) -> None:
    done = run(
        [sys.executable, "-m", "pytest", "-v", "-p", "no:cacheprovider", "tests/test_models.py"],
        project,
    )
    assert done.returncode == 0, done.stdout[-3000:]
    assert "test_every_model_of_the_table_meets_the_stated_accuracy[cubic" in done.stdout


def test_the_api_takes_the_new_model(project) -> None:
    code = textwrap.dedent(
        """
        import arcmax
        a = arcmax.optimum("cubic", n=0.5)
        b = arcmax.optimum("power", n=0.5, p=3.0)
        print(a["theta_max_deg"], b["theta_max_deg"], a["p"])
        """
    )
    done = run([sys.executable, "-c", code], project)
    assert done.returncode == 0, done.stderr
    cubic, power, p = (float(x) for x in done.stdout.split())
    assert p == 3.0
    assert cubic == pytest.approx(power, abs=1e-9)


def test_a_study_of_the_new_model_runs(project) -> None:
    (project / "cubic.yaml").write_text(STUDY, encoding="utf-8")
    done = run(
        [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", "cubic.yaml"],
        project,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    maxima = pd.read_parquet(project / "results" / "cubic" / "maxima.parquet")
    cubic = maxima[maxima["model"] == "cubic"].sort_values("n")
    assert cubic["p"].tolist() == [3.0, 3.0]
    assert cubic["beta"].tolist() == [0.5, 2.0]
    figures = {p.name for p in (project / "results" / "cubic" / "figures").glob("*.png")}
    assert {"trajectories_cubic.png", "arc_length_cubic.png"} <= figures
    code = "import arcmax; print(arcmax.optimum('cubic', n=0.5)['theta_max_deg'])"
    api = float(run([sys.executable, "-c", code], project).stdout)
    assert cubic["theta_max_deg"].iloc[0] == pytest.approx(api, abs=1e-9)
