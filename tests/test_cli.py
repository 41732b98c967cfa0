"""The ``arcmax`` command line, run as a user would run it."""

import json
import subprocess
import sys

import pandas as pd
import pytest

from arcmax.cli import main, parse_angles


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "arcmax.cli", *args], capture_output=True, text=True, check=False
    )


def test_optimum_json_is_the_papers_linear_optimum():
    out = run("optimum", "--model", "linear", "--n", "1", "--v0", "1", "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert str(result["theta_max_deg"]).startswith("60.2995")
    assert str(result["arc_length_max"]).startswith("0.6468493")
    for key in ("theta_max_rad", "flight_time", "range", "max_height", "beta"):
        assert key in result


def test_optimum_table(capsys):
    assert main(["optimum", "--model", "power", "--n", "1", "--p", "1.5", "--g", "9.81"]) == 0
    text = capsys.readouterr().out
    assert "theta_max_deg" in text and "beta" in text


def test_sweep_to_parquet_and_csv(tmp_path):
    for name in ("s.parquet", "s.csv"):
        target = tmp_path / name
        code = main(
            [
                "sweep",
                "--model",
                "linear",
                "--n",
                "1",
                "--v0",
                "1",
                "--angles",
                "1.8:81:0.9",
                "-o",
                str(target),
            ]
        )
        assert code == 0
        frame = pd.read_parquet(target) if name.endswith("parquet") else pd.read_csv(target)
        assert len(frame) == 89
        assert frame["theta_deg"].iloc[0] == pytest.approx(1.8)
        assert frame["theta_deg"].iloc[-1] == pytest.approx(81.0)
        assert frame["arc_length"].max() == pytest.approx(0.646849, abs=5e-7)


def test_sweep_prints_a_table(capsys):
    assert main(["sweep", "--model", "vacuum", "--angles", "30,45,60"]) == 0
    assert "arc_length" in capsys.readouterr().out


def test_angle_grid_includes_stop():
    degrees = parse_angles("1.8:81:0.9")
    assert len(degrees) == 89 and degrees[-1] == 81.0 and degrees[0] == 1.8
    assert parse_angles("0.5:90:0.5")[-1] == 90.0


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["optimum", "--model", "air"], ["--model", "air"]),
        (["optimum", "--model", "linear", "--n", "-1"], ["n must be >= 0", "-1"]),
        (["optimum", "--model", "linear", "--v0", "0"], ["v0 must be > 0"]),
        (["optimum", "--model", "linear", "--g", "abc"], ["--g", "abc"]),
        (["optimum", "--model", "power", "--n", "1"], ["p is required"]),
        (["optimum", "--model", "power", "--n", "1", "--p", "0"], ["p must be > 0"]),
        (["optimum", "--model", "linear", "--n", "nan"], ["n must be a finite"]),
        (["sweep", "--model", "linear", "--angles", "0:10:1"], ["(0, pi/2]", "0.0"]),
        (["sweep", "--model", "linear", "--angles", "10:95:5"], ["(0, pi/2]"]),
        (["sweep", "--model", "linear", "--angles", "10:5:1"], ["stop must be >= start"]),
        (["sweep", "--model", "linear", "--angles", "1:5:0"], ["step must be > 0"]),
        (["sweep", "--model", "linear", "--angles", "1:5:x"], ["numbers"]),
        (["sweep", "--model", "linear", "--angles", "1:5:1", "-o", "x.txt"], [".parquet or .csv"]),
        (["verify"], ["archive"]),
        ([], ["command"]),
    ],
)
def test_bad_arguments_exit_nonzero_with_one_line(args, words, capsys):
    try:
        code = main(args)
    except SystemExit as stop:  # argparse's own errors
        code = stop.code
    assert code == 2
    message = capsys.readouterr().err.strip()
    assert "Traceback" not in message
    assert len(message.splitlines()) == 1, message
    for word in words:
        assert word in message, (word, message)


def test_bad_argument_in_a_real_process():
    out = run("optimum", "--model", "linear", "--n", "-1")
    assert out.returncode == 2
    assert out.stderr.strip() == "arcmax: error: n must be >= 0, got -1.0"
