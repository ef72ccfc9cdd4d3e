"""The tip–shadow gap as the image shows it, and how noisy the image is, measured online.

The needle tip P, its shadow S and the light tip L are collinear in 3D, and collinear points stay
collinear under the camera's projection. So in a clean image S lies on the ray L→P, and its
distance *across* the ray is pure measurement noise. Tip jitter hits both directions alike, so the across-ray residual, squared and
averaged over frames, estimates the noise of the gap itself without knowing how the needle moved.
A clean (oracle) image gives a zero residual, hence zero noise, and every noise-aware margin that
uses it collapses to the noise-free rule.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from app.perception.features import Features

NOISE_EMA = 0.08  # weight of one frame in the running noise estimate (~12 frames)
RESIDUAL_CAP_PX = 12.0  # the watchdog rejects shadows farther off the ray: one bad frame stays bounded


@dataclass(frozen=True)
class GapReading:
    gap_px: float  # tip to shadow tip, as the paper's σ_app rule measures it
    across_px: float  # distance of the shadow tip off the light→tip ray (noise in a real image)
    light_run_px: float  # the light tip to the needle tip


def read_gap(f: Features) -> GapReading | None:
    """The gap, and its residual across the light→tip ray (None without tip or shadow)."""
    if f.needle_tip_px is None or f.needle_shadow_tip_px is None:
        return None
    lx, ly = float(f.light_tip_px[0]), float(f.light_tip_px[1])
    px, py = float(f.needle_tip_px[0]), float(f.needle_tip_px[1])
    sx, sy = float(f.needle_shadow_tip_px[0]), float(f.needle_shadow_tip_px[1])
    ux, uy = px - lx, py - ly
    n = math.hypot(ux, uy)
    if not math.isfinite(n) or n < 1e-6:  # light over the tip: no ray direction, only the distance
        return GapReading(math.hypot(sx - px, sy - py), 0.0, n)
    dx, dy = sx - px, sy - py
    return GapReading(math.hypot(dx, dy), abs(dx * uy - dy * ux) / n, n)


class GapNoise:
    """Running estimate of the gap's per-frame noise (px, one standard deviation)."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._var = 0.0
        self.frames = 0

    def update(self, r: GapReading) -> float:
        across = min(r.across_px, RESIDUAL_CAP_PX)
        # No warm start: the approach begins far from the retina, where the noise does not matter
        # yet, and one odd first frame must not freeze the needle.
        self._var = (1.0 - NOISE_EMA) * self._var + NOISE_EMA * across * across
        self.frames += 1
        return self.sigma_px

    @property
    def sigma_px(self) -> float:
        return math.sqrt(self._var)

    @property
    def settled_sigma_px(self) -> float:
        """The estimate without the running mean's start-up bias (it starts from zero)."""
        weight = 1.0 - (1.0 - NOISE_EMA) ** self.frames
        return math.sqrt(self._var / weight) if weight > 0.0 else math.inf
