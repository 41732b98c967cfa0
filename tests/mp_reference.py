"""An independent high-precision reference: the hodograph in the direction angle, in mpmath.

Different variable (``phi`` itself, not ``artanh(sin phi)``), different quadrature (mpmath's
tanh-sinh at 30 digits), a closed form of the speed for every ``p`` through

.. math::

    \\int_0^\\phi \\sec^{p+1}\\psi\\,d\\psi = \\sin\\phi\\;
        {}_2F_1\\!\\left(\\tfrac12, \\tfrac{p+2}{2}; \\tfrac32; \\sin^2\\phi\\right),

(``tan phi`` for p = 1, the integral of ``sec^3`` for p = 2), and a bracketed
Anderson–Björk root search for the landing direction.  With ``v0 = g = 1``:
``u(phi)^-p = cos(theta)^-p + p beta (G(theta) - G(phi))``, ``v = u sec phi``,
``L = int v^2 sec phi dphi``, ``T = int v sec phi dphi``, ``R = int v^2 dphi``,
``H = int_0^theta v^2 tan phi dphi``, landing where ``int_{phi_f}^theta v^2 tan phi = 0``.
"""

from __future__ import annotations

import mpmath as mp


def mp_flight(theta: float, beta: float, p: float, phi_guess: float, dps: int = 30) -> dict:
    """Dimensionless flight (``v0 = g = 1``) for ``0 < theta < pi/2`` and ``beta > 0``."""
    with mp.workdps(dps):
        th = mp.mpf(theta)
        b, pp = mp.mpf(beta), mp.mpf(p)

        def big_g(phi):
            if p == 1.0:
                return mp.tan(phi)
            if p == 2.0:
                return (mp.sec(phi) * mp.tan(phi) + mp.log(mp.sec(phi) + mp.tan(phi))) / 2
            s = mp.sin(phi)
            return s * mp.hyp2f1(mp.mpf(1) / 2, (pp + 2) / 2, mp.mpf(3) / 2, s * s)

        g_top = big_g(th)
        base = mp.cos(th) ** (-pp)

        def speed(phi):
            u = (base + pp * b * (g_top - big_g(phi))) ** (-1 / pp)
            return u / mp.cos(phi)

        def height_between(lo, hi):
            return mp.quad(
                lambda f: speed(f) ** 2 * mp.tan(f), [lo, 0, hi] if lo < 0 else [lo, hi]
            )

        # A bracket 1e-6 wide around the guess (the engine is far better than that); the root
        # itself comes from the Anderson-Björk iteration on the 30-digit integral.
        guess = mp.mpf(phi_guess)
        lo, hi = -guess * (1 + mp.mpf("1e-6")), -guess * (1 - mp.mpf("1e-6"))
        phi_f = mp.findroot(
            lambda f: height_between(f, th),
            (lo, hi),
            solver="anderson",
            tol=mp.mpf(10) ** (-2 * dps + 8),
        )
        pts = [phi_f, 0, th]
        return {
            "arc_length": mp.quad(lambda f: speed(f) ** 2 / mp.cos(f), pts),
            "flight_time": mp.quad(lambda f: speed(f) / mp.cos(f), pts),
            "range": mp.quad(lambda f: speed(f) ** 2, pts),
            "max_height": mp.quad(lambda f: speed(f) ** 2 * mp.tan(f), [0, th]),
            "impact_speed": speed(phi_f),
            "impact_angle": -phi_f,
        }
