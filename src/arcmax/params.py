"""Validation of the physical parameters, done once at the public entry points.

Every public function of arcmax calls :func:`make_medium` and :func:`check_angles` before any
numerics; the numerical core trusts its inputs.  Each error is a :class:`ValueError` that names
the argument, the value given and what is allowed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real

import numpy as np
from numpy.typing import ArrayLike, NDArray

from arcmax.models import FREE_MODEL, MODEL_EXPONENTS, MODEL_TABLE, MODELS, P_RANGE
from arcmax.params_numbers import _NOT_REAL, _real, check_array_input, shown_number

__all__ = [
    "BETA_MAX",
    "MODELS",
    "MODEL_EXPONENTS",
    "P_RANGE",
    "SCALE_RANGE",
    "THETA_MIN_RAD",
    "LaunchProblem",
    "check_angles",
    "check_array_input",
    "make_medium",
    "shown_number",
]

#: Largest dimensionless drag number ``beta = n v0^p / g`` for which the accuracy is promised
#: (tested against mpmath at 1e4, 1e5 and 1e6 for every model: tests/test_engine_strong_drag.py).
BETA_MAX = 1.0e6
#: Supported range of the length scale ``v0^2/g`` and the time scale ``v0/g`` (in the user's
#: units).  Outputs are these scales times dimensionless values between ~1e-200 (the apex of
#: the smallest angle, ``THETA_MIN_RAD^2/2``) and 2, so both ends stay normal doubles
#: (``1e-100 * 1e-200`` is above the smallest normal, 2.2e-308).  Outside it v0^2/g
#: under- or overflows (v0 = 1e-170 or 1e154 with g = 1), and the input is refused.
SCALE_RANGE = (1e-100, 1e100)
#: Smallest launch angle, radians (5.7e-99 degrees): below ~1e-154 the apex height
#: ``theta^2/2`` is no longer a normal double and the flight loses its accuracy.
THETA_MIN_RAD = 1e-100


@dataclass(frozen=True)
class LaunchProblem:
    """A validated launch problem: drag model, its parameters, speed and gravity.

    Attributes
    ----------
    model : str
        One of :data:`MODELS` (the models table, :mod:`arcmax.models`).
    n : float
        Drag strength in ``F/m = -n |v|^(p-1) v``; units 1/s for p = 1, 1/m for p = 2,
        m^(1-p) s^(p-2) in general.  Zero for vacuum.
    v0 : float
        Launch speed, m/s.
    g : float
        Gravitational acceleration, m/s^2.
    p : float
        Velocity exponent of the drag (0 for vacuum, where it is unused).
    """

    model: str
    n: float
    v0: float
    g: float
    p: float

    @property
    def beta(self) -> float:
        """The dimensionless drag number ``n v0^p / g`` (0 in vacuum)."""
        if not MODEL_TABLE[self.model].has_drag or self.n == 0.0:
            return 0.0
        return _drag_number(self.n, self.v0, self.g, self.p)

    @property
    def length_scale(self) -> float:
        """``v0^2 / g``, metres: lengths are this times a function of (beta, theta)."""
        if 1e-150 < self.v0 < 1e150:  # v0**2 a normal double
            return self.v0**2 / self.g
        return (self.v0 / self.g) * self.v0

    @property
    def time_scale(self) -> float:
        """``v0 / g``, seconds."""
        return self.v0 / self.g


def _drag_number(n: float, v0: float, g: float, p: float) -> float:
    """``n v0^p / g`` for positive finite inputs, without spurious over- or underflow.

    The direct product where every intermediate is a normal double (bit-identical to the
    plain formula); otherwise through logarithms (relative error ~1e-14), which may
    overflow to ``inf`` only where beta exceeds any allowed value anyway.
    """
    log10 = math.log10(n) + p * math.log10(v0) - math.log10(g)
    if abs(p * math.log10(v0)) < 300 and abs(math.log10(n) + p * math.log10(v0)) < 300:
        return n * v0**p / g
    return math.inf if log10 > 300 else math.exp(log10 * math.log(10.0))


def make_medium(
    model: str,
    *,
    n: float = 0.0,
    v0: float = 1.0,
    g: float = 1.0,
    p: float | None = None,
) -> LaunchProblem:
    """Check the parameters of a launch and return them as a :class:`LaunchProblem`.

    Parameters
    ----------
    model : str
        One of :data:`MODELS`.
    n : float, default 0
        Drag strength, ``n >= 0``.  Ignored (and reported as 0) for ``vacuum``.
    v0 : float, default 1
        Launch speed, ``v0 > 0``, m/s.
    g : float, default 1
        Gravity, ``g > 0``, m/s^2.
    p : float, optional
        Velocity exponent; required for ``power``, within :data:`P_RANGE` (0.25 to 4: below
        that, strong drag takes the descent beyond the method's panels).  For the named
        models it may be omitted or must equal the model's own exponent.

    Returns
    -------
    LaunchProblem

    Raises
    ------
    ValueError
        Naming the argument, its value and what is allowed.
    """
    if not isinstance(model, str) or model not in MODEL_TABLE:
        raise ValueError(f"model must be one of {', '.join(MODELS)}; got {model!r}")
    n_ = _real("n", n)
    v0_ = _real("v0", v0)
    g_ = _real("g", g)
    if n_ < 0:
        raise ValueError(f"n must be >= 0, got {n!r}")
    if v0_ <= 0:
        raise ValueError(f"v0 must be > 0, got {v0!r}")
    if g_ <= 0:
        raise ValueError(f"g must be > 0, got {g!r}")
    p_ = _exponent(model, p)
    if not MODEL_TABLE[model].has_drag:
        n_ = 0.0
    _check_scales(v0_, g_, v0, g)
    medium = LaunchProblem(model=model, n=n_, v0=v0_, g=g_, p=p_)
    if medium.beta > BETA_MAX * (1 + 1e-9):  # slack for n computed from a target beta
        shown = shown_number(medium.beta, 6)  # 1000001 must not read "1e+06"
        raise ValueError(
            f"the drag number beta = n*v0**p/g = {shown} (n={n!r}, v0={v0!r}, "
            f"g={g!r}, p={p_:g}) exceeds {BETA_MAX:g}, the largest for which the accuracy "
            "is promised"
        )
    return medium


def _exponent(model: str, p: object) -> float:
    """The exponent of a launch: ``p`` checked for ``power``, the model's own otherwise."""
    entry = MODEL_TABLE[model]
    fixed = entry.exponent
    if fixed is None:
        if p is None:
            raise ValueError(
                f"p is required for model {model!r}: give an exponent "
                f"{P_RANGE[0]:g} <= p <= {P_RANGE[1]:g}"
            )
        p_ = _real("p", p)
        if p_ <= 0:
            raise ValueError(f"p must be > 0 for model {model!r}, got {p!r}")
        if not P_RANGE[0] <= p_ <= P_RANGE[1]:
            raise ValueError(
                f"p must lie in [{P_RANGE[0]:g}, {P_RANGE[1]:g}] for model {model!r}, the range "
                f"over which the accuracy is promised and tested; got {p!r}"
            )
        return p_
    if p is not None and not (not entry.has_drag or _real("p", p) == fixed):
        raise ValueError(
            f"p={p!r} contradicts model {model!r}, whose exponent is {fixed:g}; "
            f"omit p or use model {FREE_MODEL!r}"
        )
    return fixed


def _check_scales(v0_: float, g_: float, v0: object, g: object) -> None:
    """Refuse ``v0**2/g`` or ``v0/g`` outside :data:`SCALE_RANGE` (``v0``, ``g`` as given)."""
    lo, hi = SCALE_RANGE
    for what, log10 in (
        ("v0**2/g", 2.0 * math.log10(v0_) - math.log10(g_)),
        ("v0/g", math.log10(v0_) - math.log10(g_)),
    ):
        if not math.log10(lo) <= log10 <= math.log10(hi):
            raise ValueError(
                f"the scale {what} = 10**{log10:.4g} (v0={v0!r}, g={g!r}) lies outside "
                f"[{lo:g}, {hi:g}], the supported range: lengths are v0**2/g and times v0/g "
                "times dimensionless values down to ~1e-200, which must stay representable; "
                "choose other units"
            )


def check_angles(
    theta_rad: ArrayLike, name: str = "theta_rad", unit: str = "rad"
) -> NDArray[np.float64]:
    """Return launch angles as a 1-D float array, checking ``THETA_MIN_RAD <= theta <= pi/2``.

    With ``unit="deg"`` the same checks apply to angles in degrees (``90`` for ``pi/2``,
    ``degrees(THETA_MIN_RAD)`` at the bottom), and the degrees are returned.

    Parameters
    ----------
    theta_rad : array_like
        Launch angles, radians: a real scalar or a non-empty 1-D sequence or array of finite
        reals (Python or numpy integers, float32 and wider floats).  Bools, strings,
        complex numbers, ``timedelta64``, ``datetime64``, ``float16`` and masked arrays with
        masked values are refused (:func:`check_array_input`), not converted.
    name : str
        The argument's name, for the error message.

    Returns
    -------
    numpy.ndarray
        The angles as float64.  Values up to 4 ulps of the input's own precision above
        ``pi/2`` are accepted as the vertical throw and set to ``pi/2``: ``numpy.deg2rad(90)``
        in float64, and ``numpy.float32(numpy.pi / 2)`` (2.8e-8 above ``pi/2``, within 4
        float32 ulps, 4.8e-7).  The smallest angle is :data:`THETA_MIN_RAD` (1e-100 rad).

    Raises
    ------
    ValueError
        Naming the argument and the first offending value.
    """
    given = _real_array(theta_rad, name)
    kind = given.dtype.kind
    ulp = np.finfo(given.dtype).eps if kind == "f" else np.finfo(float).eps
    right, smallest = (
        (90.0, math.degrees(THETA_MIN_RAD)) if unit == "deg" else (np.pi / 2, THETA_MIN_RAD)
    )
    try:
        arr = np.asarray(given, dtype=np.float64)
    except (TypeError, ValueError):  # pragma: no cover - the dtype checks come first
        raise ValueError(f"{name} must be real numbers, got {theta_rad!r}") from None
    arr = np.atleast_1d(arr)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a scalar or 1-D, got shape {arr.shape}")
    if arr.size == 0:
        raise ValueError(f"{name} must hold at least one angle, got an empty array")
    top = right * (1 + 4 * max(ulp, np.finfo(float).eps))
    bad = ~np.isfinite(arr) | (arr <= 0) | (arr > top)
    if bad.any():
        first = float(arr[bad][0])
        allowed = (
            "(0, 90] degrees" if unit == "deg" else "(0, pi/2] radians (0 < theta <= 90 degrees)"
        )
        raise ValueError(f"{name} must lie in {allowed}; got {first!r}")
    tiny = arr < smallest
    if tiny.any():
        raise ValueError(
            f"{name} must be at least {THETA_MIN_RAD:g} radians "
            f"({math.degrees(THETA_MIN_RAD):.3g} degrees), below which the apex height "
            f"theta**2/2 is not representable; got {float(arr[tiny][0])!r}"
        )
    return np.minimum(arr, right)


def _real_array(theta_rad: ArrayLike, name: str) -> np.ndarray:
    """``theta_rad`` as an array of real numbers, unconverted; refuses any other type."""
    raw = theta_rad
    check_array_input(name, raw)
    if isinstance(raw, list | tuple):
        for item in raw:
            if isinstance(item, _NOT_REAL):
                raise ValueError(f"{name} must be real numbers, got {item!r} in {raw!r}")
    elif isinstance(raw, _NOT_REAL):
        raise ValueError(f"{name} must be real numbers, got {raw!r}")
    try:
        given = np.asarray(raw)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be real numbers, got {theta_rad!r}") from None
    kind = given.dtype.kind
    if kind == "O":
        flat = given.ravel().tolist()
        if not all(isinstance(x, Real) and not isinstance(x, _NOT_REAL) for x in flat):
            raise ValueError(f"{name} must be real numbers, got {theta_rad!r}")
    elif kind not in "iuf":
        what = {"b": "bools", "c": "complex numbers", "m": "timedelta64", "M": "datetime64"}
        got = what.get(kind, f"dtype {given.dtype}")
        raise ValueError(f"{name} must be real numbers (radians), got {got}: {theta_rad!r}")
    return given
