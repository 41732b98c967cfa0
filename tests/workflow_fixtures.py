"""Shared fixtures: one end-to-end workflow run per test session, reused by many tests.

The run is the small study of ``tests/configs/small.yaml`` (the paper's angle grid over all
four models and two launch speeds), built with ``snakemake --cores 2 all archive`` in a copy
of the project under a temporary folder.  ``conftest.py`` imports these fixtures.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from workflow_helpers import make_project, run_snakemake

SMALL_CONFIG = "tests/configs/small.yaml"
SMALL_STUDY = "small"


@pytest.fixture(scope="session")
def small_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished run of the small study (with its archive); returns the project folder."""
    project = make_project(tmp_path_factory.mktemp("small_run"))
    done = run_snakemake(project, "--cores", "2", "all", "archive", configfile=SMALL_CONFIG)
    assert done.returncode == 0, done.stderr[-3000:]
    return project


@pytest.fixture(scope="session")
def small_results(small_run: Path) -> Path:
    """``results/small`` of :func:`small_run`."""
    return small_run / "results" / SMALL_STUDY
