"""The numerical core: pure functions of dimensionless arrays, no I/O and no pandas.

Every method works in units where ``v0 = g = 1``: lengths in ``v0^2/g``, times in ``v0/g``,
speeds in ``v0``.  The drag ``F/m = -n |v|^(p-1) v`` then enters only through the drag number
``beta = n v0^p / g``.  Each method returns a :class:`Flight` of arrays.  The maximising
angle is :mod:`~arcmax.core.optimize`, with the objectives and their slope
(:mod:`~arcmax.core.objectives`), the brackets of its root (:mod:`~arcmax.core.bracket`) and
the search near the vertical (:mod:`~arcmax.core.near_vertical`).
"""

from arcmax.core.flight import Flight

__all__ = ["Flight"]
