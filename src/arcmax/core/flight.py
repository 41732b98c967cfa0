"""The shared result type of the numerical methods."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Flight:
    """Dimensionless flight quantities, one entry per launch angle (``v0 = g = 1``).

    Attributes
    ----------
    arc_length : numpy.ndarray
        Path length from launch to the return to launch height, in ``v0^2/g``.
    flight_time : numpy.ndarray
        In ``v0/g``.
    range : numpy.ndarray
        Horizontal distance at landing, in ``v0^2/g``.
    max_height : numpy.ndarray
        Apex height, in ``v0^2/g``.
    impact_speed : numpy.ndarray
        In ``v0``.
    impact_angle : numpy.ndarray
        Angle of the velocity below the horizontal at landing, radians.
    """

    arc_length: np.ndarray
    flight_time: np.ndarray
    range: np.ndarray
    max_height: np.ndarray
    impact_speed: np.ndarray
    impact_angle: np.ndarray

    @classmethod
    def empty(cls, size: int) -> Flight:
        """A Flight of ``size`` NaNs, to be filled in by parts."""
        return cls(*(np.full(size, np.nan) for _ in range(6)))

    def put(self, where: np.ndarray, part: Flight) -> None:
        """Copy ``part`` into the entries selected by ``where`` (a boolean mask or indices)."""
        for name in self.__dataclass_fields__:
            getattr(self, name)[where] = getattr(part, name)
