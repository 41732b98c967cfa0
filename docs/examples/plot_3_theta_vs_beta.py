"""
θ* against β for several exponents
==================================

The maximising angle depends on the drag law's exponent ``p`` and on the drag number
``β = n v0^p / g`` alone.  :func:`arcmax.optima` computes it for many drag numbers of one
exponent in one batched call; :func:`arcmax.approx_theta_max` is the fitted formula (within
0.1° for ``0.25 <= p <= 4`` and ``1e-3 <= β <= 1e3``).
"""

# %%
import matplotlib.pyplot as plt
import numpy as np

import arcmax

beta = np.logspace(-3, 3, 61)
exponents = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]

fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
for p in exponents:
    # With v0 = g = 1 the drag strength n is beta itself.
    best = arcmax.optima("power", n=beta, v0=1.0, p=p)
    (line,) = ax.semilogx(beta, best["theta_max_deg"], label=f"p = {p:g}")
    ax.semilogx(beta, arcmax.approx_theta_max(p, beta), ":", color=line.get_color())
    error = np.max(np.abs(arcmax.approx_theta_max(p, beta) - best["theta_max_deg"]))
    print(
        f"p = {p:g}: theta* from {best['theta_max_deg'].min():.2f} to "
        f"{best['theta_max_deg'].max():.2f} deg; formula within {error:.3f} deg"
    )
ax.axhline(56.4658, color="k", lw=0.8, ls="--", label="vacuum, 56.47°")
ax.set_xlabel("drag number β = n v0^p / g")
ax.set_ylabel("θ* (degrees)")
ax.set_title("θ* against β (solid: the engine; dotted: approx_theta_max)")
ax.legend(ncol=2, fontsize="small")
ax.grid(alpha=0.3)
