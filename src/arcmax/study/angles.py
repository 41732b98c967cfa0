"""The swept angle grid of a study: ``start + k step``, closed on ``stop``, and its digest."""

from __future__ import annotations

import hashlib
import math
from collections.abc import Iterable

from arcmax.study.canonical import CANONICAL_DIGITS, canonical_float, canonical_number
from arcmax.study.errors import ConfigError

#: Relative tolerance of the closure test: ``start + K step`` must land on ``stop`` within
#: this fraction of ``max(1, stop)`` degrees (and within a thousandth of the step), well above
#: the float rounding of ``K`` additions (~1e-16 relative each).
_ANGLE_CLOSURE_RTOL = 1e-9


#: Most angles one sweep may hold: far beyond any study's need, and it keeps a typo in the
#: step (1e-9) from building a grid of 10^11 angles before any job starts.
MAX_ANGLES = 100_000


def _round_up(value: float, digits: int = 3) -> float:
    """``value`` rounded up (away from zero) to ``digits`` significant digits."""
    if value <= 0.0 or not math.isfinite(value):
        return value
    scale = 10.0 ** (math.floor(math.log10(value)) - digits + 1)
    out = math.ceil(value / scale - 1e-9) * scale
    out = float(f"{out:.{digits}g}")
    return out if out >= value else float(f"{out + scale:.{digits}g}")


def check_smallest_angle(key: str, degrees: float) -> None:
    """Refuse an angle below the engine's smallest, ``arcmax.params.THETA_MIN_RAD``."""
    from arcmax.params import THETA_MIN_RAD

    smallest = math.degrees(THETA_MIN_RAD)
    if degrees < smallest:
        raise ConfigError(
            f"{key} = {degrees!r}: must be at least {smallest:.3g} degrees ({THETA_MIN_RAD:g} "
            "rad), below which the apex height theta**2/2 is not representable"
        )


def angle_grid_deg(start: float, stop: float, step: float) -> tuple[float, ...]:
    """The swept angles in degrees: ``start + k step`` for ``k = 0..K``, stop included.

    ``K = round((stop - start) / step)`` and the grid must close on ``stop`` to a relative
    ``1e-9`` (and to a thousandth of the step); each angle is canonicalised so that
    ``1.8 + 65 * 0.9`` is exactly ``60.3``.

    Raises
    ------
    ConfigError
        If the range is not inside (0, 90], if ``start > stop``, if ``step <= 0``, if ``stop``
        is not ``start`` plus a whole number of steps (the message offers the nearest stops
        inside (0, 90]), if there would be more than :data:`MAX_ANGLES` angles (the message
        offers a step that fits), or if two angles would be spelt the same at
        :data:`CANONICAL_DIGITS` significant digits (a step below the canonical resolution).
    """
    for key, value in (("start", start), ("stop", stop)):
        if not 0.0 < value <= 90.0:
            raise ConfigError(
                f"angles.{key} = {value!r}: must lie in (0, 90] degrees (0 < start <= stop <= 90)"
            )
        check_smallest_angle(f"angles.{key}", value)
    if step <= 0.0:
        raise ConfigError(f"angles.step = {step!r}: must be > 0 degrees")
    if start > stop:
        raise ConfigError(
            f"angles.start = {start!r} with angles.stop = {stop!r}: start must be <= stop"
        )
    ratio = (stop - start) / step
    if ratio + 1 > MAX_ANGLES:
        many = f"{round(ratio) + 1}" if ratio < 1e15 else f"about {ratio:.3g}"
        # The smallest step that keeps the grid within the cap, rounded *up* so that the hint
        # is itself allowed (and never the step just refused).
        hint = _round_up((stop - start) / (MAX_ANGLES - 1))
        raise ConfigError(
            f"angles.step = {step!r}: gives {many} angles from {start!r} to {stop!r}; "
            f"at most {MAX_ANGLES} are allowed (use a step >= {hint:g})"
        )
    count = round(ratio)
    # Close on stop to a relative 1e-9, and to a thousandth of a step when the step is finer
    # (else a step of 1e-11 would "close" anywhere within 1e-9), plus float rounding.
    tolerance = min(_ANGLE_CLOSURE_RTOL * max(1.0, stop), 1e-3 * step) + 8 * math.ulp(stop)
    if abs(start + count * step - stop) > tolerance:
        below = start + math.floor((stop - start) / step) * step
        options = [canonical_number(v) for v in (below, below + step) if 0.0 < v <= 90.0]
        nearest = " and ".join(options)
        raise ConfigError(
            f"angles.stop = {stop!r}: must be angles.start ({start!r}) plus a whole number of "
            f"angles.step ({step!r}); the nearest allowed "
            f"{'stops are' if len(options) > 1 else 'stop is'} {nearest}"
        )
    angles = [canonical_float(start + k * step) for k in range(count)] + [canonical_float(stop)]
    for k in range(1, len(angles)):
        if angles[k] <= angles[k - 1]:
            resolution = 10.0 ** (math.floor(math.log10(stop)) - CANONICAL_DIGITS + 1)
            raise ConfigError(
                f"angles.step = {step!r}: angles {k - 1} and {k} are both "
                f"{canonical_number(angles[k - 1])} at {CANONICAL_DIGITS} significant digits, "
                f"the precision of the canonical spelling; use a step >= {resolution:g}"
            )
    return tuple(angles)


def angles_digest(angles_deg: Iterable[float]) -> str:
    """SHA-256 of the angles' canonical spellings, one a line, in order."""
    return hashlib.sha256("\n".join(canonical_number(a) for a in angles_deg).encode()).hexdigest()
