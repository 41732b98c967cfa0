"""Command line: ``arcmax optimum``, ``arcmax sweep``, ``arcmax drag`` and ``arcmax verify``.

Bad arguments exit with status 2 and a one-line message on stderr, never a traceback; a
numerical failure exits with status 1; an archive that fails verification exits with status 1
and one line per problem.  ``--json`` prints strict JSON: a non-finite number, should one
occur, is ``null``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from arcmax.models import FREE_MODEL, MODEL_EXPONENTS, MODEL_TABLE, MODELS, P_RANGE

DESCRIPTION = """\
arcmax: the launch angle that maximises a projectile's arc length, in vacuum and in media
with drag F/m = -n |v|^(p-1) v. Everything depends on the drag number beta = n v0^p / g.
Angles are in degrees; v0 in m/s, g in m/s^2, n in SI units (1/s for linear, 1/m for
quadratic drag). g is 1 unless --g is given: the paper's dimensionless units, where v0 = g = 1
set the scale and n is beta. For SI numbers give --g 9.81; a --v0 or --n without --g prints
a one-line notice on stderr saying that g = 1 was used."""

EPILOG = """\
examples:
  arcmax optimum --model linear --n 1 --v0 1 --g 1
  arcmax optimum --projectile baseball --v0 40 --g 9.81
  arcmax optimum --model power --n 1 --v0 1 --g 1 --p 1.5 --json
  arcmax sweep --model quadratic --n 0.01 --v0 20 --g 9.81 --angles 5:85:5
  arcmax drag --projectile ping_pong_ball
  arcmax sweep --model linear --n 1 --angles 30,45,60 -o /tmp/sweep.csv
  arcmax verify results/paper.tar.gz

Run 'arcmax <command> --help' for a command's options.
Status: 0 success, 1 failed verification or numerical failure, 2 bad arguments.
"""

OPTIMUM_EPILOG = """\
The maximising angle theta* is the root of dL/dtheta = 0, with the flight at that angle.
It is accurate to 1e-5 degrees, or to the reported theta_max_uncertainty_deg where that is
larger: within a few hundredths of a degree of the vertical, where the maximum is flatter
than double precision resolves, it is the spread of angles that cannot be told apart from
it (typically 1e-9 degrees; up to a few 1e-3 at p = 0.25).

Units: SI (--g 9.81) or the paper's dimensionless ones (v0 = g = 1, n = beta), which are
used when --g is left out, with a notice on stderr if --v0 or --n was given.
--projectile takes n from a ball in sea-level air (see 'arcmax drag') and needs --v0 and --g.

examples:
  arcmax optimum --model linear --n 1 --v0 1 --g 1    # the paper's 60.2995 degrees
  arcmax optimum --model quadratic --n 0.14 --v0 10 --g 9.81   # a ping-pong ball, SI
  arcmax optimum --projectile baseball --v0 40 --g 9.81
  arcmax optimum --model vacuum --v0 20 --g 9.81      # 56.4658 degrees whatever v0 and g
  arcmax optimum --model power --n 0.5 --p 1.5 --json
  arcmax optimum --model linear --n 1 --objective range   # the angle of the longest range
"""

SWEEP_EPILOG = """\
--angles is start:stop:step in degrees with the stop included (it must be start plus a whole
number of steps; at most {max_angles} angles), or a comma list such as 30,45,60. The table
lists the angles as given.

Units as for 'arcmax optimum': --g 9.81 for SI numbers; left out, g = 1 (dimensionless).

examples:
  arcmax sweep --model linear --n 1 --v0 1 --g 1 --angles 1.8:81:0.9
  arcmax sweep --model quadratic --n 0.01 --v0 30 --g 9.81 --angles 10:80:10 -o sweep.parquet
  arcmax sweep --projectile golf_ball --v0 60 --g 9.81 --angles 5:85:5
"""

DRAG_EPILOG = """\
The drag strength of a sphere under quadratic drag, F/m = -n |v| v:
  n = rho C_d A / (2 m)  [1/m],  A = pi d^2 / 4
(m mass, d diameter, C_d drag coefficient, rho air density; 1.225 kg/m^3 is sea level in the
International Standard Atmosphere). Without options it lists the example projectiles, with
the source of each number; --projectile NAME shows one, --mass, --diameter and --cd compute
n for any ball. The drag number of a launch at v0 is beta = n v0^2 / g.

