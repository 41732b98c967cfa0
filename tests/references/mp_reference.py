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


def mp_flight_z(
    theta: float,
    beta: float,
    p: float,
    z_guess: float | None = None,
    dps: int = 40,
    tail_z: float = 25.0,
) -> dict:
    """Dimensionless flight in the variable ``z = artanh(sin phi)``, for any fall length.

    An independent reference for strong drag, where the landing direction lies so close to
    the vertical (``z_f`` up to ~1e12) that the ``phi`` form above cannot represent it.
    With ``c = cos theta`` and ``G(z) = int_0^z cosh^p = tanh z 2F1(1/2, (p+2)/2; 3/2;
    tanh^2 z)`` (elementary for p = 1, 2, 3, 4: multiple-angle forms of cosh^p), the speed is
    ``v(z) = c cosh z q(z)^(-1/p)``, ``q(z) = 1 + p beta c^p (G(z0) - G(z))`` for every
    ``z <= z0`` (``z < 0`` on the descent), evaluated at ``dps`` digits with tanh-sinh
    quadrature.  Beyond ``z = -tail_z`` (where ``cosh z = e^|z|/2`` to ``e^-50``) the speed is
    ``v_t (1 + kappa e^{-p tau})^(-1/p)`` exactly, ``tau = |z| - tail_z``; the fall there
    is integrated in ``w = e^{-p tau}`` (``dtau = -dw/(p w)``, the constant part in closed
    form) and its length found by a secant root search at ``dps`` digits.
    """
    with mp.workdps(dps):
        th = mp.mpf(theta)
        b, pp = mp.mpf(beta), mp.mpf(p)
        c = mp.cos(th)
        z0 = mp.asinh(mp.tan(th))

        def big_g(z):
            if p == 1.0:
                return mp.sinh(z)
            if p == 2.0:
                return (z + mp.sinh(z) * mp.cosh(z)) / 2
            if p == 3.0:  # cosh^3 = (3 cosh z + cosh 3z)/4
                return (3 * mp.sinh(z) + mp.sinh(3 * z) / 3) / 4
            if p == 4.0:  # cosh^4 = (3 + 4 cosh 2z + cosh 4z)/8
                return (3 * z + 2 * mp.sinh(2 * z) + mp.sinh(4 * z) / 4) / 8
            t = mp.tanh(z)
            return t * mp.hyp2f1(mp.mpf(1) / 2, (pp + 2) / 2, mp.mpf(3) / 2, t * t)

        g_top = big_g(z0)

        def speed(z):
            return c * mp.cosh(z) * (1 + pp * b * c**pp * (g_top - big_g(z))) ** (-1 / pp)

        def quad(f, lo, hi):
            return mp.quad(f, [lo, hi])

        height = quad(lambda z: speed(z) ** 2 * mp.tanh(z), 0, z0)

        def drop(zf):  # zf < 0: the fall from the apex down to direction zf
            return quad(lambda z: -(speed(z) ** 2) * mp.tanh(z), zf, 0)

        zt = -mp.mpf(tail_z)
        v_t = b ** (-1 / pp)
        drop_t = drop(zt)
        parts = {
            "arc_length": lambda lo: quad(lambda z: speed(z) ** 2, lo, z0),
            "flight_time": lambda lo: quad(speed, lo, z0),
            "range": lambda lo: quad(lambda z: speed(z) ** 2 / mp.cosh(z), lo, z0),
        }
        if drop_t >= height:  # lands before the tail
            # Anderson-Björk on the height balance, from a bracket 1e-6 wide around the
            # guess (as mp_flight), or bisected down to 1e-3 without one.
            if z_guess is not None:
                guess = -abs(mp.mpf(z_guess))
                lo, hi = guess * (1 + mp.mpf("1e-6")), guess * (1 - mp.mpf("1e-6"))
            else:
                lo, hi = zt, mp.mpf(0)
            while hi - lo > mp.mpf("1e-3"):
                mid = (lo + hi) / 2
                if drop(mid) > height:
                    lo = mid
                else:
                    hi = mid
            z_f = mp.findroot(
                lambda zf: drop(zf) - height,
                (lo, hi),
                solver="anderson",
                tol=mp.mpf(10) ** (-2 * dps + 8),
            )
            out = {key: f(z_f) for key, f in parts.items()}
            out["impact_speed"] = speed(z_f)
        else:
            rest = height - drop_t
            kappa = (v_t / speed(zt)) ** pp - 1

            def excess(a, delta):  # int_0^delta [(1 + kappa e^{-p tau})^(-a) - 1] dtau
                lo = mp.exp(-pp * delta)
                return mp.quad(lambda w: ((1 + kappa * w) ** (-a) - 1) / w, [lo, 1]) / pp

            target = rest / v_t**2
            guess = target - excess(2 / pp, mp.inf) if target > 50 / pp else target
            delta = mp.findroot(
                lambda d: d + excess(2 / pp, d) - target,
                (guess, guess * 1.01 + 1e-3),
                solver="secant",
                tol=mp.mpf(10) ** (-2 * dps + 8),
            )
            out = {key: f(zt) for key, f in parts.items()}
            out["arc_length"] += v_t**2 * (delta + excess(2 / pp, delta))
            out["flight_time"] += v_t * (delta + excess(1 / pp, delta))
            out["range"] += mp.quad(
                lambda tau: (
                    v_t**2 * (1 + kappa * mp.exp(-pp * tau)) ** (-2 / pp) / mp.cosh(tail_z + tau)
                ),
                [0, min(delta, 200)],
            )
            out["impact_speed"] = v_t * (1 + kappa * mp.exp(-pp * delta)) ** (-1 / pp)
        out["max_height"] = height
        return out


