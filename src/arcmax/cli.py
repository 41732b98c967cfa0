"""Command line: ``arcmax optimum``, ``arcmax sweep``, ``arcmax drag`` and ``arcmax verify``.

Bad arguments exit with status 2 and a one-line message on stderr, never a traceback; a
numerical failure exits with status 1; an archive that fails verification exits with status 1
and one line per problem.  ``--json`` prints strict JSON: a non-finite number, should one
occur, is ``null``.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from arcmax.cli_check import check_config
from arcmax.cli_drag import drag_command
from arcmax.cli_parser import build_parser, parse_angles
from arcmax.models import FREE_MODEL, MODEL_EXPONENTS, MODEL_TABLE, MODELS

__all__ = ["build_parser", "check_config", "main", "n_unit", "parse_angles"]

#: Units of the numbers the CLI prints (the model-dependent unit of n is filled in per call).
PRINTED_UNITS = {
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


def _units(result_p: float) -> dict[str, str]:
    return {**PRINTED_UNITS, "n": n_unit(result_p)}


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
        return drag_command(args)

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
