"""The vertical throw, ``theta = pi/2``, under drag ``beta |v|^(p-1) v`` (``v0 = g = 1``).

Up: ``dv/dt = -1 - beta v^p`` from ``v = 1`` to 0; down: ``dv/dt = 1 - beta v^p`` from 0 to the
impact speed ``v_f``.  With the speed as variable,

.. math::

    H = \\int_0^1 \\frac{v\\,dv}{1+\\beta v^p} = \\int_0^{v_f}\\frac{v\\,dv}{1-\\beta v^p},\\qquad
    T = \\int_0^1\\frac{dv}{1+\\beta v^p} + \\int_0^{v_f}\\frac{dv}{1-\\beta v^p},\\qquad L = 2H,

and range 0.  For ``p = 2`` these are closed: ``H = log1p(beta)/(2 beta)``,
``v_f = (1+beta)^(-1/2)``, ``T = (atan sqrt(beta) + asinh sqrt(beta))/sqrt(beta)``.  For general
``p`` the descent is written in ``x = v/v_t`` (``v_t = beta^(-1/p)``, the terminal speed) and
the logarithmic singularity at ``x = 1`` is split off, ``x/(1-x^p) = 1/(p(1-x)) + regular``, so
the landing speed is found through ``y = -log(1 - x)`` even when it equals ``v_t`` to rounding.
The quadratures are adaptive Gauss–Kronrod (``scipy.integrate.quad``, ``epsrel = 1.2e-14``):
:func:`vertical_flight`, one throw at a time, kept as an independent check.

The engine uses :func:`vertical_flights`, the same integrals for an array of drag numbers at
once: in ``s = beta v^p`` (up) and ``s = (v/v_t)^p`` (down) they become
``J_+(a, beta) = int_0^beta s^(a-1)/(1+s) ds`` (Gauss–Legendre in ``log s`` plus a series)
and ``J_-(a, S) = int_0^S s^(a-1)/(1-s) ds`` (a power series, or ``y + C_a - R_a(y)`` with
``y = -log(1 - S)``, the digamma constant and an exponential series), with a vectorised
safeguarded Newton landing in ``y``; about 0.1–0.2 ms per drag number instead of 0.6–7 ms.

Accuracy: closed forms to rounding; :func:`vertical_flights` within 2e-14 of mpmath for
``p`` 0.25 to 4 and ``beta`` 1e-12 to 1e6 (``tests/test_engine_strong_drag.py``); the
adaptive quadratures to about 2e-13.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight
from arcmax.core.roots import brent

#: Beyond y = -log(1 - v/v_t) = 40 the speed equals the terminal speed to rounding.
_Y_LINEAR = 40.0
_QUAD = {"epsabs": 0.0, "epsrel": 1.2e-14, "limit": 400}  # quad needs > 50 eps


def _integral(f, lo: float, hi: float) -> float:
    """``int_lo^hi f``; ``full_output`` keeps quad's advisory warnings out of the output."""
    from scipy.integrate import quad  # imported here: only a vertical throw with p != 2 needs it

    return quad(f, lo, hi, full_output=1, **_QUAD)[0] if hi > lo else 0.0


def _speed_integral(f, v_hi: float, p: float) -> float:
    """``int_0^v_hi f(v) dv`` through ``v = w^m``, ``m p >= 2``, smoothing ``v^p`` at 0."""
    m = max(1.0, np.ceil(2.0 / p))
    return _integral(lambda w: f(w**m) * m * w ** (m - 1.0), 0.0, v_hi ** (1.0 / m))