examples:
  arcmax drag
  arcmax drag --projectile baseball
  arcmax drag --mass 0.0577 --diameter 0.067 --cd 0.55     # a tennis ball
  arcmax optimum --model quadratic --n 0.0063 --v0 40 --g 9.81
"""

VERIFY_EPILOG = """\
Checks every member of a study archive (built by 'snakemake archive') against the sha256 and
size its manifest records. Prints OK, or one line per problem and exits with status 1.

example:
  arcmax verify results/paper.tar.gz
"""

#: Units of the numbers the CLI prints (the model-dependent unit of n is filled in per call).
UNITS = {
    "model": "",
    "objective": "",
    "n": "",
    "v0": "m/s",
    "g": "m/s^2",
    "p": "",
    "beta": "(dimensionless)",
    "theta_rad": "rad",
    "theta_deg": "deg",
    "theta_max_deg": "deg",
    "theta_max_rad": "rad",
    "theta_max_uncertainty_deg": "deg",
    "arc_length": "m",
    "arc_length_max": "m",
    "flight_time": "s",
    "range": "m",
    "max_height": "m",
    "impact_speed": "m/s",
    "impact_angle_deg": "deg",  # below the horizontal
}


def n_unit(p: float) -> str:
    """The SI unit of the drag strength n in ``F/m = -n |v|^(p-1) v``: ``m^(1-p) s^(p-2)``."""
    if p == 1.0:
        return "1/s"
    if p == 2.0:
        return "1/m"
    if p == 0.0:
        return "(unused)"
    return f"m^{_plain(1.0 - p)} s^{_plain(p - 2.0)}"


def _plain(value: float) -> str:
    """A number as a user typed it: ``0`` not ``np.float64(0.0)``, ``1.5`` not ``1.5000001``."""
    return f"{float(value):.12g}"


def _number(text: str) -> float:
    """One number of the command line: digits with an optional dot and exponent (``1e-3``,
    ``.5``, ``-2``: :data:`arcmax.study.config.DECIMAL_NUMBER`), or inf/nan for the value
    checks to refuse by name; ValueError otherwise.  Python's ``float`` also takes ``1_0``
    (10) and other scripts' digits; the grid sheet refuses them."""
    from arcmax.study.config import DECIMAL_NUMBER, NOT_FINITE_NUMBER

    plain = text.strip()
    if not (DECIMAL_NUMBER.fullmatch(plain) or NOT_FINITE_NUMBER.fullmatch(plain)):
        raise ValueError(f"not a number: {text!r}")
    return float(plain)


# argparse names the type in its message: "invalid number value: '1_0'".
_number.__name__ = "number"


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"arcmax: error: {message}\n")


def parse_angles(spec: str) -> np.ndarray:
    """Parse ``start:stop:step`` (degrees, stop included) or a comma list into degrees.

    A range goes through :func:`arcmax.study.angle_grid_deg`, the rule the pipeline's
    ``angles`` config follows: it must close on ``stop`` and hold at most
    :data:`arcmax.study.MAX_ANGLES` angles (checked before any array is built), and each angle
    is the canonical float it spells (``1.8:81:0.9`` gives 89 angles, ``60.3`` exactly).
    A comma list keeps the user's numbers as typed, each in ``(0, 90]``.

    Raises
    ------
    ValueError
        One line naming ``--angles``, the value (as a plain number) and what is allowed.
    """
    from arcmax.params import shown_number
    from arcmax.study import MAX_ANGLES, ConfigError, angle_grid_deg

    spec = spec.strip()
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) != 3:
            raise ValueError(f"--angles must be start:stop:step in degrees, got {spec!r}")
        try:
            start, stop, step = (_number(x) for x in parts)
        except ValueError:
            raise ValueError(f"--angles must hold numbers, got {spec!r}") from None
        if not all(math.isfinite(x) for x in (start, stop, step)):
            raise ValueError(f"--angles must hold finite numbers, got {spec!r}")
        try:
            return np.array(angle_grid_deg(start, stop, step))
        except ConfigError as err:
            raise ValueError(str(err).replace("angles.", "--angles ")) from None
    items = [x.strip() for x in spec.split(",")]
    if len(items) > MAX_ANGLES:
        raise ValueError(f"--angles lists {len(items)} angles; at most {MAX_ANGLES} are allowed")
    try:
        degrees = [_number(x) for x in items]
    except ValueError:
        raise ValueError(
            f"--angles must be start:stop:step or a comma list of degrees, got {spec!r}"
        ) from None
    for value in degrees:
        if not (math.isfinite(value) and 0.0 < value <= 90.0):
            raise ValueError(
                f"--angles: got {shown_number(value)}; each angle must lie in (0, 90] deg"
            )
    return np.array(degrees)


