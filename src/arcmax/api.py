"""The public API: :func:`sweep`, :func:`sweep_arrays`, :func:`optimum` and :func:`optima`."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from arcmax.api_input import _angles, _gravity, _points, _sweep_bracket
from arcmax.core.flight import Flight
from arcmax.core.objectives import OBJECTIVES as OBJECTIVE_SPECS
from arcmax.core.optimize import maximise
from arcmax.engine import dimensionless_flights, evaluate
from arcmax.params import (
    LaunchProblem,
    make_medium,
)

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

#: Columns of :func:`sweep`, in order.
SWEEP_COLUMNS = (
    "theta_rad",
    "theta_deg",
    "arc_length",
    "flight_time",
    "range",
    "max_height",
    "impact_speed",
    "impact_angle_deg",
)

#: Most (beta, theta) pairs per engine call in :func:`optima`: the engine's memory is
#: O(pairs x panel order), ~20 MB per 10^5 pairs; larger batches are split (deterministically,
#: so results stay reproducible).
_PAIRS_PER_CALL = 1 << 16
#: Objectives of :func:`optimum` and :func:`optima`: those the optimiser knows.
OBJECTIVES = tuple(OBJECTIVE_SPECS)


def sweep(
    model: str,
    theta_rad: ArrayLike | None = None,
    *,
    theta_deg: ArrayLike | None = None,
    n: float = 0.0,
    v0: float | None = None,
    g: float | None = None,
    p: float | None = None,
) -> pd.DataFrame:
    """Arc length and the other flight quantities at each launch angle.

    The projectile starts at the origin with speed ``v0`` at angle ``theta`` and moves under
    ``dv/dt = -g y_hat - n |v|^(p-1) v`` until it returns to launch height.

    Parameters
    ----------
    model : {"vacuum", "linear", "quadratic", "power"}
        The drag law: none, ``p = 1``, ``p = 2`` or the exponent ``p``.
    theta_rad : array_like, optional
        Launch angles, radians, ``0 < theta <= pi/2``.
    theta_deg : array_like, optional
        Launch angles, degrees, ``0 < theta <= 90``: give exactly one of ``theta_rad`` and
        ``theta_deg``.  The ``theta_deg`` column then holds exactly these values.
    n : float, default 0
        Drag strength (>= 0; ignored for vacuum): 1/s for linear drag, 1/m for quadratic,
        ``m^(1-p) s^(p-2)`` in general (:func:`arcmax.quadratic_drag_strength` gives it
        for a ball in air).
    v0 : float, optional
        Launch speed, m/s (> 0); 1 when left out.
    g : float, optional
        Gravity, m/s^2 (> 0): 9.81 for SI numbers at the Earth's surface.  Left out it is 1,
        the dimensionless units of the paper (``v0 = g = 1`` set the scale and ``n`` is the
        drag number ``beta``); a ``v0`` given without ``g`` then warns (:class:`UnitsWarning`),
        since SI numbers with ``g = 1`` give another gravity's answer.
    p : float, optional
        Drag exponent for ``model="power"``, ``0.25 <= p <= 4`` (:data:`arcmax.params.P_RANGE`).

    Returns
    -------
    pandas.DataFrame
        One row per angle with :data:`SWEEP_COLUMNS`: angle (rad, deg), arc length (m), flight
        time (s), range (m), apex height (m), impact speed (m/s) and impact angle below the
        horizontal (deg).

    Notes
    -----
    Accuracy: relative error <= 1e-10 in arc length, flight time and range for every model,
    ``0 < theta <= 90`` degrees and ``0 <= n v0^p / g <= BETA_MAX`` (1e6), as checked in the
    tests against closed forms, the paper and a DOP853 reference.

    Raises
    ------
    ValueError
        For an unknown model, a parameter out of range, an angle outside (0, pi/2] (or
        (0, 90] degrees), or neither or both of ``theta_rad`` and ``theta_deg``; for a
        masked array with masked values (masks are not honoured: pass ``.compressed()``)
        and for ``float16`` input (3 significant digits: 45.1 would be 45.09375).
    """
    import pandas as pd  # here, so that sweep_arrays and optimum stay free of pandas

    g = _gravity(g, v0 is not None, "sweep")
    return pd.DataFrame(sweep_arrays(model, theta_rad, theta_deg=theta_deg, n=n, v0=v0, g=g, p=p))


def sweep_arrays(
    model: str,
    theta_rad: ArrayLike | None = None,
    *,
    theta_deg: ArrayLike | None = None,
    n: float = 0.0,
    v0: float | None = None,
    g: float | None = None,
    p: float | None = None,
) -> dict[str, np.ndarray]:
    """The columns of :func:`sweep` as a dict of NumPy arrays, in :data:`SWEEP_COLUMNS` order.

    Same arguments, checks, units and accuracy as :func:`sweep`; for callers that need no
    DataFrame (pipeline jobs writing Parquet with pyarrow).  The angles go to the engine in
    blocks of ``_PAIRS_PER_CALL`` (65,536), so that memory stays bounded whatever their
    number: the result's 64 bytes an angle plus ~150 MB of work arrays (10^6 angles of power
    drag peak below 400 MB of resident memory, the interpreter included).
    """
    g = _gravity(g, v0 is not None, "sweep_arrays")
    medium = make_medium(model, n=n, v0=1.0 if v0 is None else v0, g=g, p=p)
    theta, degrees = _angles(theta_rad, theta_deg)
    out = {"theta_rad": theta, "theta_deg": degrees}
    out.update({name: np.empty(theta.size) for name in SWEEP_COLUMNS[2:]})
    # The engine's work arrays grow with the angles of one call (~2 kB an angle for power
    # drag): calls of at most _PAIRS_PER_CALL angles keep a sweep of 10^6 angles under
    # ~250 MB, its result columns (64 B an angle) included.
    for start in range(0, theta.size, _PAIRS_PER_CALL):
        part = slice(start, start + _PAIRS_PER_CALL)
        for name, values in evaluate(medium, theta[part]).items():
            out[name][part] = values
    return {name: out[name] for name in SWEEP_COLUMNS}


def optima(
    model: str,
    *,
    n: ArrayLike,
    v0: ArrayLike,
    g: ArrayLike | None = None,
    p: ArrayLike | None = None,
    objective: str = "arc_length",
    theta_rad: ArrayLike | None = None,
    values: ArrayLike | None = None,
) -> dict[str, np.ndarray]:
    """The launch angle that maximises an objective for many points at once.

    The batched form of :func:`optimum` for points ``(n[i], v0[i], g[i], p[i])`` of one drag
    model, each with its own drag number and exponent: the bracketing, the root search and
    the near-vertical branch run on arrays over all points (:mod:`arcmax.core.optimize`).

    Parameters
    ----------
    model : {"vacuum", "linear", "quadratic", "power"}
        The drag law, as for :func:`sweep`.
    n, v0 : array_like
        Drag strength and launch speed (m/s), broadcast to one 1-D shape of points with
        ``g``; each point is checked as by :func:`sweep`.  Points are paired by position:
        pandas Series with different indexes are refused, not aligned (align them with
        ``.reindex`` first); masked arrays with masked values and floats narrower than
        float32 are refused.
    g : array_like, optional
        Gravity, m/s^2: 9.81 for SI numbers.  Left out it is 1 (the dimensionless units of
        the paper), with a :class:`UnitsWarning`, as for :func:`sweep`.
    p : float or array_like, optional
        Drag exponent for ``model="power"``, one for all points or one per point (broadcast
        and checked with its point); other points' exponents move a point's root by at most
        ~1e-12 degrees, the engine's last bits (:func:`arcmax.engine.dimensionless_flights`).
    objective : {"arc_length", "range"}, default "arc_length"
        What to maximise (the range: horizontal distance at landing).
    theta_rad : array_like, optional
        Angles (1-D, radians, ``0 < theta <= pi/2``) of a sweep already computed for every
        point, to bracket the maximum with instead of the built-in 0.5-degree grid.
    values : array_like, optional
        The objective on ``theta_rad``, shape ``(points, angles)``, metres (e.g. the
        ``arc_length`` or ``range`` columns of :func:`sweep_arrays`).  Needs ``theta_rad``.

    Returns
    -------
    dict of numpy.ndarray
        One entry per point under the keys of :func:`optimum` (``model``, ``objective``,
        ``n``, ``v0``, ``g``, ``p``, ``beta``, ``theta_max_deg``, ``theta_max_rad``,
        ``theta_max_uncertainty_deg``, and the flight at that angle: ``arc_length_max``,
        ``flight_time``, ``range``, ``max_height``, ``impact_speed``, ``impact_angle_deg``).

    Notes
    -----
    Accuracy as for :func:`optimum`, whether or not a sweep is given: the sweep only brackets
    the maximum (a point whose bracket does not hold it is bracketed again on the built-in
    grid).  The range's maximum is always interior; under strong drag it moves towards 0
    (about 0.6 degrees for linear drag at ``beta = 1000``).

    Raises
    ------
    ValueError
        For an unknown model or objective, a point out of range (naming its index and
        values), or sweep angles or values of the wrong shape.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {', '.join(OBJECTIVES)}; got {objective!r}")
    g = _gravity(g, True, "optima")
    media = _points(model, n, v0, g, p)
    beta = np.array([m.beta for m in media])
    exponent = np.array([m.p for m in media])
    length = np.array([m.length_scale for m in media])
    sweep_theta, sweep_values = _sweep_bracket(theta_rad, values, len(media), length)

    def evaluate_objective(index: np.ndarray, theta: np.ndarray) -> np.ndarray:
        return getattr(_flights(media[0].model, exponent[index], beta[index], theta), objective)

    theta, uncertainty = maximise(
        evaluate_objective, len(media), objective, theta=sweep_theta, values=sweep_values
    )
    return _optima_table(media, objective, theta, uncertainty)