def vertical_flight(beta: float, p: float) -> Flight:
    """Flight of the vertical throw (one angle).

    Parameters
    ----------
    beta : float
        Drag number ``n v0^p / g > 0``.
    p : float
        Velocity exponent ``> 0``.

    Returns
    -------
    Flight
        One entry, in units ``v0 = g = 1``; see the module docstring for method and accuracy.
    """
    if p == 2.0:
        r = np.sqrt(beta)
        height = np.log1p(beta) / (2.0 * beta)
        time = (np.arctan(r) + np.arcsinh(r)) / r
        v_f = 1.0 / np.sqrt(1.0 + beta)
    else:
        height = _speed_integral(lambda v: v / (1.0 + beta * v**p), 1.0, p)
        t_up = _speed_integral(lambda v: 1.0 / (1.0 + beta * v**p), 1.0, p)
        v_t = beta ** (-1.0 / p)
        if v_t >= 2.0:  # weak drag: v_f < 1 <= v_t/2, no singularity near the fall

            def drop(v_f: float) -> float:
                return _speed_integral(lambda v: v / (1.0 - beta * v**p), v_f, p) - height

            v_f = brent(drop, 0.0, 1.0, xtol=1e-16)
            t_dn = _speed_integral(lambda v: 1.0 / (1.0 - beta * v**p), v_f, p)
            return _vertical(height, t_up + t_dn, v_f)

        def reg_drop(x: float) -> float:  # x/(1-x^p) - 1/(p(1-x)), regular at x = 1
            return x / (1.0 - x**p) - 1.0 / (p * (1.0 - x)) if x < 1.0 else (p - 3.0) / (2 * p)

        def reg_time(x: float) -> float:  # 1/(1-x^p) - 1/(p(1-x)), regular at x = 1
            return 1.0 / (1.0 - x**p) - 1.0 / (p * (1.0 - x)) if x < 1.0 else (p - 1.0) / (2 * p)

        target = height / (v_t * v_t)  # = int_0^x reg_drop + y/p,  y = -log(1 - x)
        reg_total = _integral(reg_drop, 0.0, 1.0)

        def excess(y: float) -> float:
            return _integral(reg_drop, 0.0, -np.expm1(-y)) + y / p - target

        # Once 1 - x < e^-40 the regular part has reached reg_total to rounding and the
        # excess is linear in y; below that, a bracketed root on [0, 45].
        y = p * (target - reg_total)
        if y < _Y_LINEAR:
            y = brent(excess, 0.0, _Y_LINEAR + 5.0, xtol=1e-15)
        x_f = -np.expm1(-y)
        v_f = v_t * x_f
        time = t_up + v_t * (_integral(reg_time, 0.0, x_f) + y / p)
    return _vertical(height, time, v_f)


#: Gauss-Legendre nodes per panel and panels for ``J_+`` (panel width <= 0.75 in ``sigma``;
#: the integrand's poles at ``Im sigma = pi`` give ``rho ~ 17``, error ``rho^-20 < 1e-24``).
_J_NODES, _J_PANELS = 10, 24
#: ``J_+`` below ``sigma_lo = min(log beta, 0) - 4`` by its series (ratio e^-4): 14 terms.
_J_SIGMA_GAP, _J_TAIL_TERMS = 4.0, 14
#: ``J_-`` by its power series in ``S`` up to ``y = 2`` (ratio 0.865: 300 terms), and
#: beyond by ``y + C_a - R_a(y)`` (ratio e^-2: 30 terms).
_Y_SPLIT, _S_TERMS, _R_TERMS = 2.0, 300, 30
_ROOT_STEPS = 80


#: ``psi(x)`` is taken up by ``psi(x) = psi(x + 1) - 1/x`` to ``x >= _PSI_SHIFT_TO``, where
#: the asymptotic series to ``x^-14`` (:data:`_PSI_SERIES`) is truncated below 5e-17.
_PSI_SHIFT_TO = 10.0
#: ``B_2k / (2k)`` for k = 1..7 (Bernoulli numbers): ``psi(x) ~ log x - 1/(2x) - sum c_k x^-2k``.
_PSI_SERIES = (1 / 12, -1 / 120, 1 / 252, -1 / 240, 1 / 132, -691 / 32760, 1 / 12)


def _digamma(x: np.ndarray) -> np.ndarray:
    """The digamma function ``psi(x) = Gamma'(x)/Gamma(x)`` for an array of ``x > 0``.

    The recurrence ``psi(x) = psi(x + 1) - 1/x`` (at most 10 steps) moves every element to
    ``z >= 10``, where

    .. math:: \\psi(z) = \\log z - \\frac{1}{2z} - \\sum_{k=1}^{7} \\frac{B_{2k}}{2k\\,z^{2k}}

    has a truncation error below 5e-17 (the next term is ``3617/8160 z^-16``).  Accuracy
    (``tests/test_vertical_special.py``, against mpmath): within 12 ulps of
    ``max(|psi(x)|, 1)`` for ``x >= 0.05`` (measured up to 11), an absolute bound where
    ``|psi| < 1`` (near its root 1.4616..., ``psi`` has no relative accuracy); within 2 ulps
    of ``psi`` for ``x >= 10``.  That is what ``J_-`` needs, where ``psi`` is added to
    ``y >= 2``; the engine calls it for ``x = 1/p`` and ``2/p``, ``p`` 0.25 to 4.  NumPy only,
    so that a vertical throw does not import ``scipy.special`` (0.12-0.25 s in each
    power-law shard job).

    Raises
    ------
    ValueError
        If an element is not a positive finite number.
    """
    z = np.array(x, dtype=float)
    if not np.all((z > 0) & np.isfinite(z)):
        raise ValueError("digamma: every x must be positive and finite")
    shift = np.zeros_like(z)
    for _ in range(int(_PSI_SHIFT_TO)):  # x > 0 reaches 10 within 10 steps
        low = z < _PSI_SHIFT_TO
        if not low.any():
            break
        shift[low] += 1.0 / z[low]
        z[low] += 1.0
    w = (1.0 / z) ** 2
    series = 0.0
    for c in reversed(_PSI_SERIES):
        series = series * w + c
    return np.log(z) - 0.5 / z - w * series - shift