def _medium_args(parser: argparse.ArgumentParser) -> None:
    from arcmax.projectiles import PROJECTILES

    parser.add_argument(
        "--model", choices=MODELS, help="drag model (required unless --projectile is given)"
    )
    parser.add_argument(
        "--n",
        type=_number,
        default=None,
        help="drag strength n >= 0 (1/s for linear, 1/m for quadratic; default 0)",
    )
    parser.add_argument(
        "--projectile",
        choices=tuple(PROJECTILES),
        help="quadratic drag of an example ball in sea-level air, n in 1/m ('arcmax drag'); "
        "needs --v0 and --g",
    )
    parser.add_argument("--v0", type=_number, default=None, help="launch speed, m/s (default 1)")
    parser.add_argument(
        "--g",
        type=_number,
        default=None,
        help="gravity, m/s^2: 9.81 for SI numbers (default 1, dimensionless units; a notice "
        "says so when --v0 or --n is given)",
    )
    parser.add_argument(
        "--p",
        type=_number,
        default=None,
        help=f"velocity exponent, model {FREE_MODEL!r} only ({P_RANGE[0]:g}-{P_RANGE[1]:g})",
    )


def _version() -> str:
    from arcmax import __version__

    return f"arcmax {__version__}"


def build_parser() -> argparse.ArgumentParser:
    """The ``arcmax`` argument parser."""
    from arcmax.study import MAX_ANGLES

    raw = argparse.RawDescriptionHelpFormatter
    parser = _Parser(prog="arcmax", description=DESCRIPTION, epilog=EPILOG, formatter_class=raw)
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(
        dest="command", required=True, parser_class=_Parser, metavar="command"
    )

    def command(name: str, help: str, description: str, epilog: str) -> argparse.ArgumentParser:
        return sub.add_parser(
            name, help=help, description=description, epilog=epilog, formatter_class=raw
        )

    opt = command(
        "optimum",
        help="the launch angle that maximises the arc length",
        description="The launch angle that maximises the arc length, and the flight there.",
        epilog=OPTIMUM_EPILOG,
    )
    _medium_args(opt)
    opt.add_argument(
        "--objective",
        choices=("arc_length", "range"),
        default="arc_length",
        help="what the angle maximises (default arc_length)",
    )
    opt.add_argument(
        "--json", action="store_true", help="print one JSON object (null: not finite)"
    )
    swp = command(
        "sweep",
        help="arc length, flight time, range, ... over launch angles",
        description="Arc length, flight time, range, apex height and impact over launch angles.",
        epilog=SWEEP_EPILOG.format(max_angles=MAX_ANGLES),
    )
    _medium_args(swp)
    swp.add_argument(
        "--angles", required=True, help="degrees: start:stop:step (stop included) or a,b,c"
    )
    swp.add_argument("-o", "--output", help="write Parquet (.parquet) or CSV (.csv) here")
    drag = command(
        "drag",
        help="the drag strength n of a ball in air, and example projectiles",
        description="The quadratic drag strength n = rho C_d A / (2 m) of a sphere, 1/m.",
        epilog=DRAG_EPILOG,
    )
    drag.add_argument("--projectile", help="one of the example projectiles")
    drag.add_argument("--mass", type=_number, help="mass m, kg")
    drag.add_argument("--diameter", type=_number, help="diameter d, m")
    drag.add_argument("--cd", type=_number, help="drag coefficient C_d (dimensionless)")
    drag.add_argument(
        "--air-density", type=_number, default=None, help="air density, kg/m^3 (default 1.225)"
    )
    drag.add_argument("--json", action="store_true", help="print JSON")
    ver = command(
        "verify",
        help="check a study archive against its manifest",
        description="Check a study archive against its manifest.",
        epilog=VERIFY_EPILOG,
    )
    ver.add_argument("archive", help="path to results/<study>.tar.gz")
    chk = command(
        "check-config",
        help="validate a study config as the pipeline would (YAML errors with file and line)",
        description=(
            "Validate a study config as `snakemake --configfile FILE` would, without running "
            "anything: YAML syntax (with file, line and column, which Snakemake's own message "
            "for a --configfile lacks), then every key, merged onto config/config.yaml as "
            "Snakemake merges it; prints the study's size. Run it from the repository root."
        ),
        epilog="example:\n  arcmax check-config config/studies/survey.yaml",
    )
    chk.add_argument("config", nargs="?", default=DEFAULT_CONFIG, help="a study config (YAML)")
    return parser


