"""Test configuration shared by all test modules."""

from workflow_fixtures import small_results, small_run  # noqa: F401 - session fixtures


def pytest_configure(config):
    """The ``slow`` marker: tests against a real SLURM cluster (``-m "not slow"`` skips them)."""
    config.addinivalue_line("markers", "slow: needs minutes (a real SLURM cluster)")
