"""A supervisor around any controller: perception lost → hold still, then retract after a bounded time.

"Lost" means no needle in the frame, or a needle-shadow tip that cannot be the needle's shadow:
the shadow of the tip lies on the image ray light tip → needle tip, beyond the tip (collinear
points stay collinear under the camera's projection), and it cannot jump far between frames
while the needle barely moves. A frame like that is not passed to the controller at all, so a
spurious blob or a dropped segmentation never drives the needle; after ``hold_frames`` such
frames in a row the needle is withdrawn along its axis (always away from the target, no image
needed) and the episode stops for the surgeon.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.control.base import STOP, Controller, Decision, Filter
from app.control.config import ControllerConfig
from app.control.gap import read_gap
from app.perception.features import Features
from app.sim.state import NeedleCommand

LOST = "perception_lost"
AWAIT = "awaiting_frame"
JUMPED = "the needle shadow jumped"


@dataclass(frozen=True)
class WatchdogConfig:
    hold_frames: int = 12  # lost frames held before retracting
    retract_steps: int = 6  # axial Δ_R steps back, then stop
    shadow_line_tol_px: float = 12.0  # shadow tip off the light→tip ray by more than this: implausible
    shadow_jump_px: float = 40.0  # shadow-tip jump allowed beyond twice the needle tip's own motion
    # A shadow that jumped and then stays put (within settle_px) for settle_frames frames while
    # the needle holds is the shadow now: a reading that had been wrong and came right looks like
    # a jump too (yolo seed 376383645: the tip read at a rim-cut end, then at its true end).
    settle_frames: int = 3
    settle_px: float = 6.0
    # Frames between capture and decision (measured from frame timestamps): after each motion the
    # needle waits that many frames, so the next decision sees the result of the last motion.
    latency_frames: int = 0


def shadow_implausible(f: Features, cfg: WatchdogConfig, last: tuple[np.ndarray, ...] | None) -> str | None:
    """Why this frame's needle shadow cannot be the needle's shadow (None when it can)."""
    if f.needle_shadow_tip_px is None or f.needle_tip_px is None:
        return None
    lp, n, ns = (np.asarray(p, dtype=float) for p in (f.light_tip_px, f.needle_tip_px, f.needle_shadow_tip_px))
    ray = n - lp
    length = float(np.hypot(*ray))
    if length > 1e-6:
        u = ray / length
        if read_gap(f).across_px > cfg.shadow_line_tol_px:
            return "the needle shadow is off the light ray through the tip"
        if float(np.dot(ns - n, u)) < -cfg.shadow_line_tol_px:
            return "the needle shadow is on the light's side of the tip"
    if last is not None and np.allclose(last[2], lp, atol=0.5):  # a light move moves the shadow too
        last_tip, last_shadow = last[0], last[1]
        tip_motion = float(np.hypot(*(n - last_tip)))
        # seen from the light, the shadow moves by the tip's motion times their distance ratio
        lever = max(1.0, float(np.hypot(*(ns - lp))) / max(float(np.hypot(*(n - lp))), 1.0))
        if float(np.hypot(*(ns - last_shadow))) > 2.0 * lever * tip_motion + cfg.shadow_jump_px:
            return JUMPED
    return None


class Watchdog(Filter):
    """Holds, then retracts, when perception loses the needle or its shadow."""

    part = "watchdog"

    def __init__(self, inner: Controller, step_r_mm: float, config: WatchdogConfig | None = None) -> None:
        super().__init__(inner)
        self.step_r_mm = step_r_mm
        self.config = config or WatchdogConfig()
        self.reset()

    def reset(self) -> None:
        self.inner.reset()
        self.lost_frames = 0
        self.retracted = 0
        self._last: tuple[np.ndarray, ...] | None = None  # needle tip, its shadow, light tip
        self._waiting = 0  # frames still in flight since the last motion
        self._settling: tuple[np.ndarray, ...] | None = None  # the last jumped reading (tip, shadow)
        self._settled_frames = 0  # frames it has stayed put

    def decide(self, f: Features) -> Decision:
        cfg = self.config
        if self._waiting > 0:  # this frame was captured before the last motion: not worth deciding on
            self._waiting -= 1
            return Decision(AWAIT, None, STOP, {"frames_in_flight": float(self._waiting + 1)},
                            "Waiting for a frame that shows the last motion (camera latency).")
        why = "the needle tip is not in view" if not f.needle_visible else shadow_implausible(f, cfg, self._last)
        if why == JUMPED and self._settled(f):
            why = None
        if why is None:
            self.lost_frames = 0
            self._settling, self._settled_frames = None, 0
            # A shadow that (re)appears may be anywhere: the jump test compares consecutive frames only.
            self._last = None if f.needle_shadow_tip_px is None else tuple(
                np.asarray(p, dtype=float) for p in (f.needle_tip_px, f.needle_shadow_tip_px, f.light_tip_px))
            d = self.inner.decide(f)
            if not d.command.is_zero():
                self._waiting = cfg.latency_frames
            return d
        self.lost_frames += 1
        numbers = {"lost_frames": float(self.lost_frames)}
        if self.lost_frames <= cfg.hold_frames:
            return Decision(LOST, None, STOP, numbers, f"Perception lost ({why}): holding the needle still.")
        if self.retracted < cfg.retract_steps:
            self.retracted += 1
            cmd = NeedleCommand(-self.step_r_mm, 0.0, 0.0)
            self.inner.notify_sent(cmd)  # a move the controller did not decide: nothing for it to learn from
            return Decision(LOST, None, cmd, numbers,
                            f"Perception lost for {self.lost_frames} frames ({why}): retracting the needle.")
        return Decision(LOST, None, STOP, numbers,
                        f"Perception lost ({why}): needle retracted, stopping for the surgeon.", done=True)

    def _settled(self, f: Features) -> bool:
        """This jumped reading has stayed where the last one was for ``settle_frames`` frames."""
        now = tuple(np.asarray(p, dtype=float) for p in (f.needle_tip_px, f.needle_shadow_tip_px))
        prev = self._settling
        still = prev is not None and all(float(np.hypot(*(a - b))) <= self.config.settle_px
                                         for a, b in zip(now, prev, strict=True))
        self._settled_frames = self._settled_frames + 1 if still else 1
        self._settling = now
        return self._settled_frames >= self.config.settle_frames


def make_supervised(name: str, config: ControllerConfig | None = None,
                    watchdog: WatchdogConfig | None = None, parts=None):
    """The control stack by name with the :class:`Watchdog` outermost (ValueError on an unknown name;
    ``parts``: :func:`app.control.stack.make_controller`'s)."""
    from app.control.stack import make_controller

    return make_controller(name, config, parts, watchdog or WatchdogConfig())


__all__ = ["LOST", "Watchdog", "WatchdogConfig", "make_supervised", "shadow_implausible"]
