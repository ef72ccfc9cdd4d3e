"""Automatic light correction for the paper's Fig. "diffcase" (the paper only proposes it).

While the needle holds, the light probe is rotated horizontally about its trocar in small steps,
which keeps its tip's depth (so it can never go below the target), until the light → needle-tip
ray crosses the needle line at a usable angle: the shadow is then cast beside the needle, and the
target's shadow, which moves with the light, is re-observed. The direction starts clockwise as
seen in the microscope (the paper's suggestion) and is chosen by what the image shows: a step
that brings the light closer in line with the needle is reversed. Everything is image-based.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from app.control.overlap import light_needle_sin
from app.perception.features import Features
from app.sim.state import LightCommand

CLOCKWISE = -1.0  # ΔH is counter-clockwise about +z (image y up); the paper turns the light clockwise


@dataclass(frozen=True)
class LightCorrectionConfig:
    step_deg: float = 1.0  # one horizontal light rotation per frame
    usable_sin: float = math.sin(math.radians(12.0))  # light ray vs needle line once separated
    max_total_deg: float = 150.0  # total rotation before giving up (the operator takes over)


class LightCorrector:
    """One correction at a time: :meth:`propose` a light move per frame until :meth:`satisfied`."""

    def __init__(self, config: LightCorrectionConfig | None = None) -> None:
        self.config = config or LightCorrectionConfig()
        self.reset()

    def reset(self) -> None:
        self.sign = CLOCKWISE
        self.total_deg = 0.0  # over the whole episode: the bound on how far the light may wander
        self.flips = 0
        self.active = False
        self.moved = True  # whether the last proposal was carried out in full
        self._last: tuple[float, bool] | None = None  # (separation, target shadow lit) before the last move

    @staticmethod
    def _score(f: Features) -> tuple[float, bool]:
        s = light_needle_sin(f)
        return (0.0 if s is None else s), f.target_shadow_px is not None

    def satisfied(self, f: Features) -> bool:
        sep, lit = self._score(f)
        return lit and sep >= self.config.usable_sin

    def exhausted(self) -> bool:
        return self.total_deg >= self.config.max_total_deg

    def propose(self, f: Features, moved: bool = True, force: bool = False) -> LightCommand | None:
        """The next light step for this frame, or None when done (satisfied) or given up.

        ``moved`` is False when the last proposal was refused or clipped (a joint limit, the
        retina, the target depth): the direction is reversed then. ``force`` goes on past the
        usable angle (the controller still asks for the light).
        """
        if self.satisfied(f) and not force:
            self.active, self._last = False, None
            return None
        if self.exhausted():
            self.active = False
            return None
        sep, lit = self._score(f)
        if self._last is not None:
            last_sep, last_lit = self._last
            # Worse separation, or the target's shadow went dark: the other way round is better.
            if not moved or (last_lit and not lit) or (lit == last_lit and sep < last_sep - 1e-6):
                self.sign = -self.sign
                self.flips += 1
        self.active = True
        self._last = (sep, lit)
        self.total_deg += self.config.step_deg
        return LightCommand(0.0, self.sign * self.config.step_deg, 0.0)
