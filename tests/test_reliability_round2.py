"""Second attack on the release candidate: each case failed before its fix (strength 1 and 3:
closed forms and an independent step count; the rest are refusals with a clear message)."""

from __future__ import annotations

import gzip
import io
import json
import math
import tarfile
from pathlib import Path

import numpy as np
import pytest
import yaml

import arcmax
from arcmax.cli import main
from arcmax.data.archive import verify_archive
from arcmax.params import THETA_MIN_RAD
from arcmax.study import ConfigError, load_study

REPO = Path(__file__).resolve().parents[1]
SCHEMA = REPO / "workflow/schemas/config.schema.yaml"
SHEET_SCHEMA = REPO / "workflow/schemas/grid_sheet.schema.yaml"


def test_angles_in_degrees_below_the_smallest_are_refused(capsys) -> None:
    with pytest.raises(ValueError, match="theta_deg must be at least 1e-100 radians"):
        arcmax.sweep("linear", theta_deg=[1e-160], n=1.0)
    with pytest.raises(ValueError, match="theta_deg must be real numbers"):
        arcmax.sweep("linear", theta_deg=["30"], n=1.0)
    assert main(["sweep", "--model", "quadratic", "--n", "1", "--angles", "1e-300"]) == 2
    assert "at least 1e-100 radians" in capsys.readouterr().err
    # Just above the smallest angle the small-angle limit L/theta -> 2 v0^2/g holds (strength 1).
    smallest = math.degrees(THETA_MIN_RAD) * 2
    frame = arcmax.sweep("quadratic", theta_deg=[smallest], n=1.0)
    assert frame["arc_length"][0] / frame["theta_rad"][0] == pytest.approx(2.0, rel=1e-12)


def test_huge_integers_are_refused_not_overflowed() -> None:
    with pytest.raises(ValueError, match="n must be a finite real number"):
        arcmax.optimum("linear", n=10**400)


def test_stiff_trajectories_finish_and_land() -> None:
    """p = 0.25 under strong drag: the fall at terminal speed is stiff (it took DOP853 minutes);
    the path must end where the engine says (range 0 for the vertical throw)."""
    frame = arcmax.trajectory("power", np.pi / 2, n=10.0, p=0.25, samples=50)
    flight = arcmax.sweep("power", [np.pi / 2], n=10.0, p=0.25)["flight_time"][0]
    assert frame["t"].iloc[-1] == pytest.approx(flight, rel=1e-12)
    assert abs(frame["x"].iloc[-1]) < 1e-12 and frame["y"].iloc[-1] == 0.0
    height = arcmax.sweep("power", [np.pi / 2], n=10.0, p=0.25)["max_height"][0]
    assert (frame["y"] <= height * (1 + 1e-9)).all() and (frame["y"] >= -1e-12).all()


def test_a_path_beyond_the_step_budget_is_refused_with_a_message() -> None:
    with pytest.raises(RuntimeError, match="integration steps"):
        arcmax.trajectory("power", np.radians(89.0), n=1e6, p=0.25, samples=10)
    with pytest.raises(ValueError, match=r"samples must be an integer in \[2, 100000\]"):
        arcmax.trajectory("linear", 1.0, n=1.0, samples=10**12)


def _study(overlay: dict, tmp_path: Path):
    from snakemake.utils import update_config

    config = yaml.safe_load((REPO / "config/config.yaml").read_text())
    update_config(config, overlay)
    if "grid_sheet" in overlay:
        config.pop("grid", None)
    return load_study(config, SCHEMA, SHEET_SCHEMA, base_dir=tmp_path)


def test_an_empty_grid_sheet_is_one_config_error(tmp_path: Path) -> None:
    (tmp_path / "empty.tsv").write_text("")
    with pytest.raises(ConfigError, match="the file is empty"):
        _study({"grid_sheet": "empty.tsv"}, tmp_path)


def test_config_angles_below_the_smallest_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match=r"angles.start = 1e-160: must be at least"):
        _study({"angles": {"start": 1e-160, "stop": 1e-160, "step": 1.0}}, tmp_path)
    with pytest.raises(ConfigError, match=r"plots.trajectory_angles\[0\] = 1e-160"):
        _study({"plots": {"trajectory_angles": [1e-160, 30.0]}}, tmp_path)


def test_verify_reports_a_deeply_nested_manifest(tmp_path: Path) -> None:
    manifest = ("[" * 100_000 + "]" * 100_000).encode()
    raw = io.BytesIO()
    with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as gz:
        with tarfile.open(fileobj=gz, mode="w") as tar:
            info = tarfile.TarInfo("s/manifest.json")
            info.size = len(manifest)
            tar.addfile(info, io.BytesIO(manifest))
    path = tmp_path / "s.tar.gz"
    path.write_bytes(raw.getvalue())
    problems = verify_archive(path)
    assert any("unreadable manifest" in p for p in problems), problems
    assert json.dumps(problems)  # plain strings, no exception escaped


@pytest.mark.parametrize(("model", "p"), [("quadratic", None), ("power", 0.5), ("power", 3.0)])
def test_integrated_paths_land_at_the_engines_range(model: str, p: float | None) -> None:
    """The Radau path (an independent method) ends at the hodograph engine's range."""
    theta = np.radians([20.0, 60.0])
    frame = arcmax.trajectory(model, theta, n=2.0, p=p, samples=20)
    ends = frame.groupby("theta_rad")["x"].last().to_numpy()
    expected = arcmax.sweep(model, theta, n=2.0, p=p)["range"].to_numpy()
    assert ends == pytest.approx(expected, rel=1e-8)
