"""Command line: ``arcmax optimum``, ``arcmax sweep`` and ``arcmax verify``.

Bad arguments exit with status 2 and a one-line message on stderr, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence

import numpy as np

from arcmax.params import MODELS


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"arcmax: error: {message}\n")


def parse_angles(spec: str) -> np.ndarray:
    """Parse ``start:stop:step`` (degrees, stop included) or a comma list into degrees.

    The grid is ``start + k*step`` for ``k = 0..K`` with ``K = round((stop-start)/step)``,
    computed from integers so that ``1.8:81:0.9`` gives exactly 89 angles ending at 81.
    """
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) != 3:
            raise ValueError(f"--angles must be start:stop:step in degrees, got {spec!r}")
        try:
            start, stop, step = (float(x) for x in parts)
        except ValueError:
            raise ValueError(f"--angles must hold numbers, got {spec!r}") from None
        if not all(math.isfinite(x) for x in (start, stop, step)):
            raise ValueError(f"--angles must hold finite numbers, got {spec!r}")
        if step <= 0:
            raise ValueError(f"--angles step must be > 0, got {step!r}")
        if stop < start:
            raise ValueError(f"--angles stop must be >= start, got {start!r}:{stop!r}")
        count = round((stop - start) / step)
        if abs(start + count * step - stop) > 1e-9 * max(1.0, abs(stop)):
            raise ValueError(
                f"--angles: stop {stop!r} is not start {start!r} plus a whole number of "
                f"steps {step!r}"
            )
        degrees = start + step * np.arange(count + 1)
        degrees[-1] = stop
        return degrees
    try:
        return np.array([float(x) for x in spec.split(",")])
    except ValueError:
        raise ValueError(
            f"--angles must be start:stop:step or a comma list, got {spec!r}"
        ) from None


def _medium_args(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--model", required=True, choices=MODELS, help="drag model")
    parser.add_argument("--n", type=float, default=0.0, help="drag strength n (default 0)")
    parser.add_argument("--v0", type=float, default=1.0, help="launch speed, m/s (default 1)")
    parser.add_argument("--g", type=float, default=1.0, help="gravity, m/s^2 (default 1)")
    parser.add_argument("--p", type=float, default=None, help="exponent for model 'power'")


def build_parser() -> argparse.ArgumentParser:
    """The ``arcmax`` argument parser."""
    parser = _Parser(prog="arcmax", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    opt = sub.add_parser("optimum", help="the angle that maximises the arc length")
    _medium_args(opt)
    opt.add_argument("--json", action="store_true", help="print one JSON object")
    swp = sub.add_parser("sweep", help="flight quantities over launch angles")
    _medium_args(swp)
    swp.add_argument(
        "--angles", required=True, help="degrees: start:stop:step (stop included) or a,b,c"
    )
    swp.add_argument("-o", "--output", help="write Parquet (.parquet) or CSV (.csv) here")
    ver = sub.add_parser("verify", help="check a study archive against its manifest")
    ver.add_argument("archive", help="path to results/<study>.tar.gz")
    return parser


def _run(args: argparse.Namespace) -> int:
    if args.command == "verify":
        from arcmax.archive import verify_archive

        problems = verify_archive(args.archive)
        for line in problems:
            print(line, file=sys.stderr)
        if problems:
            print(f"arcmax: {args.archive}: {len(problems)} problem(s)", file=sys.stderr)
            return 1
        print(f"{args.archive}: OK")
        return 0

    from arcmax.api import optimum, sweep

    medium = {"n": args.n, "v0": args.v0, "g": args.g, "p": args.p}
    if args.command == "optimum":
        result = optimum(args.model, **medium)
        if args.json:
            print(json.dumps(result))
        else:
            width = max(map(len, result))
            for key, value in result.items():
                shown = f"{value:.10g}" if isinstance(value, float) else str(value)
                print(f"{key:<{width}}  {shown}")
        return 0

    frame = sweep(args.model, np.radians(parse_angles(args.angles)), **medium)
    if args.output:
        from arcmax.io import write_table

        write_table(frame, args.output)
    else:
        print(frame.to_string(index=False, float_format=lambda x: f"{x:.10g}"))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``arcmax`` command; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return _run(args)
    except (ValueError, OSError) as err:
        print(f"arcmax: error: {err}", file=sys.stderr)
        return 2
    except RuntimeError as err:  # a numerical failure: say so in one line, not a traceback
        print(f"arcmax: numerical failure: {err}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
