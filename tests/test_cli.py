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
        (["sweep", "--model", "linear", "--angles", "0:10:1"], ["(0, 90]", "start = 0.0"]),
        (["sweep", "--model", "linear", "--angles", "0,10"], ["(0, 90]", "got 0;"]),
        (["sweep", "--model", "linear", "--angles", "10:95:5"], ["(0, 90]", "95.0"]),
        (["sweep", "--model", "linear", "--angles", "10:5:1"], ["start must be <= stop"]),
        (["sweep", "--model", "linear", "--angles", "1:5:0"], ["step = 0.0", "must be > 0"]),
        (["sweep", "--model", "linear", "--angles", "1:5:0.3"], ["whole number", "--angles"]),
        # the config's cap on angles (arcmax.study.MAX_ANGLES), before any array is built
        (["sweep", "--model", "linear", "--angles", "0.001:90:1e-9"], ["at most 100000"]),
        (["sweep", "--model", "linear", "--angles", "1:90:1e-5"], ["8900001", "at most"]),
        (["optimum", "--model", "vacuum", "--n", "1"], ["--n 1:", "no drag"]),
        (["optimum", "--model", "linear", "--n", "1", "--p", "2"], ["--p 2:", "only model"]),
        (["verify", "missing.tar.gz"], ["missing.tar.gz", "no such file"]),
        (["sweep", "--model", "linear", "--angles", "1:5:x"], ["numbers"]),
        (["sweep", "--model", "linear", "--angles", "1:5:1", "-o", "x.txt"], [".parquet or .csv"]),
        (["verify"], ["archive"]),
        ([], ["command"]),
        # Python's float reads these as 10 and 5: a number is digits, dot and exponent only.
        (["optimum", "--model", "linear", "--n", "1_0"], ["--n", "invalid number", "'1_0'"]),
        (["optimum", "--model", "linear", "--v0", "\u0665"], ["--v0", "invalid number"]),
        (["sweep", "--model", "linear", "--angles", "1_0,20"], ["'1_0,20'", "degrees"]),
        (["sweep", "--model", "linear", "--angles", "1:2_0:1"], ["numbers", "'1:2_0:1'"]),
        (["optimum", "--model", "linear", "--n", "infinity"], ["n must be a finite"]),
        # the model given as a word, where it is an option (argparse named only --model)
        (["optimum", "linear", "--n", "0.2"], ["option", "arcmax optimum --model linear"]),
        (["sweep", "power", "--p", "2"], ["arcmax sweep --model power"]),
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


def test_no_numpy_reprs_in_errors(capsys):
    for spec in ("0:90:1", "0,45", "45:95:1", "1:90:0"):
        assert main(["sweep", "--model", "linear", "--angles", spec]) == 2
        assert "np.float64" not in capsys.readouterr().err


def test_sweep_lists_the_angles_as_asked(tmp_path):
    target = tmp_path / "s.csv"
    assert (
        main(["sweep", "--model", "linear", "--n", "1", "--angles", "30,45,60", "-o", str(target)])
        == 0
    )
    text = target.read_text()
    assert "29.99999" not in text and "59.99999" not in text
    assert pd.read_csv(target)["theta_deg"].tolist() == [30.0, 45.0, 60.0]


def test_tables_carry_units(capsys):
    assert main(["optimum", "--model", "linear", "--n", "1"]) == 0
    lines = {line.split()[0]: line.split()[2:] for line in capsys.readouterr().out.splitlines()}
    assert lines["theta_max_deg"] == ["deg"] and lines["range"] == ["m"]
    assert lines["n"] == ["1/s"] and lines["flight_time"] == ["s"]
    assert main(["sweep", "--model", "quadratic", "--n", "1", "--angles", "30,60"]) == 0
    units = capsys.readouterr().out.splitlines()[1].split()
    assert units == ["(rad)", "(deg)", "(m)", "(s)", "(m)", "(m)", "(m/s)", "(deg)"]


def test_help_version_and_subcommand_help():
    out = run("--help")
    assert out.returncode == 0 and "``" not in out.stdout and "examples:" in out.stdout
    assert "optimum" in out.stdout and "verify" in out.stdout
    version = run("--version")
    assert version.returncode == 0
    from arcmax import __version__

    assert version.stdout.strip() == f"arcmax {__version__}"
    for command in ("optimum", "sweep", "verify"):
        sub = run(command, "--help")
        assert sub.returncode == 0 and "example" in sub.stdout and "``" not in sub.stdout


