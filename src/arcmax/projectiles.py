"""From a real projectile to the drag strength ``n``: quadratic drag of a sphere in air.

A sphere of mass ``m``, diameter ``d`` and drag coefficient ``C_d`` moving at speed ``|v|``
through air of density ``rho`` feels the drag force ``F = rho C_d A |v|^2 / 2``, with the
frontal area ``A = pi d^2 / 4``.  Per unit mass this is the quadratic law of arcmax,
``F/m = -n |v| v``, with

    n = rho C_d A / (2 m)        [1/m].

:func:`quadratic_drag_strength` computes it; :data:`~arcmax.PROJECTILES` lists example projectiles
with the source of each number.  Standard library only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = [
    "AIR_DENSITY",
    "PROJECTILES",
    "STANDARD_GRAVITY",
    "Projectile",
    "projectile",
    "quadratic_drag_strength",
]

#: Density of dry air at sea level in the International Standard Atmosphere (15 degC,
#: 101325 Pa), kg/m^3 (ISO 2533:1975).
AIR_DENSITY = 1.225
#: Standard gravity, m/s^2 (CGPM 1901): the ``g`` to give for SI numbers at the Earth's surface.
STANDARD_GRAVITY = 9.80665


def quadratic_drag_strength(
    *, mass: float, diameter: float, drag_coefficient: float, air_density: float = AIR_DENSITY
) -> float:
    """The drag strength ``n`` of a sphere under quadratic drag, 1/m.

    ``n = rho C_d A / (2 m)`` with the frontal area ``A = pi d^2 / 4``, so that the drag per
    unit mass is ``F/m = -n |v| v`` (arcmax's model ``quadratic``, ``p = 2``).  The drag number
    of a launch at speed ``v0`` is then ``beta = n v0^2 / g``.

    Parameters
    ----------
    mass : float
        Mass ``m`` of the projectile, kg (> 0).
    diameter : float
        Diameter ``d`` of the sphere, m (> 0).
    drag_coefficient : float
        Drag coefficient ``C_d`` (dimensionless, > 0), e.g. about 0.47 for a smooth sphere
        below the drag crisis (Reynolds numbers 1e3 to 2e5).
    air_density : float, default 1.225
        Density ``rho`` of the air, kg/m^3 (> 0): ``AIR_DENSITY``, sea level in the
        International Standard Atmosphere.

    Returns
    -------
    float
        ``n`` in 1/m, exact to rounding (a product of the inputs).

    Notes
    -----
    Limits: the quadratic law holds with a constant ``C_d`` only while the Reynolds number
    ``Re = rho |v| d / mu`` stays in one drag regime.  A smooth sphere's ``C_d`` drops from
    about 0.47 to about 0.1 at the drag crisis (``Re ~ 3e5``); a baseball's and a golf
    ball's ``C_d`` change with speed and spin.  Lift (the Magnus force) and buoyancy are
    not modelled.

    Raises
    ------
    ValueError
        Naming the argument and its value when one is not a finite number > 0.

    Examples
    --------
    A baseball (0.145 kg, 7.37 cm, C_d = 0.35): ``n = 0.0063 1/m``.

    >>> round(quadratic_drag_strength(mass=0.145, diameter=0.0737, drag_coefficient=0.35), 5)
    0.00631
    """
    values = {
        "mass": mass,
        "diameter": diameter,
        "drag_coefficient": drag_coefficient,
        "air_density": air_density,
    }
    for name, value in values.items():
        if isinstance(value, bool) or not isinstance(value, int | float):
            try:
                value = float(value)  # numpy scalars, Fraction
            except (TypeError, ValueError):
                raise ValueError(f"{name} must be a finite number > 0, got {value!r}") from None
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
        values[name] = float(value)
    area = math.pi * values["diameter"] ** 2 / 4
    return values["air_density"] * values["drag_coefficient"] * area / (2 * values["mass"])


@dataclass(frozen=True)
class Projectile:
    """An example projectile: a sphere with the numbers of :func:`quadratic_drag_strength`.

    Attributes
    ----------
    name : str
        Its key in :data:`~arcmax.PROJECTILES` (and the CLI's ``--projectile``).
    mass : float
        kg.
    diameter : float
        m.
    drag_coefficient : float
        ``C_d``, dimensionless, at the speeds of ``speeds``.
    speeds : str
        The launch speeds at which ``drag_coefficient`` applies.
    source : str
        Where the mass, the diameter and the drag coefficient come from.
    """

    name: str
    mass: float
    diameter: float
    drag_coefficient: float
    speeds: str
    source: str

    @property
    def n(self) -> float:
        """The drag strength in sea-level air (``arcmax.projectiles.AIR_DENSITY`` (1.225)), 1/m."""
        return quadratic_drag_strength(
            mass=self.mass, diameter=self.diameter, drag_coefficient=self.drag_coefficient
        )

    def terminal_speed(self, g: float = STANDARD_GRAVITY) -> float:
        """The speed at which drag balances gravity, ``sqrt(g / n)``, m/s."""
        return math.sqrt(g / self.n)


#: Example projectiles, by name.  Each number is the nominal value of its source.
PROJECTILES: dict[str, Projectile] = {
    p.name: p
    for p in (
        Projectile(
            "baseball",
            mass=0.145,
            diameter=0.0737,
            drag_coefficient=0.35,
            speeds="30-45 m/s",
            source=(
                "mass 5-5.25 oz and circumference 9-9.25 in: Official Baseball Rules, rule "
                "3.01 (MLB, 2023); C_d about 0.35 at 30-45 m/s: A. M. Nathan, Am. J. Phys. "
                "76, 119-124 (2008)"
            ),
        ),
        Projectile(
            "golf_ball",
            mass=0.04593,
            diameter=0.04267,
            drag_coefficient=0.25,
            speeds="40-80 m/s",
            source=(
                "mass at most 45.93 g and diameter at least 42.67 mm: Rules of Golf, "
                "Equipment Rules, Part 4 (R&A and USGA, 2023); C_d about 0.25 for a dimpled "
                "ball above Re ~ 5e4: P. W. Bearman and J. K. Harvey, Aeronaut. Q. 27, "
                "112-122 (1976)"
            ),
        ),
        Projectile(
            "ping_pong_ball",
            mass=0.0027,
            diameter=0.040,
            drag_coefficient=0.47,
            speeds="5-30 m/s",
            source=(
                "mass 2.7 g and diameter 40 mm: ITTF Handbook, rule 2.3 (2024); C_d 0.47 of "
                "a smooth sphere at Re 1e3-2e5: S. F. Hoerner, Fluid-Dynamic Drag (1965), "
                "ch. 3"
            ),
        ),
        Projectile(
            "shot_put",
            mass=7.26,
            diameter=0.120,
            drag_coefficient=0.47,
            speeds="10-15 m/s",
            source=(
                "men's shot 7.26 kg, diameter 110-130 mm: World Athletics Competition "
                "Rules, C2.1 rule 32 (2024); C_d 0.47 of a smooth sphere at Re ~ 1e5: "
                "S. F. Hoerner, Fluid-Dynamic Drag (1965), ch. 3"
            ),
        ),
        Projectile(
            "raindrop",
            mass=1000.0 * math.pi * 0.002**3 / 6,  # a water sphere of 2 mm: 4.19 mg
            diameter=0.002,
            drag_coefficient=0.51,
            speeds="up to 6.5 m/s",
            source=(
                "a 2 mm drop of water (1000 kg/m^3); C_d = 2 m g / (rho A v_t^2) from its "
                "measured terminal speed v_t = 6.49 m/s: R. Gunn and G. D. Kinzer, "
                "J. Meteorol. 6, 243-248 (1949)"
            ),
        ),
    )
}


def projectile(name: str) -> Projectile:
    """The example projectile ``name`` of :data:`~arcmax.PROJECTILES`.

    Raises
    ------
    ValueError
        For an unknown name, listing the known ones.
    """
    key = name.strip().lower().replace("-", "_").replace(" ", "_")
    if key not in PROJECTILES:
        raise ValueError(f"unknown projectile {name!r}; choose one of {', '.join(PROJECTILES)}")
    return PROJECTILES[key]
