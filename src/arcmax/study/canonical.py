"""Canonical numbers: the one spelling of a parameter value in paths and tables.

Parameter values become path components (``model=linear/n=1.0/v0=1.0/p=1.0``), so they are
canonicalised once, here: the value a sweep computes with is the float its path spells.
"""

from __future__ import annotations

#: Significant digits kept by :func:`canonical_number`: enough for any value typed into a
#: config, few enough to drop the binary noise of ``0.1 + 0.2``.
CANONICAL_DIGITS = 12


#: A canonical number as :func:`canonical_number` spells it: ``1.0``, ``0.01``, ``1e-05``.
NUMBER_PATTERN = r"[0-9]+\.[0-9]+(e[-+][0-9]+)?|[0-9](\.[0-9]+)?e[-+][0-9]+"


def canonical_number(value: float) -> str:
    """Spell a parameter value the one way it appears in paths and tables.

    The shortest repr of the float rounded to :data:`CANONICAL_DIGITS` significant digits:
    ``1`` and ``1.0`` give ``"1.0"``, ``0.1 + 0.2`` gives ``"0.3"``, ``1e-5`` gives ``"1e-05"``.

    Parameters
    ----------
    value : float
        A finite, non-negative number.

    Returns
    -------
    str
        Matches :data:`NUMBER_PATTERN`.
    """
    rounded = float(f"{float(value):.{CANONICAL_DIGITS}g}")
    return repr(rounded + 0.0)  # + 0.0 turns -0.0 into 0.0


def canonical_float(value: float) -> float:
    """The float that :func:`canonical_number` spells.

    Computed without the round trip through :func:`repr` (``float(repr(x)) == x`` for every
    float), which halves its cost at 10^5 grid points.
    """
    return float(f"{float(value):.{CANONICAL_DIGITS}g}") + 0.0  # + 0.0 turns -0.0 into 0.0
