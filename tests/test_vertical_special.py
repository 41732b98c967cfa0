"""The vertical throw's special functions, in NumPy, against mpmath (40 digits).

``arcmax.core.vertical`` evaluates the digamma function and binomial coefficients itself so
that a power-law shard job reaching 90 degrees does not import ``scipy.special``.  These tests
hold them to the accuracy their docstrings promise, over the range the engine uses
(``a = 1/p`` and ``2/p`` for ``p`` 0.25 to 4) and beyond it; the vertical throw as a whole is
checked against mpmath in ``tests/test_engine_strong_drag.py``.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest

from arcmax.core.vertical import _binomials, _digamma

EPS = np.finfo(float).eps
#: The exponents of the power-law grid (P_RANGE, 0.25 to 4) by 0.01.
EXPONENTS = np.round(np.arange(25, 401) / 100.0, 2)
#: Where the engine evaluates psi: a = 1/p (flight time) and a = 2/p (height).
ENGINE_A = np.concatenate([1.0 / EXPONENTS, 2.0 / EXPONENTS])
#: The same over a dense grid of p (20,001 values): where the largest errors were found.
DENSE_P = np.linspace(0.25, 4.0, 20_001)
DENSE_A = np.concatenate([1.0 / DENSE_P, 2.0 / DENSE_P])


def _mp_digamma(x: np.ndarray) -> np.ndarray:
    with mp.workdps(40):
        return np.array([float(mp.digamma(mp.mpf(float(v)))) for v in x])


@pytest.mark.parametrize(
    "x",
    [
        DENSE_A,
        np.geomspace(0.05, 200.0, 1500),
        # psi's positive root, the integers (psi(1) = -gamma) and the half-integers.
        np.array([1.4616321449683623, 1.0, 2.0, 3.0, 0.5, 1.5, 9.999999999999998, 10.0]),
    ],
    ids=["engine-dense", "0.05-200", "special-points"],
)
def test_digamma_against_mpmath(x: np.ndarray) -> None:
    """Within 12 ulps of ``max(|psi(x)|, 1)`` (measured up to 11): an absolute bound where
    ``|psi| < 1``, which is what ``J_-`` needs (it adds ``psi`` to ``y >= 2``)."""
    exact = _mp_digamma(x)
    err = np.abs(_digamma(x) - exact) / np.maximum(np.abs(exact), 1.0)
    assert err.max() < 12 * EPS, f"{err.max() / EPS:.1f} ulps at x = {x[err.argmax()]!r}"


def test_digamma_asymptotic_series_to_two_ulps() -> None:
    """For ``x >= 10`` only the series acts (no recurrence): within 2 ulps of ``psi``, which a
    wrong coefficient (even the last, ``B_14/14``) breaks."""
    x = np.geomspace(10.0, 200.0, 800)
    exact = _mp_digamma(x)
    rel = np.abs(_digamma(x) / exact - 1.0)
    assert rel.max() < 2 * EPS, f"{rel.max() / EPS:.2f} ulps at x = {x[rel.argmax()]!r}"


@pytest.mark.parametrize("bad", [0.0, -1.0, -np.inf, np.inf, np.nan])
def test_digamma_refuses_what_it_cannot_compute(bad: float) -> None:
    with pytest.raises(ValueError, match="positive and finite"):
        _digamma(np.array([1.0, bad]))


def test_digamma_keeps_shape_and_leaves_input_alone() -> None:
    x = np.array([[0.25, 4.0], [1.0, 12.0]])
    before = x.copy()
    out = _digamma(x)
    assert out.shape == x.shape
    assert np.array_equal(x, before)
    assert out[1, 0] == pytest.approx(-np.euler_gamma, abs=4 * EPS)


def test_binomials_against_mpmath() -> None:
    """``binom(a - 1, k)``, k = 1..30 as ``J_-`` uses them: within k ulps (the docstring
    promises 2k; measured 0.65k), zeros exact."""
    terms = 30
    n = ENGINE_A - 1.0
    got = _binomials(n, terms)
    assert got.shape == (n.size, terms)
    with mp.workdps(40):
        exact = np.array(
            [[float(mp.binomial(mp.mpf(v), k)) for k in range(1, terms + 1)] for v in n]
        )
    zero = exact == 0.0  # n a non-negative integer (p = 1 and p = 2): binom(n, k > n) = 0
    assert zero.any()
    assert np.all(got[zero] == 0.0)
    k = np.broadcast_to(np.arange(1, terms + 1), exact.shape)
    rel = np.abs(got[~zero] - exact[~zero]) / np.abs(exact[~zero])
    assert np.all(rel <= k[~zero] * EPS), f"{(rel / (k[~zero] * EPS)).max():.2f} ulps per k"
