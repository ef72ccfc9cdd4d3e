"""The simulator: explicit state, pure stepping, seeded sampling, ground-truth observation."""

from app.sim.observe import KeyPoint, keypoints, needle_shadow_tip_mm, target_shadow_mm
from app.sim.sampling import sample_scenario
from app.sim.scene import Scene, scene_of
from app.sim.state import LightCommand, NeedleCommand, Pose, SimState, reset
from app.sim.step import StepResult, clearance_mm, move_light, step

__all__ = [
    "KeyPoint",
    "LightCommand",
    "NeedleCommand",
    "Pose",
    "Scene",
    "SimState",
    "StepResult",
    "clearance_mm",
    "keypoints",
    "move_light",
    "needle_shadow_tip_mm",
    "reset",
    "sample_scenario",
    "scene_of",
    "step",
    "target_shadow_mm",
]
