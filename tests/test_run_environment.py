"""Where a run starts: the interpreter's path and the working directory.

Problems that Snakemake would report only as a failed job or a bare traceback are stopped
before any job, in one line that names the cause and the way round it.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from workflow_helpers import make_project, run_snakemake

from arcmax.study import interpreter_path_problem


def test_an_interpreter_path_with_a_space_is_named() -> None:
    assert interpreter_path_problem("/usr/bin/python3") is None
    problem = interpreter_path_problem("/home/a b/clone/.venv/bin/python")
    assert "(/home/a b/clone/.venv/bin/python)" in problem
    assert "snakemake/snakemake#2645" in problem and "UV_PROJECT_ENVIRONMENT" in problem


def test_a_clone_whose_interpreter_path_has_a_space_stops_before_any_job(tmp_path: Path) -> None:
    """Every job failed with '/usr/bin/bash: .../my: No such file or directory' (rc 127)."""
    project = make_project(tmp_path / "project")
    spaced = tmp_path / "my clone"
    spaced.mkdir()
    (spaced / "venv").symlink_to(sys.prefix)
    python = spaced / "venv" / "bin" / Path(sys.executable).name
    done = subprocess.run(
        [str(python), "-m", "snakemake", "--cores", "2", "results/paper/maxima.parquet"],
        cwd=project,
        capture_output=True,
        text=True,
        timeout=300,
        env={k: v for k, v in os.environ.items() if k != "SNAKEMAKE_PROFILE"},
    )
    assert done.returncode != 0
    lines = [s for s in done.stderr.splitlines() if s.startswith("arcmax: ")]
    assert lines and lines[0].startswith("arcmax: the Python interpreter's path has a space")
    assert "rule " not in done.stdout + done.stderr  # no job was started
    assert not (project / "results").exists()


def test_a_working_directory_without_config_says_why(tmp_path: Path) -> None:
    project = make_project(tmp_path / "project")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    done = run_snakemake(project, "-n", "--cores", "2", "-d", str(elsewhere))
    assert done.returncode != 0
    assert (
        f"arcmax: config error: config/config.yaml: not found in the working directory "
        f"{elsewhere}: config paths are relative to the working directory (-d/--directory "
        "sets it)" in done.stderr
    )
    assert "Traceback" not in done.stderr
