"""Dispatch of a validated :class:`~arcmax.params.LaunchProblem` to its numerical method.

The core methods (:mod:`arcmax.core`) work in units ``v0 = g = 1``; this module picks the
method for each angle and scales the results back: lengths by ``v0^2/g``, times by ``v0/g``,
speeds by ``v0``.  That every length is ``(v0^2/g) Lambda(beta, theta)`` is the scaling law
that the property tests check.

========== ===================================================================
model      method
========== ===================================================================
vacuum     closed forms (:mod:`arcmax.core.vacuum`)
linear     closed forms with a Lambert-W flight time (:mod:`arcmax.core.linear`);
           hodograph quadrature where the closed-form arc length cancels
           (``beta < 0.3`` or ``theta < 1 deg``)
quadratic  hodograph quadrature with the closed-form speed (:mod:`arcmax.core.hodograph`)
power      hodograph quadrature, nested quadrature for the speed
========== ===================================================================

The vertical throw ``theta = pi/2`` of a drag model uses :mod:`arcmax.core.vertical`.
:func:`dimensionless_flights` evaluates elementwise ``(beta, theta)`` pairs of one model in one
vectorised pass, for studies of many points; for ``power`` the exponent may differ per pair too.
"""

from __future__ import annotations

import numpy as np

from arcmax.core.flight import Flight
from arcmax.core.hodograph import hodograph_flight
from arcmax.core.linear import closed_form_ok, linear_flight
from arcmax.core.vacuum import vacuum_flight
from arcmax.core.vertical import vertical_flights
from arcmax.params import LaunchProblem

#: The stated relative accuracy of arc length, flight time and range for
#: ``0 <= beta <= BETA_MAX = 1e6`` (the tests measure ~1e-13 or better against independent
#: references).
ACCURACY = 1e-10

#: Drag numbers below this are computed as vacuum: drag changes every quantity by O(beta)
#: relative (first-order perturbation), far below rounding, while ``beta^(-2/p)`` (the
#: terminal speed squared) and ``beta^(2/p)`` in the vertical throw would leave the double
#: range below beta ~ 1e-37 at p = 0.25.
BETA_NEGLIGIBLE = 1e-30


def dimensionless_flights(
    model: str, p: float | np.ndarray, beta: np.ndarray, theta: np.ndarray
) -> Flight:
    """Flight quantities in units ``v0 = g = 1`` for elementwise pairs ``(beta[i], theta[i])``.

    Parameters
    ----------
    model : str
        A drag model of :data:`arcmax.params.MODELS` (``"vacuum"`` ignores ``beta``).
    p : float or numpy.ndarray
        The model's velocity exponent (``LaunchProblem.p``; unused for vacuum): one for all pairs,
        or, for ``model="power"``, one per pair (an array of the shape of ``beta``, each
        already checked, 0.25 to 4), so that points with different exponents share a call.
    beta : numpy.ndarray
        Drag numbers ``n v0^p / g``, 1-D float, already checked (``0 <= beta <= BETA_MAX``);
        ``beta[i] == 0`` is the vacuum for that pair (as is any ``beta[i] <``
        :data:`BETA_NEGLIGIBLE`, 1e-30, whose effect is below rounding).
    theta : numpy.ndarray
        Launch angles in radians, same shape as ``beta``, already checked
        (:func:`arcmax.params.check_angles`, ``0 < theta <= pi/2``).

    Returns
    -------
    Flight
        One entry per pair, relative error <= :data:`ACCURACY` in arc length, flight time and
        range.  All pairs of one method are evaluated together: the hodograph march carries a
        per-element ``beta`` and ``p`` (panel widths, exponents, terminal speed and tail; the
        pairs with ``p`` exactly 1 or 2 in a group each, with the closed-form ``q``), the
        vertical throw and the linear closed forms take ``beta`` (and ``p``) as arrays.
        Memory is O(pairs x panel order).  The same arrays give bit-identical results; a
        pair evaluated in another batch (or with other exponents beside it) may differ in
        the last bits (the panel rules' matrix products round by blocks of the batch).
    """
    theta = np.asarray(theta, dtype=float)
    beta = np.asarray(beta, dtype=float)
    p = np.broadcast_to(np.asarray(p, dtype=float), theta.shape)
    out = Flight.empty(len(theta))
    vac = np.ones(len(theta), dtype=bool) if model == "vacuum" else beta < BETA_NEGLIGIBLE
    if vac.any():
        out.put(vac, vacuum_flight(theta[vac]))
    vertical = (theta >= np.pi / 2) & ~vac
    if model == "linear":
        closed = (closed_form_ok(theta, beta) | vertical) & ~vac
        if closed.any():
            out.put(closed, linear_flight(theta[closed], beta[closed]))
        rest = ~closed & ~vac
    else:
        if vertical.any():
            out.put(vertical, vertical_flights(beta[vertical], p[vertical]))
        rest = ~vertical & ~vac
    if rest.any():
        out.put(rest, hodograph_flight(theta[rest], beta[rest], p[rest]))
    return out


def dimensionless_flight(medium: LaunchProblem, theta: np.ndarray) -> Flight:
    """Flight quantities in units ``v0 = g = 1`` for checked angles ``theta`` (radians).

    The single-medium form of :func:`dimensionless_flights`.
    """
    theta = np.asarray(theta, dtype=float)
    return dimensionless_flights(medium.model, medium.p, np.full(theta.shape, medium.beta), theta)


def evaluate(medium: LaunchProblem, theta: np.ndarray) -> dict[str, np.ndarray]:
    """The sweep quantities in physical units for checked angles ``theta``.

    Parameters
    ----------
    medium : LaunchProblem
        A validated launch problem (:func:`arcmax.params.make_medium`).
    theta : numpy.ndarray
        Launch angles, radians, already checked by :func:`arcmax.params.check_angles`.

    Returns
    -------
    dict of numpy.ndarray
        ``arc_length`` and ``range`` (m), ``flight_time`` (s), ``max_height`` (m),
        ``impact_speed`` (m/s) and ``impact_angle_deg``; relative error <= :data:`ACCURACY`.
    """
    flight = dimensionless_flight(medium, np.asarray(theta, dtype=float))
    length, time = medium.length_scale, medium.time_scale
    return {
        "arc_length": flight.arc_length * length,
        "flight_time": flight.flight_time * time,
        "range": flight.range * length,
        "max_height": flight.max_height * length,
        "impact_speed": flight.impact_speed * medium.v0,
        "impact_angle_deg": np.degrees(flight.impact_angle),
    }
