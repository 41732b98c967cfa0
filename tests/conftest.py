"""Test configuration shared by all test modules."""

from __future__ import annotations

import pytest
from workflow_fixtures import small_results, small_run  # noqa: F401 - session fixtures

#: The end-to-end test modules: they run whole studies through Snakemake (locally, or
#: through the cluster executor plugins), open a browser, or build the documentation.
#: ``uv run pytest -m "not slow"`` leaves them out (tests/README.md).
SLOW_MODULES = frozenset(
    {
        "test_add_model",
        "test_archive",
        "test_cluster",
        "test_cluster_env",
        "test_crate",
        "test_docs_site",
        "test_report",
        "test_workflow",
        "test_workflow_hardening",
    }
)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if item.module is not None and item.module.__name__.rpartition(".")[2] in SLOW_MODULES:
            item.add_marker(pytest.mark.slow)