def mp_vertical(beta: float, p: float, dps: int = 40) -> dict:
    """The vertical throw (``v0 = g = 1``) in mpmath, an independent check of
    :mod:`arcmax.core.vertical`.

    Up: ``H = int_0^1 v dv/(1 + beta v^p)``, ``T_up = int_0^1 dv/(1 + beta v^p)``.  Down, in
    the fraction ``x = v/v_t`` of the terminal speed: ``H = v_t^2 int_0^{x_f} x dx/(1 - x^p)``
    and ``T_dn = v_t int_0^{x_f} dx/(1 - x^p)``; the landing ``x_f = 1 - e^{-y}`` is found in
    ``y`` (the integrals diverge like ``y/p`` as ``x -> 1``) by a secant search, each integral
    by tanh-sinh with the end point ``1 - e^{-y}`` held at ``dps`` digits.
    """
    with mp.workdps(dps):
        b, pp = mp.mpf(beta), mp.mpf(p)
        height = mp.quad(lambda v: v / (1 + b * v**pp), [0, 1])
        t_up = mp.quad(lambda v: 1 / (1 + b * v**pp), [0, 1])
        v_t = b ** (-1 / pp)
        target = height / v_t**2

        # Beyond u = -log(1 - x) = 3 dps the integrands in u equal 1/p to working precision.
        u_flat = mp.mpf(3 * dps)

        def fall(y, f):  # int_0^{1 - e^-y} f(x, 1 - x^p) dx, with 1 - x = e^-u near the end
            if y <= 1:
                return mp.quad(lambda x: f(x, 1 - x**pp), [0, -mp.expm1(-y)])

            def in_u(u):
                eps = mp.exp(-u)
                return f(1 - eps, -mp.expm1(pp * mp.log1p(-eps))) * eps

            head = mp.quad(lambda x: f(x, 1 - x**pp), [0, -mp.expm1(-1)])
            return head + mp.quad(in_u, [1, min(y, u_flat)]) + max(y - u_flat, 0) / pp

        def excess(y):
            return fall(y, lambda x, gap: x / gap) - target

        # Beyond y ~ 5 the fall integral is y/p + const to e^-y: a linear first guess.
        # (weak drag: int_0^x x dx/(1 - x^p) ~ x^2/2 for small x).
        if target < mp.mpf("0.1"):
            y0 = -mp.log1p(-mp.sqrt(2 * target))
        else:
            y0 = max(pp * target, mp.mpf("0.5"))
        y = mp.findroot(excess, (y0, y0 * 1.1), solver="secant", tol=mp.mpf(10) ** (-2 * dps + 8))
        x_f = -mp.expm1(-y)
        return {
            "arc_length": 2 * height,
            "flight_time": t_up + v_t * fall(y, lambda x, gap: 1 / gap),
            "range": mp.mpf(0),
            "max_height": height,
            "impact_speed": v_t * x_f,
        }


def mp_linear_slope(theta, beta, dps: int = 30):
    """``dL/dtheta`` under linear drag (``v0 = g = 1``, ``n = beta``), from the closed-form
    velocity, by a third method: quadrature in time, not in the direction angle.

    ``v_x = cos(theta) e^{-beta t}``, ``v_y = (sin(theta) + 1/beta) e^{-beta t} - 1/beta``; the
    flight time ``T`` solves ``y(T) = 0``.  Differentiating ``L = int_0^T |v| dt`` under the
    integral sign, ``dL/dtheta = int_0^T v . dv/dtheta / |v| dt + |v(T)| dT/dtheta``, with
    ``dT/dtheta = -(dy/dtheta)(T) / v_y(T)``.  The integral is split at the apex, where
    ``|v|`` has its sharpest bend.
    """
    with mp.workdps(dps):
        th, b = mp.mpf(theta), mp.mpf(beta)
        s, c = mp.sin(th), mp.cos(th)
        a = s + 1 / b
        u = mp.findroot(lambda u: a * b * (1 - mp.exp(-u)) - u, a * b)  # u = beta T
        t_land, t_apex = u / b, mp.log(a * b) / b

        def velocity(t):
            e = mp.exp(-b * t)
            return c * e, a * e - 1 / b, e

        def integrand(t):
            vx, vy, e = velocity(t)
            return (vx * (-s * e) + vy * (c * e)) / mp.sqrt(vx * vx + vy * vy)

        vx, vy, e = velocity(t_land)
        dt_dtheta = -(c / b) * (1 - e) / vy
        return mp.quad(integrand, [0, t_apex, t_land]) + mp.sqrt(vx * vx + vy * vy) * dt_dtheta


def mp_linear_theta_max_deg(beta: float, guess_rad: float, dps: int = 30) -> float:
    """The maximiser of the arc length under linear drag, degrees: the root of
    :func:`mp_linear_slope` next to ``guess_rad``."""
    with mp.workdps(dps):
        root = mp.findroot(lambda t: mp_linear_slope(t, beta, dps), mp.mpf(guess_rad))
        return float(mp.degrees(root))
