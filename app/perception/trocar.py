"""The needle's trocar in the image, estimated as the least-squares intersection of needle lines.

Every projected needle axis passes through the projected trocar, so the lines seen while the
needle rotates horizontally pin it down. Nothing here reads 3D truth.
"""

from __future__ import annotations

import numpy as np

from app.perception.features import Line2D

MIN_SPREAD_SIN = np.sin(np.deg2rad(0.3))  # lines closer in angle than this cannot locate a point


class TrocarEstimator:
    """Accumulates the normal equations of all lines seen; O(1) memory and time per line."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._A = np.zeros((2, 2))
        self._b = np.zeros(2)
        self._first_dir: np.ndarray | None = None
        self._max_sin = 0.0
        self.n_lines = 0

    def add(self, line: Line2D) -> None:
        n = np.array([-line.direction[1], line.direction[0]])  # unit normal
        P = np.outer(n, n)
        self._A += P
        self._b += P @ line.point_px
        self.n_lines += 1
        if self._first_dir is None:
            self._first_dir = line.direction
        else:
            s = abs(float(self._first_dir[0] * line.direction[1] - self._first_dir[1] * line.direction[0]))
            self._max_sin = max(self._max_sin, s)

    @property
    def estimate_px(self) -> np.ndarray | None:
        """The point minimising the summed squared distance to all lines, once they spread."""
        if self._max_sin < MIN_SPREAD_SIN:
            return None
        return np.linalg.solve(self._A, self._b)
