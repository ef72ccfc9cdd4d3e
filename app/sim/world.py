"""The simulated operating scene: the truth that the simulated robot moves and the camera films.

A session reads this truth only to score and record (clearance, contact, the benchmark's record);
motion goes through a robot driver and images through a camera (:mod:`app.devices`).
"""

from __future__ import annotations

import time

from app.sim.render import MicroscopeFrame, render
from app.sim.state import SimState
from app.sim.step import StepResult


class SimWorld:
    """The state now and the simulator's account of the last needle motion (None before any)."""

    def __init__(self, state: SimState) -> None:
        self.state = state
        self.last: StepResult | None = None


class SimCamera:
    """The simulated microscope camera: the world's frame, rendered once per state however often
    it is grabbed (the frame's masks and key points are the simulator's truth, for scoring and the
    simulated operator)."""

    def __init__(self, world: SimWorld) -> None:
        self.world = world
        self._frame: tuple[SimState, MicroscopeFrame] | None = None
        self.render_ms = 0.0  # how long the last frame took to render

    def frame(self) -> MicroscopeFrame:
        state = self.world.state
        if self._frame is None or self._frame[0] is not state:
            t0 = time.perf_counter()
            self._frame = (state, render(state))
            self.render_ms = (time.perf_counter() - t0) * 1e3
        return self._frame[1]

    def grab(self):
        """The image now, ``(H, W, 3)`` uint8 RGB."""
        return self.frame().image