#: The notice printed after a result computed with g = 1 left implicit.
G_NOTICE = (
    "arcmax: note: --g not given, so g = 1 (dimensionless units: v0 = g = 1 set the scale, "
    "n is beta); for SI numbers add --g 9.81"
)


def _resolve_projectile(args: argparse.Namespace) -> None:
    """Fill in ``--model`` and ``--n`` from ``--projectile``; refuse what contradicts it."""
    if args.projectile is None:
        if args.model is None:
            raise ValueError(
                "--model is required (or --projectile, which implies --model quadratic)"
            )
        return
    from arcmax.projectiles import projectile

    ball = projectile(args.projectile)
    if args.model not in (None, "quadratic"):
        raise ValueError(
            f"--projectile {ball.name}: a ball's drag is quadratic; leave out --model "
            f"{args.model} or give --model quadratic"
        )
    if args.n is not None:
        raise ValueError(
            f"--projectile {ball.name} gives n = {ball.n:.6g} 1/m; leave out --n {_plain(args.n)}"
        )
    missing = [name for name in ("v0", "g") if getattr(args, name) is None]
    if missing:
        raise ValueError(
            f"--projectile {ball.name}: n = {ball.n:.6g} 1/m is in SI units, so give "
            f"{' and '.join('--' + m for m in missing)} in SI (e.g. --v0 40 --g 9.81)"
        )
    args.model, args.n = "quadratic", ball.n


def _medium(args: argparse.Namespace) -> dict[str, float | None]:
    """The engine's keyword arguments; refuses drag settings that the model would ignore.

    ``g`` left out is 1 (and ``v0`` 1): the caller prints :data:`G_NOTICE` after the result
    if ``--v0`` or ``--n`` was given without ``--g``.
    """
    _resolve_projectile(args)
    model = MODEL_TABLE[args.model]
    if not model.has_drag and args.n not in (None, 0.0):
        *others, last = [m.name for m in MODEL_TABLE.values() if m.has_drag]
        raise ValueError(
            f"--n {_plain(args.n)}: model {model.name!r} has no drag; leave out --n "
            f"or choose {', '.join(others)} or {last}"
        )
    if not model.free_exponent and args.p is not None:
        raise ValueError(
            f"--p {_plain(args.p)}: only model {FREE_MODEL!r} takes an exponent "
            f"(model {args.model!r} has a fixed one)"
        )
    return {
        "n": args.n or 0.0,
        "v0": 1.0 if args.v0 is None else args.v0,
        "g": 1.0 if args.g is None else args.g,
        "p": args.p,
    }


def _implicit_g(args: argparse.Namespace) -> bool:
    """Whether a result used g = 1 without ``--g`` while ``--v0`` or ``--n`` was given."""
    return args.g is None and (args.v0 is not None or args.n is not None)


