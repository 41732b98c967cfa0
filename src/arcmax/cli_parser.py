"""The ``arcmax`` command's argument parser: its commands, options, help texts and the
parsing of numbers and angle lists (:func:`build_parser`, :func:`parse_angles`)."""

from __future__ import annotations

import argparse
import math

import numpy as np

from arcmax.cli_check import DEFAULT_CONFIG
from arcmax.models import FREE_MODEL, MODELS, P_RANGE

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


def _number(text: str) -> float:
    """One number of the command line: digits with an optional dot and exponent (``1e-3``,
    ``.5``, ``-2``: :data:`arcmax.study.yaml_read.DECIMAL_NUMBER`), or inf/nan for the value
    checks to refuse by name; ValueError otherwise.  Python's ``float`` also takes ``1_0``
    (10) and other scripts' digits; the grid sheet refuses them."""
    from arcmax.study.yaml_read import DECIMAL_NUMBER, NOT_FINITE_NUMBER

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
