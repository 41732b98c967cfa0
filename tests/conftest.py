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
        "test_deploy",
        "test_docs_site",
        "test_keep_sweeps",
        "test_report",
        "test_slurm",
        "test_slurm_accounting",
        "test_workflow",
        "test_workflow_hardening",
    }
)


#: Single slow tests in the other modules (``module::function``, every parametrisation): the
#: ones that run Snakemake, and the few against high-precision references (mpmath at 40
#: digits, DOP853 at rtol 1e-13) or at 10^5 points that take seconds each.
SLOW_TESTS = frozenset(
    {
        "test_config_validation::test_bad_config_stops_snakemake_with_one_message",
        "test_config_validation::test_yaml_key_given_twice_in_a_study_file_stops_snakemake",
        "test_config_validation::test_yaml_syntax_error_in_default_config_stops_snakemake_with_file_and_line",
        "test_config_validation::test_a_range_study_dry_runs_and_prints_its_size_once",
        "test_uncertainty::test_uncertainty_bounds_the_error",
        "test_uncertainty::test_near_the_vertical_the_optimum_holds_its_accuracy",
        "test_accuracy::test_against_mpmath",
        "test_accuracy::test_repaired_power_points_against_mpmath",
        "test_accuracy::test_optimum_angle_against_reference",
        "test_engine_strong_drag::test_strong_drag_against_mpmath",
        "test_optimum_batched::test_the_two_pass_bracket_finds_the_whole_grids_argmax",
        "test_plots::test_trajectory_figures_have_no_blank_bands_and_keep_their_panels",
        "test_plots::test_summary_figures_at_1e5_points_are_fast_and_legible",
        "test_plots::test_fig4_wraps_into_at_most_three_columns_and_keeps_its_title",
        "test_trajectory::test_a_path_beyond_the_step_budget_is_refused_with_a_message",
        "test_reruns::test_engine_changes_and_version_bumps_rerun_the_shards",
        "test_run_environment::test_a_clone_whose_interpreter_path_has_a_space_stops_before_any_job",
        "test_run_environment::test_a_working_directory_without_config_says_why",
        "test_study_ownership::test_a_study_file_without_a_name_never_touches_the_default_study",
        "test_study_ownership::test_another_study_file_under_the_same_name_is_refused_then_overwrites",
        "test_study_ownership::test_the_same_study_file_edited_keeps_its_folder",
        "test_study_ownership::test_a_target_of_another_study_is_refused",
        "test_study_ownership::test_the_refusal_names_the_other_studys_file",
    }
)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if item.module is None:
            continue
        module = item.module.__name__.rpartition(".")[2]
        name = getattr(item, "originalname", item.name)
        if module in SLOW_MODULES or f"{module}::{name}" in SLOW_TESTS:
            item.add_marker(pytest.mark.slow)
