"""Units: g is never a silent 1, and from a real ball to the drag strength n.

Kinds of check: exact closed forms (n of a ball chosen so that n = 1; the optimum depends only
on beta = n v0^p / g), published values with their source (a raindrop's terminal speed,
Gunn & Kinzer 1949), and hand-computed values (the baseball's n, worked out in the comment).
"""

import json
import math
import warnings
from pathlib import Path

import pytest

import arcmax
from arcmax.cli import main
from arcmax.projectiles import PROJECTILES, STANDARD_GRAVITY, projectile

REPO = Path(__file__).resolve().parents[1]


# --- the API: a launch speed without g warns -------------------------------------------------


@pytest.mark.parametrize(
    "call",
    [
        lambda: arcmax.optimum("quadratic", n=0.14, v0=10),
        lambda: arcmax.sweep("quadratic", theta_deg=[45], n=0.14, v0=10),
        lambda: arcmax.sweep_arrays("quadratic", theta_deg=[45], n=0.14, v0=10),
        lambda: arcmax.optima("quadratic", n=[0.14, 0.2], v0=10),
    ],
)
def test_a_speed_without_g_warns_that_g_is_one(call):
    with pytest.warns(arcmax.UnitsWarning, match=r"g = 1.*g=9\.81"):
        call()


def test_given_g_or_the_dimensionless_problem_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        si = arcmax.optimum("quadratic", n=0.14, v0=10, g=9.81)
        unit = arcmax.optimum("quadratic", n=0.14, v0=10, g=1)
        # No v0 and no g: the paper's dimensionless problem, n = beta.
        paper = arcmax.optimum("linear", n=1)
        arcmax.sweep("linear", theta_deg=[45], n=1)
        arcmax.optima("linear", n=[1.0], v0=1, g=1)
    # The numbers: 73.23 degrees with g = 1, 62.88 with g = 9.81.
    assert unit["theta_max_deg"] == pytest.approx(73.234078, abs=1e-5)
    assert si["theta_max_deg"] == pytest.approx(62.88, abs=5e-3)
    assert paper["theta_max_deg"] == pytest.approx(60.2995, abs=1e-4)  # the paper's value


def test_the_si_optimum_is_the_dimensionless_one_at_the_same_beta():
    # Closed-form scaling: theta* depends on beta = n v0^2 / g alone.
    si = arcmax.optimum("quadratic", n=0.14, v0=10, g=9.81)
    same = arcmax.optimum("quadratic", n=0.14 * 10**2 / 9.81, g=1)
    assert si["beta"] == pytest.approx(same["beta"], rel=1e-15)
    assert si["theta_max_deg"] == pytest.approx(same["theta_max_deg"], abs=1e-8)
    # lengths scale with v0^2 / g
    assert si["arc_length_max"] == pytest.approx(same["arc_length_max"] * 100 / 9.81, rel=1e-10)


# --- the CLI: a notice on stderr, never an error of two lines --------------------------------


def test_cli_notice_when_g_is_left_out(capsys):
    assert main(["optimum", "--model", "quadratic", "--n", "0.14", "--v0", "10"]) == 0
    captured = capsys.readouterr()
    assert "73.23407" in captured.out
    notice = captured.err.strip()
    assert len(notice.splitlines()) == 1
    assert "g = 1" in notice and "--g 9.81" in notice
    assert (
        main(["optimum", "--model", "quadratic", "--n", "0.14", "--v0", "10", "--g", "9.81"]) == 0
    )
    captured = capsys.readouterr()
    assert captured.err == "" and "62.88" in captured.out
    assert main(["sweep", "--model", "linear", "--n", "1", "--angles", "45"]) == 0
    assert "--g 9.81" in capsys.readouterr().err
    assert main(["optimum", "--model", "vacuum"]) == 0  # nothing given: nothing to say
    assert capsys.readouterr().err == ""


