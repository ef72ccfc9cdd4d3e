"""Automatic light correction for the paper's Fig. "diffcase" (the paper only proposes it).

While the needle holds, the light probe is rotated horizontally about its trocar in small steps,
which keeps its tip's depth (so it can never go below the target), until the light → needle-tip
ray crosses the needle line at a usable angle: the shadow is then cast beside the needle, and the
target's shadow, which moves with the light, is re-observed. The direction starts clockwise as
seen in the microscope (the paper's suggestion) and is chosen by what the image shows: a step
that brings the light closer in line with the needle is reversed. Everything is image-based.

The same turns serve a second goal (:meth:`LightCorrector.propose` with ``lengthen=True``): when a
controller stops for the surgeon because, near the needle, the tip's shadow cannot tell the tip's
height, the light is turned until it is ``lengthen_factor`` times as far from the needle tip in
the image. The tip–shadow gap is that distance times h/(H − h) (h the tip's height, H the light's),
so it grows in proportion, and the shadow comes out from under the needle where it can be read.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from app.control.overlap import DARK_TIP_SHARE, light_needle_sin, light_tip_distance_px
from app.perception.features import Features
from app.sim.state import LightCommand

CLOCKWISE = -1.0  # ΔH is counter-clockwise about +z (image y up); the paper turns the light clockwise


@dataclass(frozen=True)
class LightCorrectionConfig:
    step_deg: float = 1.0  # one horizontal light rotation per frame
    usable_sin: float = math.sin(math.radians(12.0))  # light ray vs needle line once separated
    max_total_deg: float = 150.0  # total rotation before giving up (the operator takes over)
    # How much farther from the needle tip (image) a lengthening turn takes the light: 1.5 brings
    # gaps read 20–30 px, inside the "may be under the needle" reach (2 σ_app, 30 px), to 30–45 px.
    # Tried from the stops of yolo seeds 1440696407 and 1923481260, 8 light moves each: the 12 that
    # took the light 1.03–2.1× as far all landed; of the 4 that brought it nearer, 3 stayed stuck.
    lengthen_factor: float = 1.5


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
        self._need_shadow = False  # the needle shadow was enabled: it must be seen again, beside the needle
        self._last: float | None = None  # the score before the last move
        self._lengthen_to_px: float | None = None  # the light-to-tip distance a lengthening aims at

    @property
    def lengthening(self) -> bool:
        """The correction under way lengthens the tip's shadow (rather than separating it)."""
        return self._lengthen_to_px is not None

    @property
    def lengthen_to_px(self) -> float | None:
        """The light-to-tip distance (image) a lengthening aims at; None when none is under way."""
        return self._lengthen_to_px

    def _score(self, f: Features) -> float:
        if self.lengthening:  # the target's shadow lit first, then the light's distance from the tip
            return 2.0 * (f.target_shadow_px is not None) + min(light_tip_distance_px(f) / self._lengthen_to_px, 1.0)
        return self._separation_score(f)

    def _separation_score(self, f: Features) -> float:
        """Target shadow lit first, then the needle shadow seen (when needed), then the retina lit
        where the tip's shadow must fall, then the separation.

        A separation past the usable one scores no more: there, only the shadow still unseen is
        wanted, and a turn goes on one way to bring it out. Scored on, the sine's maximum (light
        ray square to the needle) held the light there, turning 1° back and forth for 150° (yolo
        seed 1241873584, the shadow never seen). Without the light share, a turn that darkened the
        tip's spot went on for 150° (yolo seed 319577159: 0.15 → 0.05, the shadow never came out)."""
        s = light_needle_sin(f)
        seen = f.needle_shadow_tip_px is not None or not self._need_shadow
        share = f.needle_tip_light_share
        lit = 1.0 if share is None else min(share / DARK_TIP_SHARE, 1.0)
        return (2.0 * (f.target_shadow_px is not None) + 1.0 * seen + 0.5 * lit
                + (0.0 if s is None else min(s, self.config.usable_sin)))

    def satisfied(self, f: Features) -> bool:
        if self.lengthening:
            return self._score(f) >= 3.0
        return self._score(f) >= 3.5 + self.config.usable_sin

    def exhausted(self) -> bool:
        return self.total_deg >= self.config.max_total_deg

    def shadow_still_missing(self, f: Features) -> bool:
        """The needle shadow this correction had to bring back into view is still not seen."""
        return self._need_shadow and f.needle_shadow_tip_px is None

    def propose(self, f: Features, moved: bool = True, force: bool = False,
                lengthen: bool = False) -> LightCommand | None:
        """The next light step for this frame, or None when done (satisfied) or given up.

        ``moved`` is False when the last proposal was refused or clipped (a joint limit, the
        retina, the target depth): the direction is reversed then. ``force`` goes on past the
        usable angle (the controller still asks for the light). ``lengthen`` starts a lengthening
        of the tip's shadow (see the module) unless a correction is already under way.
        """
        if lengthen and not self.active and f.needle_tip_px is not None:
            # (at least 1 px: a light right over the tip must still be turned away from it)
            self._lengthen_to_px = self.config.lengthen_factor * max(light_tip_distance_px(f), 1.0)
        if self.satisfied(f) and not force:
            self.active, self._last, self._lengthen_to_px = False, None, None
            return None
        if self.exhausted():
            self.active, self._lengthen_to_px = False, None
            return None
        if not self.active:
            # A new request: a shadow already lit must come back into view, from a dark spot too.
            # Handed back once lit with no needle shadow seen, yolo seed 319577159 went on down
            # to the retina (a needle seen almost end-on, whose shadow YOLO missed from 2 mm).
            self._need_shadow = f.target_shadow_px is not None
        score = self._score(f)
        # Refused, or worse (a shadow went dark, or closer in line): the other way round is better.
        if self._last is not None and (not moved or score < self._last - 1e-6):
            self.sign = -self.sign
            self.flips += 1
        self.active = True
        self._last = score
        self.total_deg += self.config.step_deg
        return LightCommand(0.0, self.sign * self.config.step_deg, 0.0)
