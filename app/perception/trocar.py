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
        # Normal equations A x = b with A = Σ n nᵀ (symmetric: a, c on the diagonal, o off it),
        # kept as Python floats: this runs once per control step.
        self._a = self._o = self._c = self._b0 = self._b1 = 0.0
        self._first_dir: np.ndarray | None = None
        self._max_sin = 0.0
        self.n_lines = 0

    def add(self, line: Line2D) -> None:
        nx, ny = -float(line.direction[1]), float(line.direction[0])  # unit normal
        px, py = float(line.point_px[0]), float(line.point_px[1])
        d = nx * px + ny * py
        self._a += nx * nx
        self._o += nx * ny
        self._c += ny * ny
        self._b0 += nx * d
        self._b1 += ny * d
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
        a, o, c = self._a, self._o, self._c
        det = a * c - o * o
        return np.array([(c * self._b0 - o * self._b1) / det, (a * self._b1 - o * self._b0) / det])
