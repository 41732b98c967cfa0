"""
The paper in one page
=====================

Sarafian (2021) asks which launch angle makes the arc length of a projectile's path the
largest.  With ``v0 = g = 1`` and drag strength ``n = 1`` its answers are 56.46° in vacuum,
60.30° (arc length 0.646849) under linear drag and a larger angle under quadratic drag.  The
paper finds them from a cubic fitted to sampled arc lengths; arcmax solves
``dL/dθ = 0`` for them directly.
"""

# %%
# The three optima
# ----------------
# :func:`arcmax.optimum` returns the maximising angle, the arc length there and the flight
# (units: ``v0`` in m/s, ``g`` in m/s², ``n`` in 1/s for linear and 1/m for quadratic drag).
import matplotlib.pyplot as plt
import numpy as np

import arcmax

media = {"vacuum": {}, "linear": {"n": 1.0}, "quadratic": {"n": 1.0}}
best = {model: arcmax.optimum(model, v0=1.0, g=1.0, **kw) for model, kw in media.items()}
for model, b in best.items():
    print(
        f"{model:>9}: theta* = {b['theta_max_deg']:.4f} deg, "
        f"L = {b['arc_length_max']:.6f} m, range {b['range']:.6f} m"
    )

# %%
# The paper's figures 5 to 7: arc length against launch angle
# -----------------------------------------------------------
# :func:`arcmax.sweep` gives every flight quantity over a grid of angles, one row per angle.
fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
angles = np.arange(1.0, 90.01, 0.5)
for model, kw in media.items():
    frame = arcmax.sweep(model, theta_deg=angles, v0=1.0, g=1.0, **kw)
    (line,) = ax.plot(frame["theta_deg"], frame["arc_length"], label=model)
    b = best[model]
    ax.plot(b["theta_max_deg"], b["arc_length_max"], "o", color=line.get_color())
    ax.annotate(
        f"{b['theta_max_deg']:.2f}°",
        (b["theta_max_deg"], b["arc_length_max"]),
        textcoords="offset points",
        xytext=(0, 6),
        ha="center",
    )
ax.set_xlabel("launch angle θ (degrees)")
ax.set_ylabel("arc length L (m)")
ax.set_title("arc length against launch angle, v0 = g = n = 1")
ax.legend()
ax.grid(alpha=0.3)

# %%
# The paper's method against the exact optimum
# --------------------------------------------
# The paper fits polynomials to arc lengths on 89 angles from 0.01π to 0.45π (1.8° to 81°
# by 0.9°, the default study's grid) and takes the fit's maximum.  Under linear drag the
# cubic's maximum is degrees away from the root of ``dL/dθ``; higher degrees converge to it.
frame = arcmax.sweep("linear", theta_deg=np.arange(1.8, 81.01, 0.9), n=1.0, v0=1.0, g=1.0)
theta = frame["theta_rad"].to_numpy()
fine = np.linspace(theta[0], theta[-1], 20001)
for degree in (3, 5, 8):
    coef = np.polynomial.polynomial.polyfit(theta, frame["arc_length"], degree)
    fitted = np.degrees(fine[np.argmax(np.polynomial.polynomial.polyval(fine, coef))])
    error = fitted - best["linear"]["theta_max_deg"]
    print(f"degree {degree}: maximum at {fitted:.3f} deg (off by {error:+.3f} deg)")
