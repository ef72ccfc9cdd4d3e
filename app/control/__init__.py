"""The EyeLS decision making: image features → one needle motion per step, with its reasons."""

from app.control.base import CONTROLLERS, PHASES, Controller, ControllerHooks, Decision
from app.control.config import MODEL_TEST, PAPER_SIMULATION, PRESETS, ControllerConfig
from app.control.parts import PARTS
from app.control.stack import ControlStack, make_controller

__all__ = [
    "CONTROLLERS",
    "MODEL_TEST",
    "PAPER_SIMULATION",
    "PARTS",
    "PHASES",
    "PRESETS",
    "ControlStack",
    "Controller",
    "ControllerHooks",
    "ControllerConfig",
    "Decision",
    "make_controller",
]
