"""The needle's trocar in the image, estimated as the least-squares intersection of needle lines.

Every projected needle axis passes through the projected trocar, so the lines seen while the
needle rotates horizontally pin it down. Nothing here reads 3D truth.

A mask can give a line that misses the trocar by far more than its noise: a needle blob merged
with the light probe's glow next to its tip (yolo seed 87989972: 3 px off where the lines before
scattered by 0.15 px). One such line moved the estimate 230 px along the needle, into the blob
itself, and the tip and the heading read from it were lost for the rest of the episode. So once
the estimate is well conditioned, a line that misses it by more than its scatter allows is left
out; a long run of such lines means the estimate is what is wrong, and it starts again.
"""

from __future__ import annotations

import math

import numpy as np

from app.perception.features import Line2D

MIN_SPREAD_SIN = np.sin(np.deg2rad(0.3))  # lines closer in angle than this cannot locate a point
GATE_MIN_LINES = 5  # lines before any is judged against the others
GATE_MAX_SD_PX = 25.0  # the estimate's standard deviation (px, worst direction) below which lines are judged
GATE_SIGMAS = 6.0  # a line this many residual standard deviations off the estimate is left out ...
GATE_FLOOR_PX = 1.5  # ... and never one nearer than this (exact lines have no scatter)
MAX_REJECTED_RUN = 60  # lines left out in a row before the estimate is started again from the next


class TrocarEstimator:
    """Accumulates the normal equations of all lines kept; O(1) memory and time per line."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._restart()
        self.rejected = 0  # lines left out, over the episode

    def _restart(self) -> None:
        # Normal equations A x = b with A = Σ n nᵀ (symmetric: a, c on the diagonal, o off it),
        # and Σ d² for the residuals, kept as Python floats: this runs once per control step.
        self._a = self._o = self._c = self._b0 = self._b1 = self._dd = 0.0
        self._first_dir: np.ndarray | None = None
        self._max_sin = 0.0
        self.n_lines = 0
        self._rejected_run = 0

    def _solve(self) -> tuple[float, float] | None:
        a, o, c = self._a, self._o, self._c
        det = a * c - o * o
        if self._max_sin < MIN_SPREAD_SIN or det <= 0.0:
            return None
        return (c * self._b0 - o * self._b1) / det, (a * self._b1 - o * self._b0) / det

    def _sigma_and_sd(self, x: tuple[float, float]) -> tuple[float, float]:
        """The lines' residual standard deviation and the estimate's, worst direction (px)."""
        a, o, c = self._a, self._o, self._c
        rss = (a * x[0] ** 2 + 2 * o * x[0] * x[1] + c * x[1] ** 2
               - 2 * (self._b0 * x[0] + self._b1 * x[1]) + self._dd)
        sigma = math.sqrt(max(rss, 0.0) / max(self.n_lines - 2, 1))
        lam_min = 0.5 * (a + c) - math.hypot(0.5 * (a - c), o)  # A's smaller eigenvalue
        return sigma, sigma / math.sqrt(max(lam_min, 1e-12))

    def _misses(self, nx: float, ny: float, d: float) -> bool:
        """Whether a line (unit normal, offset) misses a well-conditioned estimate by far."""
        x = self._solve() if self.n_lines >= GATE_MIN_LINES else None
        if x is None:
            return False
        sigma, sd = self._sigma_and_sd(x)
        return sd <= GATE_MAX_SD_PX and abs(nx * x[0] + ny * x[1] - d) > max(GATE_SIGMAS * sigma, GATE_FLOOR_PX)

    def add(self, line: Line2D) -> None:
        nx, ny = -float(line.direction[1]), float(line.direction[0])  # unit normal
        px, py = float(line.point_px[0]), float(line.point_px[1])
        d = nx * px + ny * py
        if self._misses(nx, ny, d):
            self.rejected += 1
            self._rejected_run += 1
            if self._rejected_run >= MAX_REJECTED_RUN:
                self._restart()
            return
        self._rejected_run = 0
        self._a += nx * nx
        self._o += nx * ny
        self._c += ny * ny
        self._b0 += nx * d
        self._b1 += ny * d
        self._dd += d * d
        self.n_lines += 1
        if self._first_dir is None:
            self._first_dir = line.direction
        else:
            s = abs(float(self._first_dir[0] * line.direction[1] - self._first_dir[1] * line.direction[0]))
            self._max_sin = max(self._max_sin, s)

    @property
    def estimate_px(self) -> np.ndarray | None:
        """The point minimising the summed squared distance to the lines kept, once they spread."""
        x = self._solve()
        return None if x is None else np.array(x)