def _optima_table(
    media: list[LaunchProblem], objective: str, theta: np.ndarray, uncertainty: np.ndarray
) -> dict[str, np.ndarray]:
    """The result of :func:`optima`: the points, their optima and the flight there, in SI."""
    first = media[0]
    size = len(media)
    beta = np.array([m.beta for m in media])
    exponent = np.array([m.p for m in media])
    length = np.array([m.length_scale for m in media])
    at = _flights(first.model, exponent, beta, theta)
    time = np.array([m.time_scale for m in media])
    speed = np.array([m.v0 for m in media])
    return {
        "model": np.full(size, first.model),
        "objective": np.full(size, objective),
        "n": np.array([m.n for m in media]),
        "v0": speed,
        "g": np.array([m.g for m in media]),
        "p": exponent,
        "beta": beta,
        "theta_max_deg": np.degrees(theta),
        "theta_max_rad": theta,
        "theta_max_uncertainty_deg": uncertainty,
        "arc_length_max": at.arc_length * length,
        "flight_time": at.flight_time * time,
        "range": at.range * length,
        "max_height": at.max_height * length,
        "impact_speed": at.impact_speed * speed,
        "impact_angle_deg": np.degrees(at.impact_angle),
    }


def _flights(model: str, p: np.ndarray, beta: np.ndarray, theta: np.ndarray) -> Flight:
    """:func:`arcmax.engine.dimensionless_flights` in calls of at most ``_PAIRS_PER_CALL``.

    ``p`` and ``beta`` hold one value per pair.
    """
    out = Flight.empty(theta.size)
    for start in range(0, theta.size, _PAIRS_PER_CALL):
        part = slice(start, start + _PAIRS_PER_CALL)
        out.put(part, dimensionless_flights(model, p[part], beta[part], theta[part]))
    return out


