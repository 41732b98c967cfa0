"""The public API: :func:`sweep`, :func:`sweep_arrays`, :func:`optimum` and :func:`optima`."""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from arcmax.core.flight import Flight
from arcmax.core.optimize import maximise
from arcmax.engine import dimensionless_flights, evaluate
from arcmax.params import (
    THETA_MIN_RAD,
    LaunchProblem,
    check_angles,
    check_array_input,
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
#: Objectives of :func:`optimum` and :func:`optima`.
OBJECTIVES = ("arc_length", "range")


class UnitsWarning(UserWarning):
    """A launch speed was given without ``g``, so the result is for ``g = 1``.

    Every function takes SI numbers or the dimensionless ones of the paper (``v0 = g = 1``
    setting the scale, ``n`` then the drag number ``beta``), and cannot tell which a caller
    means: a launch speed in m/s with ``g`` left at 1 is most likely a forgotten ``g``.  Give
    ``g=9.81`` (m/s^2) for SI numbers, or ``g=1`` to say that the dimensionless problem is
    meant; either silences it.
    """


def _gravity(g: ArrayLike | None, v0_given: bool, function: str) -> ArrayLike:
    """``g``, or 1 when it is left out: with a :class:`UnitsWarning` if ``v0`` was given."""
    if g is not None:
        return g
    if v0_given:
        warnings.warn(
            f"arcmax.{function}: g is not given, so g = 1 (dimensionless units: v0 = g = 1 "
            "set the scale); for SI numbers pass g=9.81 (m/s^2), or g=1 to say so",
            UnitsWarning,
            stacklevel=3,
        )
    return 1.0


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


def _angles(
    theta_rad: ArrayLike | None, theta_deg: ArrayLike | None
) -> tuple[np.ndarray, np.ndarray]:
    """Checked angles in radians and degrees from exactly one of the two arguments.

    Angles given in degrees are returned in degrees as given (as floats), so that 30 stays 30
    and not ``degrees(radians(30)) = 29.999999999999996``.
    """
    if (theta_rad is None) == (theta_deg is None):
        raise ValueError(
            "give the launch angles as exactly one of theta_rad (radians) and theta_deg "
            f"(degrees); got {'both' if theta_rad is not None else 'neither'}"
        )
    if theta_rad is not None:
        theta = check_angles(theta_rad)
        return theta, np.degrees(theta)
    degrees = check_angles(theta_deg, "theta_deg", unit="deg")
    return np.maximum(np.minimum(np.radians(degrees), np.pi / 2), THETA_MIN_RAD), degrees


def _points(
    model: str, n: ArrayLike, v0: ArrayLike, g: ArrayLike, p: ArrayLike | None
) -> list[LaunchProblem]:
    """One validated :class:`LaunchProblem` per point of the broadcast ``n``, ``v0``, ``g``, ``p``.

    A scalar (or omitted) ``p`` is checked once, with the model, before the points; an array
    ``p`` is broadcast with the others and checked per point.
    """
    per_point = p is not None and np.ndim(p) > 0
    arrays = []
    names = ("n", "v0", "g", "p") if per_point else ("n", "v0", "g")
    listed = f"{', '.join(names[:-1])} and {names[-1]}"
    given = dict(zip(names, (n, v0, g, p), strict=False))
    _check_series_aligned(given)
    for name, value in given.items():
        if isinstance(value, str | bytes):
            raise ValueError(
                f"{name} must be a finite real number or an array of them, got {value!r}"
            )
        check_array_input(name, value)
        arrays.append(np.asarray(value, dtype=object))
    try:
        columns = np.broadcast_arrays(*arrays)
    except ValueError:
        shapes = ", ".join(f"{k}: {np.shape(a)}" for k, a in zip(names, arrays, strict=True))
        raise ValueError(f"{listed} must broadcast to one shape; got {shapes}") from None
    if columns[0].ndim > 1:
        raise ValueError(f"{listed} must be scalars or 1-D; got shape {columns[0].shape}")
    columns = [np.atleast_1d(x).tolist() for x in columns]
    if not columns[0]:
        raise ValueError(f"optima needs at least one point; {listed} are empty")
    if not per_point:
        make_medium(model, p=p)  # the model and p, once for all points
        columns.append([p] * len(columns[0]))
    media = []
    for i, (ni, vi, gi, pi) in enumerate(zip(*columns, strict=True)):
        try:
            media.append(make_medium(model, n=ni, v0=vi, g=gi, p=pi))
        except ValueError as err:
            values = f"n={ni!r}, v0={vi!r}, g={gi!r}" + (f", p={pi!r}" if per_point else "")
            raise ValueError(f"point {i} ({values}): {err}") from None
    return media


def _check_series_aligned(given: dict[str, object]) -> None:
    """Refuse pandas Series with different indexes: the points are paired by position.

    Pairing ``n`` of index ``[5, 7]`` with ``v0`` of index ``[7, 5]`` by position would pair
    values of different labels; arcmax does not align them (that is the caller's choice of
    join), so they must carry the same index, in the same order.
    """
    series = {
        name: value
        for name, value in given.items()
        if type(value).__module__.startswith("pandas") and hasattr(value, "index")
    }
    if len(series) < 2:
        return
    (first, head), *rest = series.items()
    for name, value in rest:
        if not head.index.equals(value.index):
            raise ValueError(
                f"{first} and {name} are pandas Series with different indexes "
                f"({_labels(head.index)} and {_labels(value.index)}); points are "
                f"paired by position, so align them first ({name}.reindex({first}.index)) "
                "or pass plain arrays (.to_numpy())"
            )


def _labels(index: object) -> str:
    """The first labels of a pandas index, for a message."""
    labels = list(index[:4])  # type: ignore[index]
    return f"[{', '.join(map(repr, labels[:3]))}{', ...' if len(labels) > 3 else ''}]"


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
    model: the bracketing, the root search and the near-vertical branch run on arrays over
    all points (:mod:`arcmax.core.optimize`), with the same method and accuracy, and every
    engine call carries the points' own drag numbers and exponents.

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
        Drag exponent for ``model="power"``: one for all points, or one per point (broadcast
        with ``n``, ``v0`` and ``g``; each checked with its point).  The results of a point do
        not depend on the other points' exponents beyond the last bits of the engine's
        values (which may move a root by ~1e-12 degrees; see
        :func:`arcmax.engine.dimensionless_flights`).
    objective : {"arc_length", "range"}, default "arc_length"
        What to maximise: the arc length or the range (horizontal distance at landing).
    theta_rad : array_like, optional
        Angles (1-D, radians, ``0 < theta <= pi/2``) of a sweep already computed for every
        point, to bracket the maximum with instead of the built-in 0.5-degree grid.
    values : array_like, optional
        The objective on ``theta_rad``, shape ``(points, angles)``, metres (e.g. the
        ``arc_length`` or ``range`` columns of :func:`sweep_arrays`).  Needs ``theta_rad``.

    Returns
    -------
    dict of numpy.ndarray
        One entry per point under the keys of :func:`optimum`: ``model``, ``objective``
        (strings), ``n``, ``v0``, ``g``, ``p``, ``beta``, ``theta_max_deg``,
        ``theta_max_rad`` and ``theta_max_uncertainty_deg`` (the maximiser of the objective
        and how far the true maximum may lie), and the flight at that angle:
        ``arc_length_max`` (m; the arc length at ``theta_max``, which is the maximal arc length
        only for ``objective="arc_length"``), ``flight_time`` (s), ``range`` (m; the maximal
        range for ``objective="range"``), ``max_height`` (m), ``impact_speed`` (m/s) and
        ``impact_angle_deg``.

    Notes
    -----
    Accuracy as for :func:`optimum`, whether or not a sweep is given: the sweep only brackets
    the maximum (a point whose bracket does not hold it is bracketed again on the built-in
    grid).  The range is odd about the vertical and vanishes there, so its maximum is always
    interior; under strong drag it moves towards 0 (about 0.6 degrees for linear drag at
    ``beta = 1000``).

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
    size = len(media)
    first = media[0]
    beta = np.array([m.beta for m in media])
    exponent = np.array([m.p for m in media])
    length = np.array([m.length_scale for m in media])
    sweep_theta, sweep_values = _sweep_bracket(theta_rad, values, size, length)

    def evaluate_objective(index: np.ndarray, theta: np.ndarray) -> np.ndarray:
        return getattr(_flights(first.model, exponent[index], beta[index], theta), objective)

    theta, uncertainty = maximise(
        evaluate_objective, size, objective, theta=sweep_theta, values=sweep_values
    )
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


def _sweep_bracket(
    theta_rad: ArrayLike | None, values: ArrayLike | None, size: int, length: np.ndarray
) -> tuple[np.ndarray | None, np.ndarray | None]:
    """Checked sweep angles and the objective on them in units ``v0^2/g``, or ``None``."""
    if theta_rad is None and values is None:
        return None, None
    if theta_rad is None or values is None:
        raise ValueError(
            "theta_rad and values go together: give both (a sweep to bracket with) or neither"
        )
    theta = check_angles(theta_rad)
    check_array_input("values", values)
    try:
        table = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("values must be real numbers, shape (points, angles)") from None
    if table.shape != (size, theta.size):
        raise ValueError(
            f"values must have shape (points, angles) = ({size}, {theta.size}); got {table.shape}"
        )
    if not np.isfinite(table).all():
        raise ValueError("values must be finite")
    return theta, table / length[:, None]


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