def _binomials(n: np.ndarray, terms: int) -> np.ndarray:
    """``binom(n, k)`` for ``k = 1..terms``, one row per element of ``n`` (any real ``n``).

    The product ``binom(n, k) = prod_{i=1}^{k} (n - (i - 1))/i``, as a cumulative product:
    each factor is rounded twice (the difference is exact where ``n`` is near ``i - 1``), so
    the relative error is at most about ``2k`` ulps, and the zeros beyond ``k = n`` are exact
    when ``n`` is a non-negative integer.
    """
    i = np.arange(1, terms + 1, dtype=float)
    return np.cumprod((np.asarray(n, dtype=float)[:, None] - (i - 1.0)) / i, axis=1)


def _j_plus(a: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """``beta^(-a) J_+(a, beta)``, ``J_+ = int_0^beta s^(a-1)/(1+s) ds``, for ``beta > 0``.

    ``a`` and ``beta`` are arrays of one shape (one exponent per element).

    In ``s = e^sigma`` the integrand ``e^(a sigma)/(1 + e^sigma)`` is analytic in the strip
    ``|Im sigma| < pi``: composite Gauss-Legendre on ``[sigma_lo, log beta]`` and the series
    ``sum_k (-1)^k e^((a+k) sigma_lo)/(a+k)`` below ``sigma_lo``.  The factor ``beta^(-a)``
    is taken inside, ``e^(a (sigma - log beta))``, so that no exponential has an argument
    beyond ``a (log beta_max + 4)`` and none overflows for tiny ``beta``: relative error a few
    ulps times that argument.
    """
    from arcmax.core.quadrature import gauss_legendre

    top = np.log(beta)
    lo = np.minimum(top, 0.0) - _J_SIGMA_GAP
    k = np.arange(_J_TAIL_TERMS)
    ak = a[:, None] + k
    tail = np.exp(a * (lo - top)) * ((-1.0) ** k / ak * np.exp(np.outer(lo, k))).sum(axis=1)
    x, w = gauss_legendre(_J_NODES)
    half = 0.5 * (top - lo) / _J_PANELS
    # Offsets from the top, sigma - log beta, formed directly (no cancellation).
    back = (2.0 * np.arange(_J_PANELS) + 1.0)[None, :, None] - 2.0 * _J_PANELS + x[None, None, :]
    offset = half[:, None, None] * back
    sigma = top[:, None, None] + offset
    f = np.exp(a[:, None, None] * offset) / (1.0 + np.exp(sigma))
    return tail + half * (f * w).sum(axis=(1, 2))


def _j_minus(a: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``J_-(a, S) = int_0^S s^(a-1)/(1-s) ds`` at ``S = 1 - e^-y`` and its ``dJ/dy = S^(a-1)``.

    ``a`` and ``y`` are arrays of one shape (one exponent per element).

    For ``y <= 2``: ``sum_k S^(a+k)/(a+k)``.  Beyond: ``y + C_a - R_a(y)`` with
    ``C_a = -(psi(a) + gamma)`` (``int_0^1 (s^(a-1) - 1)/(1-s) ds``) and
    ``R_a(y) = sum_{k>=1} binom(a-1, k) (-1)^k e^(-k y)/k``.
    """
    big_s = -np.expm1(-y)
    near = y <= _Y_SPLIT
    out = np.empty_like(y)
    k = np.arange(_S_TERMS)
    sn, an = big_s[near], a[near]  # S^a sum_k S^k/(a+k): S^a by one pow, well conditioned
    out[near] = sn**an * (np.exp(np.outer(np.log(sn), k)) / (an[:, None] + k)).sum(axis=1)
    j = np.arange(1, _R_TERMS + 1)
    yf, af = y[~near], a[~near]
    terms = _binomials(af - 1.0, _R_TERMS) * (-1.0) ** j / j * np.exp(-np.outer(yf, j))
    out[~near] = yf + (-(_digamma(af) + np.euler_gamma)) - terms.sum(axis=1)
    return out, big_s ** (a - 1.0)


def _fall(a: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The ``y > 0`` with ``J_-(a, 1 - e^-y) = target``: safeguarded Newton, elementwise."""
    c_a = -(_digamma(a) + np.euler_gamma)
    s0 = np.minimum(a * target, 0.25) ** (1.0 / a)
    y = np.where(a * target < 0.25, -np.log1p(-s0), np.maximum(target - c_a, 0.5))
    lo = np.zeros_like(target)
    hi = np.abs(target) + np.abs(c_a) + 50.0
    todo = np.arange(target.size)
    for _ in range(_ROOT_STEPS):
        yt = y[todo]
        value, slope = _j_minus(a[todo], yt)
        resid = value - target[todo]
        lo[todo] = np.where(resid < 0, yt, lo[todo])
        hi[todo] = np.where(resid > 0, yt, hi[todo])
        step = resid / slope
        done = np.abs(step) <= 4 * np.finfo(float).eps * yt  # Newton step at rounding
        new = yt - step
        inside = (new > lo[todo]) & (new < hi[todo])
        new = np.where(done, yt, np.where(inside, new, 0.5 * (lo[todo] + hi[todo])))
        y[todo] = new
        todo = todo[~done]
        if todo.size == 0:
            return y
    raise RuntimeError("vertical throw: landing did not converge")  # pragma: no cover


def vertical_flights(beta: np.ndarray, p: float | np.ndarray) -> Flight:
    """Flight of the vertical throw for each drag number in ``beta`` (a 1-D array, all > 0).

    ``p`` is one exponent for all elements or one per element (an array of the shape of
    ``beta``).  With ``s = beta v^p`` up and ``s = (v/v_t)^p`` down (``v_t = beta^(-1/p)``),
    and ``a = 2/p`` (height) or ``1/p`` (time),

    .. math::

        H = \\frac{\\beta^{-2/p}}{p} J_+(2/p, \\beta),\\quad
        T_{up} = \\frac{\\beta^{-1/p}}{p} J_+(1/p, \\beta),\\quad
        J_-(2/p, S_f) = J_+(2/p, \\beta),\\quad
        T_{dn} = \\frac{v_t}{p} J_-(1/p, S_f),

    with ``J_+(a, X) = int_0^X s^(a-1)/(1+s) ds``, ``J_-(a, S) = int_0^S s^(a-1)/(1-s) ds``
    and ``v_f = v_t S_f^(1/p)``.  The landing is solved in ``y = -log(1 - S_f)``, in which
    ``dJ_-/dy = S^(a-1)`` is smooth and which resolves ``v_f = v_t`` to rounding.  All
    elements at once, whatever their ``p``; the closed forms for the elements with
    ``p = 2``.  Accuracy: a few 1e-15 relative (tested against :func:`vertical_flight` and
    mpmath).
    """
    beta = np.asarray(beta, dtype=float)
    p = np.broadcast_to(np.asarray(p, dtype=float), beta.shape)
    out = Flight.empty(beta.size)
    out.range[:] = 0.0
    out.impact_angle[:] = np.pi / 2
    closed = p == 2.0
    if closed.any():
        b = beta[closed]
        r = np.sqrt(b)
        height = np.log1p(b) / (2.0 * b)
        out.arc_length[closed] = 2.0 * height
        out.flight_time[closed] = (np.arctan(r) + np.arcsinh(r)) / r
        out.max_height[closed] = height
        out.impact_speed[closed] = 1.0 / np.sqrt(1.0 + b)
    rest = ~closed
    if rest.any():
        b, q = beta[rest], p[rest]
        v_t = b ** (-1.0 / q)
        j_height = _j_plus(2.0 / q, b)  # scaled by beta^(-2/p) = v_t^2
        height = j_height / q
        t_up = _j_plus(1.0 / q, b) / q
        y = _fall(2.0 / q, b ** (2.0 / q) * j_height)
        t_dn = v_t * _j_minus(1.0 / q, y)[0] / q
        out.arc_length[rest] = 2.0 * height
        out.flight_time[rest] = t_up + t_dn
        out.max_height[rest] = height
        out.impact_speed[rest] = v_t * (-np.expm1(-y)) ** (1.0 / q)
    return out


def _vertical(height: float, time: float, v_f: float) -> Flight:
    one = np.ones(1)
    return Flight(
        arc_length=2.0 * height * one,
        flight_time=time * one,
        range=0.0 * one,
        max_height=height * one,
        impact_speed=v_f * one,
        impact_angle=np.pi / 2 * one,
    )
