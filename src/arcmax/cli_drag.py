"""``arcmax drag``: the quadratic drag strength n = rho C_d A / (2 m) of a ball in air, for
the example projectiles or a ball given by its mass, diameter and drag coefficient."""

from __future__ import annotations

import argparse
import json
import math


def drag_command(args: argparse.Namespace) -> int:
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
    _print_rows(rows)
    return 0


def _print_rows(rows: list[dict]) -> None:
    """The projectiles as text, one block each, with units."""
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
