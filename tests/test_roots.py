"""The in-house Brent root finder against known roots (strength 1: exact values)."""

import math

import pytest

from arcmax.core.roots import brent


@pytest.mark.parametrize(
    ("f", "a", "b", "root"),
    [
        (lambda x: x * x - 2.0, 0.0, 2.0, math.sqrt(2.0)),
        (lambda x: math.cos(x) - x, 0.0, 1.0, 0.7390851332151607),
        (lambda x: (x - 1.0) ** 3, 0.0, 3.0, 1.0),  # triple root: bisection keeps it safe
        (lambda x: math.exp(x) - 1e-10, -30.0, 0.0, math.log(1e-10)),
        (lambda x: math.sin(x) * math.atanh(math.sin(x)) - 1.0, 0.5, 1.5, 0.9855147378623155),
    ],
)
def test_known_roots(f, a, b, root):
    assert brent(f, a, b) == pytest.approx(root, rel=1e-13, abs=1e-14)


def test_no_sign_change_is_an_error():
    with pytest.raises(ValueError, match="no sign change"):
        brent(lambda x: x * x + 1.0, -1.0, 1.0)


def test_endpoint_root():
    assert brent(lambda x: x, 0.0, 1.0) == 0.0
