"""Test configuration shared by all test modules."""

from workflow_fixtures import small_results, small_run  # noqa: F401 - session fixtures
