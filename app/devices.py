"""The hardware boundary: the robot driver and the camera a :class:`app.eval.session.Session` uses.

A driver for a real robot or microscope camera is one class with these methods; the simulated ones
are :class:`app.sim.robot.SimRobot` and :class:`app.sim.world.SimCamera`. Commands and joint
readings are the simulator's plain values (:class:`app.sim.state.NeedleCommand`, :class:`Pose`):
Δr / r in mm, Δθh, Δθv / θh, θv in degrees, about the needle's trocar.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from app.sim.state import NeedleCommand, Pose


@runtime_checkable
class Robot(Protocol):
    """Moves the needle about its trocar."""

    def connect(self) -> None:
        """Open the connection (the session connects before its first motion)."""

    def disconnect(self) -> None:
        """Close it (the session disconnects on reset and :meth:`Session.close`)."""

    def get_observation(self) -> Pose:
        """The joint readings now: r (mm), θh, θv (degrees)."""

    def send_action(self, cmd: NeedleCommand) -> NeedleCommand:
        """Make one motion; returns the command actually applied (after the robot's own limits)."""


@runtime_checkable
class Camera(Protocol):
    """The microscope camera."""

    def grab(self) -> np.ndarray:
        """The image now: ``(H, W, 3)`` uint8 RGB."""


__all__ = ["Camera", "Robot"]
