"""Vacuum: closed forms (``v0 = g = 1``).

.. math::

    L(\\theta) = \\sin\\theta + \\cos^2\\theta\\,\\operatorname{artanh}(\\sin\\theta),\\quad
    T = 2\\sin\\theta,\\quad R = \\sin 2\\theta,\\quad H = \\tfrac12\\sin^2\\theta .

The arc length is the integral of the speed ``sqrt(cos^2 + (sin - t)^2)`` over ``0..T``.
``artanh(sin theta)`` is evaluated as ``asinh(tan theta)``, which stays finite at
``theta = pi/2`` where ``cos^2 theta`` sends the term to zero: ``L = 1 = 2H``.
Accuracy: a few ulps (no cancellation: every term is positive).  Maximum at
``sin(theta) artanh(sin theta) = 1``, ``theta* = 56.4658 deg``, ``L* = 1.19968 v0^2/g``.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight


def vacuum_flight(theta: np.ndarray) -> Flight:
    """Closed-form flight in vacuum for launch angles ``theta`` (radians, ``(0, pi/2]``)."""
    s, c = np.sin(theta), np.cos(theta)
    vertical = theta >= np.pi / 2
    c = np.where(vertical, 0.0, c)
    with np.errstate(divide="ignore"):
        gd_inv = np.where(vertical, 0.0, np.arcsinh(s / np.where(vertical, 1.0, c)))
    return Flight(
        arc_length=s + c * c * gd_inv,
        flight_time=2.0 * s,
        range=2.0 * s * c,
        max_height=0.5 * s * s,
        impact_speed=np.ones_like(theta),
        impact_angle=np.asarray(theta, dtype=float).copy(),
    )
