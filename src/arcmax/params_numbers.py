"""Numbers given to the public functions, checked before they are converted: real (not bool,
string, complex or time), finite, without masks or a float type too short to hold them; and
a refused value shown as it was given (:func:`shown_number`)."""

from __future__ import annotations

import math
from numbers import Real

import numpy as np

#: Types that numpy or float() would turn into a number, but that are not real numbers.
_NOT_REAL = (
    bool,
    np.bool_,
    str,
    bytes,
    complex,
    np.complexfloating,
    np.timedelta64,
    np.datetime64,
)


#: Fewest bytes of a floating-point input: float16 keeps 3 significant digits (45.1 reads
#: 45.09375), too few for any parameter or angle; float32 (7 digits) and wider are taken.
MIN_FLOAT_BYTES = 4


def check_array_input(name: str, value: object) -> None:
    """Refuse inputs whose values would be silently changed: masks and short floats.

    A numpy masked array with masked entries is refused (its masked values would be
    computed as if unmasked; a masked array with nothing masked is taken as its data), and so
    is a floating dtype narrower than float32 (``numpy.float16`` scalars and arrays, and
    sequences of them), whose rounding the caller cannot see once converted to float64.

    Raises
    ------
    ValueError
        Naming the argument, what is wrong and what to pass instead.
    """
    if isinstance(value, np.ma.MaskedArray) and np.ma.is_masked(value):
        raise ValueError(
            f"{name} is a masked array with {int(np.ma.count_masked(value))} masked "
            f"value(s); masks are not honoured, so pass {name}.compressed() (the unmasked "
            "values only) or an array without a mask"
        )
    if value is np.ma.masked:
        raise ValueError(f"{name} is numpy.ma.masked: give a number")
    dtype = getattr(value, "dtype", None)
    if dtype is None and isinstance(value, list | tuple):
        short = (x for x in value if isinstance(x, np.floating) and x.itemsize < MIN_FLOAT_BYTES)
        dtype = getattr(next(short, None), "dtype", None)
    if isinstance(dtype, np.dtype) and dtype.kind == "f" and dtype.itemsize < MIN_FLOAT_BYTES:
        raise ValueError(
            f"{name} has dtype {dtype}, which keeps 3 significant digits (45.1 is stored as "
            "45.09375); give float32 or float64"
        )


def shown_number(value: float, digits: int = 12) -> str:
    """``value`` in ``digits`` significant digits where they give it back, else in full.

    For messages that show a refused value: it must read as what was refused, so
    ``1000001`` does not read ``1e+06`` (the limit it exceeds) and ``90.0000000000001`` does
    not read ``90``, while ``0`` and ``1e+07`` keep their short form.  Tries ``digits``, then
    12, then the shortest repr (which always gives the float back).
    """
    value = float(value)
    for d in dict.fromkeys((digits, 12)):
        text = f"{value:.{d}g}"
        if float(text) == value:
            return text
    return repr(value)


def _real(name: str, value: object) -> float:
    """Return ``value`` as a finite float, or raise a ValueError naming ``name``.

    Accepted: real numbers (``int``, ``float``, ``fractions.Fraction``, numpy integer and
    floating scalars).  Refused: ``bool``, strings, complex, ``timedelta64`` (a numpy
    integer subclass) and ``datetime64``.  ``-0.0`` is returned as ``0.0``.
    """
    check_array_input(name, value)
    if isinstance(value, _NOT_REAL) or not isinstance(value, Real | np.floating | np.integer):
        raise ValueError(
            f"{name} must be a finite real number (not bool, string, complex or time), "
            f"got {value!r}"
        )
    try:
        x = float(value)
    except OverflowError:  # an integer beyond the float range, such as 10**400
        raise ValueError(f"{name} must be a finite real number, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return x + 0.0  # -0.0 -> 0.0