def _drag(args: argparse.Namespace) -> int:
    """``arcmax drag``: the example projectiles, one of them, or n of a ball given by hand."""
    from arcmax.projectiles import (
        AIR_DENSITY,
        PROJECTILES,
        STANDARD_GRAVITY,
        projectile,
        quadratic_drag_strength,
    )

    by_hand = {"--mass": args.mass, "--diameter": args.diameter, "--cd": args.cd}
    given = [k for k, v in by_hand.items() if v is not None]
    rho = AIR_DENSITY if args.air_density is None else args.air_density
    if args.projectile is not None and given:
        raise ValueError(
            f"--projectile {args.projectile} and {', '.join(given)}: give a projectile or "
            "the ball's numbers, not both"
        )
    if given:
        if len(given) < len(by_hand):
            missing = [k for k in by_hand if k not in given]
            raise ValueError(f"drag: give {', '.join(missing)} too (with {', '.join(given)})")
        names = {"--mass": "mass", "--diameter": "diameter", "--cd": "drag_coefficient"}
        try:
            n = quadratic_drag_strength(
                mass=args.mass, diameter=args.diameter, drag_coefficient=args.cd, air_density=rho
            )
        except ValueError as err:
            for option, name in {**names, "--air-density": "air_density"}.items():
                err = ValueError(str(err).replace(f"{name} must", f"{option} must", 1))
            raise err from None
        rows = [
            {
                "name": "(given)",
                "mass": args.mass,
                "diameter": args.diameter,
                "drag_coefficient": args.cd,
                "air_density": rho,
                "n": n,
                "terminal_speed": math.sqrt(STANDARD_GRAVITY / n),
                "source": "",
            }
        ]
    else:
        if args.air_density is not None:
            raise ValueError(
                "--air-density goes with --mass, --diameter and --cd; the example projectiles "
                f"are in sea-level air ({AIR_DENSITY} kg/m^3)"
            )
        balls = [projectile(args.projectile)] if args.projectile else list(PROJECTILES.values())
        rows = [
            {
                "name": b.name,
                "mass": b.mass,
                "diameter": b.diameter,
                "drag_coefficient": b.drag_coefficient,
                "air_density": AIR_DENSITY,
                "n": b.n,
                "terminal_speed": b.terminal_speed(),
                "source": b.source,
            }
            for b in balls
        ]
    if args.json:
        print(json.dumps(rows if len(rows) > 1 else rows[0], allow_nan=False))
        return 0
    units = {
        "mass": "kg",
        "diameter": "m",
        "drag_coefficient": "",
        "air_density": "kg/m^3",
        "n": "1/m",
        "terminal_speed": "m/s (g = 9.80665)",
    }
    for i, row in enumerate(rows):
        if i:
            print()
        print(row["name"])
        for key, unit in units.items():
            print(f"  {key:<17} {row[key]:<12.6g} {unit}".rstrip())
        if row["source"]:
            print(f"  source: {row['source']}")
    return 0


def _units(result_p: float) -> dict[str, str]:
    return {**UNITS, "n": n_unit(result_p)}


def _print_optimum(result: dict, as_json: bool) -> None:
    if as_json:
        from arcmax.io import json_safe

        print(json.dumps(json_safe(result), allow_nan=False))
        return
    units = _units(float(result["p"]))
    width = max(map(len, result))
    for key, value in result.items():
        shown = f"{value:.10g}" if isinstance(value, float) else str(value)
        unit = units.get(key, "")
        print(f"{key:<{width}}  {shown:<16}  {unit}".rstrip())


def _print_sweep(frame, p: float) -> None:
    units = _units(p)
    text = frame.to_string(index=False, float_format=lambda x: f"{x:.10g}")
    header, *rows = text.splitlines()
    # A second header line with each column's unit, right-aligned under its name.
    cells, pos, line = [], 0, ""
    for name in frame.columns:
        end = header.index(name, pos) + len(name)
        unit = f"({units.get(name, '')})" if units.get(name) else ""
        cells.append((end, unit))
        pos = end
    for end, unit in cells:
        line = line.ljust(end - len(unit)) + unit if unit else line
    print(header)
    print(line.rstrip())
    for row in rows:
        print(row)


#: The default study's config, onto which Snakemake merges a --configfile.
DEFAULT_CONFIG = "config/config.yaml"
_SCHEMAS = ("workflow/schemas/config.schema.yaml", "workflow/schemas/grid_sheet.schema.yaml")