def test_json_is_strict(monkeypatch, capsys):
    import arcmax.api

    real = arcmax.api.optimum

    def unbounded(*args, **kwargs):
        return {**real(*args, **kwargs), "theta_max_uncertainty_deg": float("inf")}

    monkeypatch.setattr(arcmax.api, "optimum", unbounded)
    assert main(["optimum", "--model", "linear", "--n", "1", "--json"]) == 0
    text = capsys.readouterr().out
    assert "Infinity" not in text
    assert json.loads(text)["theta_max_uncertainty_deg"] is None


def test_bad_argument_in_a_real_process():
    out = run("optimum", "--model", "linear", "--n", "-1")
    assert out.returncode == 2
    line = out.stderr.strip()
    assert line.startswith("arcmax: error: ") and len(line.splitlines()) == 1
    assert line.endswith("n must be >= 0, got -1.0")


def test_range_objective(capsys):
    assert main(["optimum", "--model", "vacuum", "--objective", "range", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["objective"] == "range"
    assert result["theta_max_deg"] == pytest.approx(45.0, abs=1e-6)  # vacuum: 45 degrees


def test_check_config_names_file_and_line_of_a_yaml_error(tmp_path, capsys):
    """Snakemake's message for a broken --configfile names neither file nor line; ours does."""
    from pathlib import Path

    repo = Path(__file__).resolve().parents[1]
    bad = tmp_path / "broken.yaml"
    bad.write_text("study: broken\ngrid:\n  model: [linear\n  n: [1.0]\n")
    import os

    cwd = os.getcwd()
    os.chdir(repo)
    try:
        assert main(["check-config", str(bad)]) == 2
        err = capsys.readouterr().err
        assert f"{bad}:4:4: not valid YAML" in err and err.count("\n") == 1
        twice = tmp_path / "twice.yaml"
        twice.write_text("study: twice\ng: 1.0\ng: 2.0\n")
        assert main(["check-config", str(twice)]) == 2
        err = capsys.readouterr().err
        assert f"{twice}:3:1: not valid YAML: key 'g' given twice" in err, err
        good = main(["check-config", "config/studies/survey.yaml"])
        out = capsys.readouterr().out
        assert good == 0 and "study 'survey'" in out and "78 points" in out
        value = tmp_path / "value.yaml"
        value.write_text("study: v\ng: -1.0\n")
        assert main(["check-config", str(value)]) == 2
        assert "g = -1.0: must be > 0" in capsys.readouterr().err
    finally:
        os.chdir(cwd)


@pytest.mark.parametrize(
    ("args", "shown"),
    [
        # Rounded to 12 digits, the refused angle had read "got 90".
        (
            ["sweep", "--model", "linear", "--n", "1", "--angles", "90.0000000000001"],
            "got 90.0000000000001;",
        ),
        # The count of a step of 1e-300 had filled 300 digits.
        (
            ["sweep", "--model", "linear", "--n", "1", "--angles", "10:80:1e-300"],
            "gives about 7e+301 angles",
        ),
        (
            ["sweep", "--model", "linear", "--n", "1", "--angles", "10:80:0.0001"],
            "gives 700001 angles",
        ),
        # %g had shown beta = 1000001 as 1e+06, the limit it exceeds.
        (["optimum", "--model", "quadratic", "--n", "1000001"], "beta = n*v0**p/g = 1000001 "),
    ],
)
def test_refusals_show_the_value_refused(args, shown, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert shown in err and len(err) < 300, err


@pytest.mark.parametrize(
    ("text", "value"),
    [("1", 1.0), ("-2", -2.0), (".5", 0.5), ("5.", 5.0), ("1e-3", 1e-3), ("2.5E+2", 250.0)],
)
def test_numbers_in_every_plain_spelling_are_read(text, value, capsys):
    assert main(["optimum", "--model", "linear", "--n", "1", "--v0", text, "--json"]) == (
        0 if value > 0 else 2
    )
    out, err = capsys.readouterr()
    if value > 0:
        assert json.loads(out)["v0"] == value
    else:
        assert "v0 must be > 0" in err
