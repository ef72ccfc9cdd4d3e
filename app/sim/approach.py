"""Needle poses spread over the phases of an approach, for training data and renderer tests.

A sampled scenario gives the target, the light and the needle's start; a phase then places the tip
somewhere an EyeLS approach passes: far from the target, close to it, right above the retina (the
tip near its own shadow), under the light (the shadow hidden beneath the needle) and so on.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.geometry.camera import visible_through_limbus
from app.geometry.kinematics import pose_from_tip
from app.sim.observe import keypoints
from app.sim.state import Pose, SimState

PHASES = ("far", "close", "near_shadow", "overlap", "hidden")
PHASE_WEIGHTS = (0.25, 0.25, 0.2, 0.15, 0.15)
MAX_TRIES = 200


def needle_at(state: SimState, tip_mm: np.ndarray) -> SimState | None:
    """The state with the needle tip moved to ``tip_mm`` (None if out of limits or not clear of the retina)."""
    sc = state.scene
    r, th, tv = pose_from_tip(sc.needle_rcm_mm, tip_mm)
    pose = Pose(float(r), float(np.degrees(th)), float(np.degrees(tv)))
    limits = state.config.needle.limits
    if not (limits.r_min_mm <= pose.r_mm <= limits.r_max_mm
            and limits.theta_v_min_deg <= pose.theta_v_deg <= limits.theta_v_max_deg):
        return None
    if sc.eye_radius_mm - float(np.linalg.norm(tip_mm)) - sc.needle_radius_mm <= 0.02:
        return None
    return replace(state, needle=pose)


def _above_retina(xy_mm: np.ndarray, clearance_mm: float, radius_mm: float) -> np.ndarray:
    """The point ``clearance_mm`` above the retina (radially) under ``xy_mm``."""
    z = -np.sqrt(max(radius_mm**2 - float(xy_mm @ xy_mm), 0.0))
    p = np.array([xy_mm[0], xy_mm[1], z])
    return p * (radius_mm - clearance_mm) / radius_mm


def _candidate(phase: str, state: SimState, rng: np.random.Generator) -> np.ndarray:
    sc = state.scene
    R = sc.eye_radius_mm
    start, target = state.needle_tip_mm, state.target_mm
    hover = target * (R - rng.uniform(0.3, 2.0)) / R if state.target_type == "retinal" else target + [0, 0, 0.5]
    if phase == "far":
        f = rng.uniform(0.0, 0.6)
        return start + f * (hover - start) + rng.normal(0.0, 0.8, 3)
    if phase == "close":
        return target + rng.normal(0.0, 0.6, 3) + [0.0, 0.0, abs(rng.normal(0.0, 0.5))]
    if phase == "near_shadow":
        xy = target[:2] + rng.normal(0.0, 1.5, 2)
        return _above_retina(xy, rng.uniform(0.4, 1.2), R)
    if phase == "overlap":  # the tip under the light: its shadow falls under the needle
        light = state.light_tip_mm
        xy = light[:2] + rng.normal(0.0, 0.35, 2)
        z = rng.uniform(-R + 1.0, light[2] - 1.0)
        return np.array([xy[0], xy[1], z])
    # hidden: anywhere in view; accepted only when its shadow cannot be seen
    return np.array([*rng.uniform(-5.0, 5.0, 2), rng.uniform(-11.0, 2.0)])


def sample_approach_state(state: SimState, rng: np.random.Generator, phase: str | None = None) -> tuple[SimState, str]:
    """The state with the needle placed for a phase (drawn with :data:`PHASE_WEIGHTS` if None)."""
    if phase is None:
        phase = str(rng.choice(PHASES, p=PHASE_WEIGHTS))
    if phase not in PHASES:
        raise ValueError(f"phase: unknown {phase!r} (allowed: {', '.join(PHASES)})")
    sc = state.scene
    for _ in range(MAX_TRIES):
        tip = _candidate(phase, state, rng)
        new = needle_at(state, tip)
        if new is None or not visible_through_limbus(sc.camera, tip, sc.limbus_z_mm, sc.limbus_radius_mm):
            continue
        if phase == "hidden" and keypoints(new)["needle_shadow_tip"].visible:
            continue
        return new, phase
    return state, "start"  # the scenario's own start pose is always valid