def check_config(path: str) -> str:
    """Validate the study config ``path`` as the pipeline would; return its summary line.

    The file is merged onto :data:`DEFAULT_CONFIG` the way ``snakemake --configfile`` merges
    it (a study file's grid replacing the default grid as a whole), then checked by
    :func:`arcmax.study.load_study`.  Raises ValueError with file and line for a YAML syntax
    error, or the one-line config error.
    """
    import copy

    import yaml
    from snakemake.utils import update_config

    from arcmax.study import (
        ConfigError,
        load_study,
        replace_grid,
        study_summary,
        yaml_syntax_error,
    )

    for name in (*_SCHEMAS, DEFAULT_CONFIG):
        if not Path(name).is_file():
            raise ValueError(f"check-config: {name} not found; run it from the repository root")
    for name in dict.fromkeys((DEFAULT_CONFIG, path)):
        problem = yaml_syntax_error(name)
        if problem:
            raise ValueError(problem)
    with open(DEFAULT_CONFIG, encoding="utf-8") as fh:
        config = yaml.safe_load(fh) or {}
    overlay: dict = {}
    if Path(path).resolve() != Path(DEFAULT_CONFIG).resolve():
        with open(path, encoding="utf-8") as fh:
            overlay = yaml.safe_load(fh) or {}
        if not isinstance(overlay, dict):
            raise ValueError(f"{path}: a config must be a mapping of keys at top level")
        update_config(config, copy.deepcopy(overlay))
    inherited = replace_grid(config, overlay)
    try:
        study = load_study(
            config,
            schema=_SCHEMAS[0],
            sheet_schema=_SCHEMAS[1],
            warn=lambda message: print(f"arcmax: warning: {message}", file=sys.stderr),
        )
    except ConfigError as err:
        raise ValueError(f"config error: {err}") from None
    return study_summary(study, inherited, [path])


def _run(args: argparse.Namespace) -> int:
    if args.command == "check-config":
        print(check_config(args.config))
        return 0
    if args.command == "verify":
        path = Path(args.archive)
        if not path.is_file():
            what = "is a folder" if path.is_dir() else "no such file"
            raise ValueError(f"verify: {args.archive}: {what}; give a study archive (.tar.gz)")
        from arcmax.data.verify import verify_archive

        problems = verify_archive(args.archive)
        for line in problems:
            print(line, file=sys.stderr)
        if problems:
            print(f"arcmax: {args.archive}: {len(problems)} problem(s)", file=sys.stderr)
            return 1
        print(f"{args.archive}: OK")
        return 0

    if args.command == "drag":
        return _drag(args)

    medium = _medium(args)
    if args.command == "optimum":
        from arcmax.api import optimum

        result = optimum(args.model, **medium, objective=args.objective)
        _print_optimum(result, args.json)
        if _implicit_g(args):
            print(G_NOTICE, file=sys.stderr)
        return 0

    from arcmax.api import sweep

    degrees = parse_angles(args.angles)
    frame = sweep(args.model, theta_deg=degrees, **medium)  # theta_deg: the angles as asked
    if args.output:
        from arcmax.io import write_table

        try:
            write_table(frame, args.output)
        except OSError as err:
            raise ValueError(f"-o {args.output}: cannot write it ({err.strerror})") from None
        print(f"arcmax: wrote {len(frame)} angles to {args.output}", file=sys.stderr)
    else:
        fixed = MODEL_EXPONENTS[args.model]
        _print_sweep(frame, float(fixed if fixed is not None else args.p))
    if _implicit_g(args):
        print(G_NOTICE, file=sys.stderr)
    return 0


def _positional_model(argv: Sequence[str]) -> str | None:
    """The model of ``arcmax optimum linear ...``, given where ``--model linear`` belongs."""
    if len(argv) >= 2 and argv[0] in ("optimum", "sweep") and argv[1] in MODELS:
        if not any(a == "--model" or a.startswith("--model=") for a in argv):
            return argv[1]
    return None


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``arcmax`` command; returns the exit status."""
    given = list(sys.argv[1:] if argv is None else argv)
    if (model := _positional_model(given)) is not None:
        print(
            f"arcmax: error: the model is an option: arcmax {given[0]} --model {model} ...",
            file=sys.stderr,
        )
        return 2
    args = build_parser().parse_args(given)
    try:
        return _run(args)
    except (ValueError, OSError) as err:
        print(f"arcmax: error: {err}", file=sys.stderr)
        return 2
    except (RuntimeError, ArithmeticError) as err:  # numerical failure: one line, no traceback
        print(f"arcmax: numerical failure: {err}", file=sys.stderr)
        return 1
    except MemoryError:
        print("arcmax: error: out of memory; ask for fewer angles", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
