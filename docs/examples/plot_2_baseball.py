"""
A baseball against a ping-pong ball
====================================

Air resists a ball with the quadratic drag ``F = ½ ρ C_d A v²``, so ``F/m = -n |v| v`` with

    n = ρ C_d A / (2 m)   (in 1/m).

A baseball is heavy for its size, a ping-pong ball light: at the same launch speed the
ping-pong ball feels a drag number ``β = n v0² / g`` about 20 times larger, and its longest
path starts much steeper.  SI units throughout, ``g = 9.81`` m/s².
"""

# %%
import matplotlib.pyplot as plt
import numpy as np

import arcmax

G = 9.81  # m/s^2

# The drag strength of each ball from its mass, diameter and drag coefficient
# (arcmax.PROJECTILES, each with its source), in air of 1.225 kg/m^3.
balls = {}
for key in ("baseball", "ping_pong_ball"):
    ball = arcmax.PROJECTILES[key]
    balls[key.replace("_", " ")] = arcmax.quadratic_drag_strength(
        mass=ball.mass, diameter=ball.diameter, drag_coefficient=ball.drag_coefficient
    )
    print(
        f"{key.replace('_', ' ')}: {ball.mass} kg, {ball.diameter} m, C_d {ball.drag_coefficient}"
    )
v0 = 30.0  # m/s, both balls

# %%
# The optimum of each
# -------------------
# :func:`arcmax.optimum` with the objective ``arc_length`` (the default) and ``range``.
results = {}
for name, n in balls.items():
    arc = arcmax.optimum("quadratic", n=n, v0=v0, g=G)
    far = arcmax.optimum("quadratic", n=n, v0=v0, g=G, objective="range")
    results[name] = arc
    print(
        f"{name}: n = {n:.4g} 1/m, beta = {arc['beta']:.3g}; longest path at "
        f"{arc['theta_max_deg']:.2f} deg ({arc['arc_length_max']:.1f} m), "
        f"longest range at {far['theta_max_deg']:.2f} deg ({far['range']:.1f} m)"
    )
vacuum = arcmax.optimum("vacuum", v0=v0, g=G)
print(f"in vacuum: {vacuum['theta_max_deg']:.2f} deg ({vacuum['arc_length_max']:.1f} m)")

# %%
# Their paths at the angle of the longest arc
# -------------------------------------------
# :func:`arcmax.trajectory` samples ``x(t), y(t)`` from launch to landing.
fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
for name, n in balls.items():
    theta = np.radians(results[name]["theta_max_deg"])
    path = arcmax.trajectory("quadratic", [theta], n=n, v0=v0, g=G)
    ax.plot(path["x"], path["y"], label=f"{name}, {results[name]['theta_max_deg']:.1f}°")
path = arcmax.trajectory("vacuum", [np.radians(vacuum["theta_max_deg"])], v0=v0, g=G)
ax.plot(path["x"], path["y"], "k--", label=f"vacuum, {vacuum['theta_max_deg']:.1f}°")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.set_aspect("equal")
ax.set_title(f"paths of the longest arc, v0 = {v0:g} m/s")
ax.legend()
ax.grid(alpha=0.3)
