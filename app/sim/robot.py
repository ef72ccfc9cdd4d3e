"""The hardware boundary: one small abstract robot (lerobot style) and its simulated twin.

A controller's command goes through :meth:`Robot.send_command`, which returns what was actually
applied after the safety clipping (joint limits, the retina stop). A real robot driver would
implement the same class.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

from app.sim.state import NeedleCommand, SimState
from app.sim.step import StepResult, step


class Robot(ABC):
    """Moves the needle about its trocar."""

    @abstractmethod
    def send_command(self, cmd: NeedleCommand) -> NeedleCommand:
        """Apply one motion; returns the command actually applied after safety clipping."""


class SimRobot(Robot):
    """The simulated needle robot: :func:`app.sim.step.step` over an explicit state."""

    def __init__(self, state: SimState) -> None:
        self.state = state
        self.last: StepResult | None = None

    def send_command(self, cmd: NeedleCommand) -> NeedleCommand:
        self.last = step(self.state, cmd)
        self.state = self.last.state
        return self.last.applied