def optimum(
    model: str,
    *,
    n: float = 0.0,
    v0: float | None = None,
    g: float | None = None,
    p: float | None = None,
    objective: str = "arc_length",
) -> dict[str, float | str]:
    """The launch angle that maximises the arc length (or the range), and the flight there.

    ``theta*`` is the root of ``dF/dtheta = 0`` for the objective ``F`` (arc length or range),
    bracketed on a 0.5-degree grid and solved by Brent's method on a five-point central
    difference of ``F`` (:mod:`arcmax.core.optimize`).  Solving for the stationary point, not
    maximising ``F``, keeps the full precision of the angle: the maximum is flat, so ``F``
    alone pins ``theta`` only to the square root of its own precision.

    Parameters
    ----------
    model, n, v0, g, p
        As for :func:`sweep`: ``g = 9.81`` for SI numbers; left out, ``g = 1`` (the paper's
        dimensionless units), with a :class:`UnitsWarning` if ``v0`` is given.
    objective : {"arc_length", "range"}, default "arc_length"
        What to maximise.

    Returns
    -------
    dict
        ``model``, ``objective``, ``n``, ``v0``, ``g``, ``p``, ``beta`` (= n v0^p / g),
        ``theta_max_deg``, ``theta_max_rad``, ``theta_max_uncertainty_deg`` (how far the true
        maximum may lie, see Notes), ``arc_length_max`` (m; the arc length at
        ``theta_max``), ``flight_time`` (s), ``range`` (m), ``max_height`` (m),
        ``impact_speed`` (m/s) and ``impact_angle_deg``.  Under ``objective="range"`` the
        angle maximises the range and ``range`` is the maximal range.

    Notes
    -----
    Accuracy: ``theta*`` within 1e-5 degrees (in practice ~1e-9) for
    ``0 <= beta <= BETA_MAX`` (1e6, :data:`arcmax.params.BETA_MAX`),
    except where the maximum is flatter than double precision resolves: under strong drag it
    sits within 1e-3 degrees of the vertical and its height above ``L(90)`` falls below
    ~1e-14 relative (linear drag near ``beta = 30``).  ``theta_max_uncertainty_deg`` reports
    the resolvable bound in every case, and exceeds 1e-5 only there.
    Under strong drag the optimum approaches 90 degrees (after a slight dip below the vacuum
    value at weak drag for ``p <= 1``).  ``L(theta)`` is even about the vertical, so 90 degrees
    is always stationary; for linear drag beyond ``beta ~ 25`` (``p = 0.5``: ``beta ~ 3``) the
    maximum lies within 1e-3 degrees of it and, further on, within the reported resolution of
    it; exactly 90 is returned when no angle down to 1e-7 degrees below beats the vertical.
    The range's maximum is always interior, and moves towards 0 under strong drag; for linear
    drag it matches the Lambert-W closed form within 1e-8 degrees up to ``beta = 1e3``, and
    beyond, where the range flattens (it tends to ``1/beta`` whatever the angle), within its
    reported uncertainty (below 1e-6 degrees at ``beta = 1e6``).
    """
    g = _gravity(g, v0 is not None, "optimum")
    v0 = 1.0 if v0 is None else v0
    make_medium(model, n=n, v0=v0, g=g, p=p)  # errors as for one point, without an index
    out = optima(model, n=n, v0=v0, g=g, p=p, objective=objective)
    return {
        key: (str(value[0]) if value.dtype.kind == "U" else float(value[0]))
        for key, value in out.items()
    }
