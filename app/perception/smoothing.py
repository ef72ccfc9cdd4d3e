"""Smoothing over frames against the "sporadic shifting of the needle tip" of unstable masks.

An adaptive filter: a small change from the prediction is mostly jitter and is damped; a change
larger than ``jitter_px`` is real motion and is followed at once (no lag). The prediction carries
the last velocity, so steady motion is not damped either. A single far jump is held back for one
frame unless the next one confirms it (an outlier mask), and a track that loses its detection for
more than ``max_missing`` frames is forgotten.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class PointSmoother:
    jitter_px: float = 2.0  # below this a change is treated as noise
    min_alpha: float = 0.3  # weight of a new measurement that is pure jitter
    outlier_px: float = 60.0  # a jump this far is believed only when the next frame confirms it
    max_missing: int = 2
    _x: np.ndarray | None = field(default=None, repr=False)
    _v: np.ndarray = field(default_factory=lambda: np.zeros(2), repr=False)
    _pending: np.ndarray | None = field(default=None, repr=False)
    _missing: int = 0

    def reset(self) -> None:
        self._x, self._v, self._pending, self._missing = None, np.zeros(2), None, 0

    @property
    def tracking(self) -> bool:
        """Whether a track is kept (possibly across a few missed frames)."""
        return self._x is not None

    def update(self, z_px: np.ndarray | None) -> np.ndarray | None:
        """Feed one measurement (None = not detected); returns the filtered point (or None)."""
        if z_px is None:
            self._missing += 1
            if self._missing > self.max_missing:
                self.reset()
            return None
        z = np.asarray(z_px, dtype=float)
        if self._x is None or self._missing > 0:
            self._x, self._v, self._missing, self._pending = z.copy(), np.zeros(2), 0, None
            return z.copy()
        pred = self._x + self._v
        err = float(np.linalg.norm(z - pred))
        if err > self.outlier_px:
            confirmed = self._pending is not None and np.linalg.norm(z - self._pending) < self.outlier_px / 2
            self._pending = None if confirmed else z
            if not confirmed:
                return self._x.copy()
            self._x, self._v = z.copy(), np.zeros(2)
            return z.copy()
        self._pending = None
        alpha = float(np.clip(err / (2.0 * self.jitter_px), self.min_alpha, 1.0))
        x_new = pred + alpha * (z - pred)
        self._v = 0.8 * self._v + 0.2 * (x_new - self._x)  # slow to learn: noise must not drive it
        self._x = x_new
        return x_new.copy()


@dataclass
class DirectionSmoother:
    """The same for a unit direction, in angle: small wobbles damped, real rotations followed."""

    jitter_deg: float = 0.5
    min_alpha: float = 0.35
    _angle: float | None = None

    def reset(self) -> None:
        self._angle = None

    def update(self, direction: np.ndarray | None) -> np.ndarray | None:
        if direction is None:
            self._angle = None
            return None
        a = float(np.arctan2(direction[1], direction[0]))
        if self._angle is None:
            self._angle = a
        else:
            d = (a - self._angle + np.pi) % (2 * np.pi) - np.pi
            alpha = float(np.clip(abs(np.degrees(d)) / self.jitter_deg, self.min_alpha, 1.0))
            self._angle += alpha * d
        return np.array([np.cos(self._angle), np.sin(self._angle)])
