"""The end of a long fall at nearly terminal speed, in closed form (:mod:`arcmax.core.hodograph`).

Beyond :data:`TAIL_Z` in ``z`` the speed is ``v_t (1 + kappa e^(-p (z - z_c)))^(-1/p)``
exactly, and the rest of the fall, however long, is summed by convergent series
(:func:`_tail`).
"""

from __future__ import annotations

import numpy as np

#: Beyond this |z|, tanh z == 1 and sech z < 1.2e-8 in double precision.
TAIL_Z = 19.0
#: The analytic tail starts once ``|kappa| = |(v_t/v)^p - 1| <= KAPPA_TAIL`` (beyond
#: :data:`TAIL_Z`): its series then converge geometrically (ratio <= 0.1) and the drop
#: equation is well conditioned (``v^2/v_t^2 >= 1.1^(-8)`` for ``p >= 0.25``).
KAPPA_TAIL = 0.1
#: Terms of the tail series: ``C(n+7, 7) 0.1^n < 1e-20`` for ``n = 30`` (worst case p = 0.25).
TAIL_TERMS = 30
#: Newton steps for the tail's landing (monotone convergence, quadratic; a few suffice).
TAIL_NEWTON = 40


def _tail(
    rest: np.ndarray, z_c: np.ndarray, v_t: np.ndarray, kappa: np.ndarray, p: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""The rest of the fall beyond ``z_c >= TAIL_Z``, in closed form (``p`` per element).

    There ``tanh z = 1`` and ``cosh z = e^z/2`` to rounding, so ``int (c cosh)^p`` is
    elementary and the speed is exactly

    .. math::

        v(z) = v_t\,(1 + \kappa\,e^{-p(z - z_c)})^{-1/p},\qquad
        \kappa = (v_t/v(z_c))^p - 1,

    the approach to the terminal speed ``v_t``.  With ``D = rest/v_t^2`` the landing
    ``z_f = z_c + Delta`` solves ``Delta + I_{2/p}(Delta) = D``, where

    .. math::

        I_a(\Delta) = \int_0^\Delta [(1 + \kappa e^{-p\zeta})^{-a} - 1]\,d\zeta
          = \sum_{n\ge1} \frac{(a)_n (-\kappa)^n}{n!\,n p}\,(1 - e^{-n p \Delta}),

    (convergent for ``|kappa| <= KAPPA_TAIL``), by Newton steps, which converge monotonically
    from ``Delta = D (1 + kappa)^(2/p)`` since the equation is convex or concave.  Then the
    arc length is ``rest`` (``ds = dy``), the time ``v_t (Delta + I_{1/p})`` and the range
    ``2 v_t^2 e^{-z_c} sum_n (a)_n (-kappa)^n/n! (1 - e^{-(1+np) Delta})/(1 + np)``.
    No term cancels, however long the fall (``Delta`` up to ~1e30).

    Returns the increments ``(3, k)`` of arc length, time and range, the impact speed and
    ``z_f``.
    """
    n = np.arange(1, TAIL_TERMS + 1)
    pc = p[:, None]

    def coefficients(a: np.ndarray) -> np.ndarray:  # (a)_n (-kappa)^n / n!, n = 0..TAIL_TERMS
        ratios = (a[:, None] + n - 1.0) / n
        return np.cumprod(
            np.concatenate([np.ones((len(kappa), 1)), -kappa[:, None] * ratios], axis=1),
            axis=1,
        )

    drop_c, time_c = coefficients(2.0 / p), coefficients(1.0 / p)

    def integral(coeffs: np.ndarray, delta: np.ndarray, pk: np.ndarray) -> np.ndarray:
        decay = -np.expm1(-pk[:, None] * n[None, :] * delta[:, None])
        return (coeffs[:, 1:] / n[None, :] * decay).sum(axis=1) / pk

    target = rest / (v_t * v_t)
    delta = target * (1.0 + kappa) ** (2.0 / p)
    todo = np.arange(len(rest))
    for _ in range(TAIL_NEWTON):
        d, pt = delta[todo], p[todo]
        resid = d + integral(drop_c[todo], d, pt) - target[todo]
        slope = (1.0 + kappa[todo] * np.exp(-pt * d)) ** (-2.0 / pt)
        new = d - resid / slope
        delta[todo] = new
        todo = todo[np.abs(new - d) > 4 * np.finfo(float).eps * np.abs(new)]
        if todo.size == 0:
            break
    else:  # pragma: no cover - monotone quadratic convergence
        raise RuntimeError("terminal tail: landing did not converge")
    time = v_t * (delta + integral(time_c, delta, p))
    m = 1.0 + pc * np.concatenate([[0.0], n])[None, :]
    decay = -np.expm1(-m * delta[:, None])
    x_range = 2.0 * v_t * v_t * np.exp(-z_c) * (drop_c / m * decay).sum(axis=1)
    v_f = v_t * (1.0 + kappa * np.exp(-p * delta)) ** (-1.0 / p)
    return np.stack([rest, time, x_range]), v_f, z_c + delta