def test_cli_help_states_the_units(capsys):
    for command in ("optimum", "sweep"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        text = capsys.readouterr().out
        assert "9.81" in text and "dimensionless" in text, command


# --- from a ball to n -------------------------------------------------------------------------


def test_drag_strength_closed_form():
    # rho C_d pi d^2 / (8 m) = 1 for rho = C_d = d = 1 and m = pi / 8.
    n = arcmax.quadratic_drag_strength(
        mass=math.pi / 8, diameter=1.0, drag_coefficient=1.0, air_density=1.0
    )
    assert n == pytest.approx(1.0, rel=1e-15)
    # n is linear in rho, C_d and d^2, and inversely so in m
    base = dict(mass=0.5, diameter=0.1, drag_coefficient=0.4, air_density=1.2)
    n0 = arcmax.quadratic_drag_strength(**base)
    assert arcmax.quadratic_drag_strength(**{**base, "diameter": 0.2}) == pytest.approx(4 * n0)
    assert arcmax.quadratic_drag_strength(**{**base, "mass": 1.0}) == pytest.approx(n0 / 2)


def test_baseball_by_hand():
    # 0.0737^2 = 0.00543169; x pi = 0.0170642; x 1.225 x 0.35 = 0.00731627; / (8 x 0.145)
    # = 0.0063071 1/m.
    assert PROJECTILES["baseball"].n == pytest.approx(0.0063071, rel=2e-5)
    assert arcmax.PROJECTILES["baseball"] is PROJECTILES["baseball"]


def test_raindrop_falls_at_its_measured_terminal_speed():
    # Published: a 2.0 mm drop falls at 6.49 m/s (Gunn & Kinzer, J. Meteorol. 6, 243, 1949);
    # at terminal speed the drag balances gravity, n v_t^2 = g.  Their air (20 degC, 1013
    # hPa) is 1.7% thinner than the table's sea-level 1.225 kg/m^3: agreement within 1%.
    assert PROJECTILES["raindrop"].terminal_speed() == pytest.approx(6.49, rel=0.01)
    assert PROJECTILES["raindrop"].mass == pytest.approx(4.18879e-6, rel=1e-5)


def test_every_projectile_names_its_source():
    assert set(PROJECTILES) == {"baseball", "golf_ball", "ping_pong_ball", "shot_put", "raindrop"}
    for ball in PROJECTILES.values():
        assert ball.source and any(ch.isdigit() for ch in ball.source), ball.name
        assert 0 < ball.drag_coefficient < 1
    assert projectile("Ping-Pong ball") is PROJECTILES["ping_pong_ball"]
    with pytest.raises(ValueError, match=r"unknown projectile 'football'.*baseball"):
        projectile("football")


@pytest.mark.parametrize(
    ("key", "value"),
    [("mass", 0.0), ("diameter", -1.0), ("drag_coefficient", math.nan), ("air_density", "x")],
)
def test_drag_strength_refuses_bad_input(key, value):
    args = dict(mass=0.1, diameter=0.05, drag_coefficient=0.4, air_density=1.2)
    with pytest.raises(ValueError, match=f"{key} must be a finite number > 0"):
        arcmax.quadratic_drag_strength(**{**args, key: value})


def test_cli_projectile_gives_the_optimum_of_its_n(capsys):
    args = ["optimum", "--projectile", "baseball", "--v0", "40", "--g", "9.81", "--json"]
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    want = arcmax.optimum("quadratic", n=PROJECTILES["baseball"].n, v0=40, g=9.81)
    assert out["model"] == "quadratic"
    assert out["n"] == want["n"] and out["theta_max_deg"] == want["theta_max_deg"]


def test_cli_drag_command(capsys):
    assert main(["drag", "--projectile", "ping_pong_ball", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    # 1.225 x 0.47 x pi x 0.04^2 / (8 x 0.0027) = 0.133983 1/m
    assert row["n"] == pytest.approx(0.133983, rel=1e-5)
    assert "ITTF" in row["source"]
    assert main(["drag", "--mass", "0.125", "--diameter", "1", "--cd", "1", "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["n"] == pytest.approx(1.225 * math.pi, rel=1e-14)  # rho pi d^2 / (8 m)
    assert main(["drag"]) == 0
    text = capsys.readouterr().out
    for name in PROJECTILES:
        assert name in text
    assert "Gunn" in text and "1/m" in text
    assert STANDARD_GRAVITY == 9.80665


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["optimum", "--projectile", "baseball", "--v0", "40"], ["--g", "SI"]),
        (["optimum", "--projectile", "baseball", "--g", "9.81"], ["--v0"]),
        (["optimum", "--projectile", "baseball", "--n", "1", "--v0", "1", "--g", "9.81"], ["--n"]),
        (["optimum", "--projectile", "golf_ball", "--model", "linear"], ["quadratic"]),
        (["optimum", "--n", "1"], ["--model is required", "--projectile"]),
        (["drag", "--mass", "1"], ["--diameter", "--cd"]),
        (["drag", "--mass", "0", "--diameter", "1", "--cd", "1"], ["--mass must be", "got 0"]),
        (["drag", "--projectile", "baseball", "--mass", "1"], ["not both"]),
        (["drag", "--projectile", "football"], ["unknown projectile"]),
    ],
)
def test_cli_projectile_refusals(args, words, capsys):
    try:
        code = main(args)
    except SystemExit as stop:
        code = stop.code
    assert code == 2
    message = capsys.readouterr().err.strip()
    assert len(message.splitlines()) == 1, message
    for word in words:
        assert word in message, (word, message)


# --- a study over p with fixed n ----------------------------------------------------------------


def _study_warnings(tmp_path, monkeypatch, capsys, grid):
    from arcmax.cli import check_config

    path = tmp_path / "study.yaml"
    path.write_text(f"study: exps\ng: 9.81\ngrid:\n{grid}")
    monkeypatch.chdir(REPO)
    check_config(str(path))
    return [line for line in capsys.readouterr().err.splitlines() if "warning" in line]


def test_a_study_over_p_with_fixed_n_warns(tmp_path, monkeypatch, capsys):
    # The study: n = 0.004-0.006, v0 = 40, p = 1..3 gave a map of a few diagonals.
    grid = "  model: [power]\n  n: [0.004, 0.005, 0.006]\n  v0: [40.0]\n  p: [1.0, 2.0, 3.0]\n"
    (line,) = _study_warnings(tmp_path, monkeypatch, capsys, grid)
    assert "fixed n" in line and "grid.beta" in line and "Fig. 11" in line
    # The same study in beta, and a grid at v0 = 1 (beta = n / g at every p), do not warn.
    beta = grid.replace("n: [0.004, 0.005, 0.006]", "beta: [0.1, 1.0, 10.0]")
    assert _study_warnings(tmp_path, monkeypatch, capsys, beta) == []
    unit = grid.replace("v0: [40.0]", "v0: [1.0]")
    assert _study_warnings(tmp_path, monkeypatch, capsys, unit) == []
