"""The API's input checks: ``g`` left out (:class:`UnitsWarning`), the launch angles in
radians or degrees, the points of :func:`arcmax.optima` broadcast and validated one by one
(each error naming the point), pandas Series paired by position only when their indexes
agree, and a caller's sweep checked for bracketing."""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike

from arcmax.params import (
    THETA_MIN_RAD,
    LaunchProblem,
    check_angles,
    check_array_input,
    make_medium,
)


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
