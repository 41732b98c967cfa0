"""The hodograph's fast path against independent references (strength 3), and its parts.

The engine integrates ``q`` by the panel's interpolant, lands by one Gauss rule and a
second-order Taylor step from the interpolant's root, and marches in blocks of
:data:`arcmax.core.hodograph.BLOCK` elements with work arrays reused between panels.
These tests hold that path to the promise over the whole domain against the 40-digit
z-form mpmath reference (:func:`mp_reference.mp_flight_z`): drag numbers 1e4 to 1e6,
angles 1e-6 to 90 degrees, every exponent group (1, 2 and a per-element ``p``), and report
the measured error.  The engine is held to 1e-12, a hundredth of the promise, so that a
loss of digits in the fast path shows here before it reaches the promise.
"""

import numpy as np
import pytest
from references.mp_reference import mp_flight_z

from arcmax.core import hodograph, landing, panels
from arcmax.core.hodograph import hodograph_flight
from arcmax.core.quadrature import barycentric_weights, cumulative_matrix, gauss_legendre

MEASURED = 1e-12
KEYS = ("arc_length", "flight_time", "range", "max_height", "impact_speed")

CASES = [
    (1e-6, 1e4, 2.0),
    (1e-3, 1e6, 2.0),
    (45.0, 1e5, 2.0),
    (89.9999, 1e6, 2.0),
    (1e-6, 1e6, 1.5),
    (10.0, 1e4, 1.5),
    (89.9, 1e6, 1.5),
    (30.0, 1e6, 0.5),
    (80.0, 1e5, 3.0),
    (1e-4, 1e6, 4.0),
    (60.0, 1e4, 4.0),
    (20.0, 1e5, 1.0),
]


@pytest.mark.parametrize(("theta_deg", "beta", "p"), CASES)
def test_fast_path_against_mpmath(theta_deg, beta, p):
    theta = np.radians(theta_deg)
    flight = hodograph_flight(np.array([theta]), beta, p)
    z_f = float(np.arcsinh(np.tan(flight.impact_angle[0])))
    exact = mp_flight_z(theta, beta, p, z_guess=z_f)
    for key in KEYS:
        err = abs(getattr(flight, key)[0] / float(exact[key]) - 1)
        assert err < MEASURED, f"{key}: relative error {err:.2e}"


def test_blocks_match_single_elements():
    # A sweep longer than a block, against each angle alone: the block boundaries and the
    # work arrays reused between panels change nothing beyond the last bits.
    theta = np.radians(np.linspace(0.01, 89.99, 2 * hodograph.BLOCK + 37))
    pick = np.array([0, hodograph.BLOCK - 1, hodograph.BLOCK, 2 * hodograph.BLOCK + 36])
    for p in (2.0, 1.5):
        batch = hodograph_flight(theta, 30.0, p)
        for i in pick:
            one = hodograph_flight(theta[i : i + 1], 30.0, p)
            for key in KEYS:
                got, ref = getattr(batch, key)[i], getattr(one, key)[0]
                assert abs(got / ref - 1) < 1e-14, f"p={p} angle {i} {key}"


@pytest.mark.parametrize("p", [2.0, 1.5, 1.0])
def test_an_angle_alone_equals_it_in_a_batch(p):
    # Bit for bit: the node sums run in one order for every column (einsum on contiguous
    # arrays of two columns or more), so an angle's results do not depend on the angles
    # marched beside it, the block it falls in or the panel at which its neighbours land.
    theta = np.radians(np.linspace(0.01, 89.99, 20_000))
    pick = [0, 1, hodograph.BLOCK - 1, hodograph.BLOCK, 7777, 19_999]
    for beta in (1e-3, 1.0, 1e6):
        batch = hodograph_flight(theta, beta, p)
        for i in pick:
            one = hodograph_flight(theta[i : i + 1], beta, p)
            for key in (*KEYS, "impact_angle"):
                assert getattr(batch, key)[i] == getattr(one, key)[0], (beta, i, key)


def test_interpolant_root_solves_the_cumulative_integral():
    # Strength 1: for dy a polynomial of degree < order the interpolant is dy itself, so the
    # root of int_-1^x dy = target is known: dy = 1 + x/2 + 3 x^3/10 (positive on [-1, 1])
    # integrates to F(x) = x + x^2/4 + 3 x^4/40 - F(-1).
    med = panels._Panels(None)
    x = med.x[:, 0]
    dy = np.repeat((1.0 + x / 2 + 0.3 * x**3)[:, None], 5, axis=1)

    def big_f(t):
        return t + t**2 / 4 + 3 * t**4 / 40

    root = np.array([-0.999, -0.5, 0.0, 0.7, 0.999999])
    target = big_f(root) - big_f(-1.0)
    got = landing._interpolant_root(med, dy, target, steps=3)
    assert np.max(np.abs(got - root)) < 1e-14
    # The landing's first guess (GUESS_STEPS): within the 1e-9 of the width it promises.
    guess = landing._interpolant_root(med, dy, target)
    assert np.max(np.abs(guess - root)) < 1e-9


def test_barycentric_weights_interpolate_a_polynomial():
    x, _ = gauss_legendre(16)
    pts = np.concatenate([[-1.0], x])
    w = barycentric_weights(pts)[:, None]
    poly = np.polynomial.Polynomial(np.linspace(1.0, 2.0, pts.size))  # degree 16
    at = np.array([-0.99, -0.3, 0.123, 0.95])
    work = [np.empty((pts.size, at.size)) for _ in range(2)]
    got = landing._barycentric(w, pts[:, None], poly(pts)[:, None] + 0 * at, at, work)
    assert np.max(np.abs(got / poly(at) - 1)) < 1e-14


@pytest.mark.parametrize("p", [1.0, 2.0, 1.5, 0.25, 3.0, 4.0])
def test_interpolant_of_q_integrand_at_rounding(p):
    # The claim behind ORDERS and MAX_GROWTH: the interpolant's cumulative integral of
    # cosh^p over the widest panel is exact to ~1e-15 of the panel's integral, against
    # mpmath, where the integrand grows fastest (z up to 20) and near the apex.
    import mpmath as mp

    group = p if p in (1.0, 2.0) else None
    order = panels.ORDERS[group]
    width = float(panels._max_width(np.array([p]))[0])
    x, _ = gauss_legendre(order)
    cum = cumulative_matrix(order)
    worst = 0.0
    for a in (0.0, 2.0, 19.0):
        half = width / 2
        z = a + half * (1 + x)
        left = (cum @ np.cosh(z) ** p) * half
        with mp.workdps(30):
            exact = [float(mp.quad(lambda t: mp.cosh(t) ** p, [a, zi])) for zi in z]
            total = float(mp.quad(lambda t: mp.cosh(t) ** p, [a, a + width]))
        worst = max(worst, float(np.max(np.abs(left - exact))) / total)
    assert worst < 1e-14, f"{worst:.1e}"
