"""The EyeLS decision making: image features → one needle motion per step, with its reasons."""

from app.control.base import CONTROLLERS, PHASES, Controller, Decision, make_controller
from app.control.config import MODEL_TEST, PAPER_SIMULATION, PRESETS, ControllerConfig

__all__ = [
    "CONTROLLERS",
    "MODEL_TEST",
    "PAPER_SIMULATION",
    "PHASES",
    "PRESETS",
    "Controller",
    "ControllerConfig",
    "Decision",
    "make_controller",
]
