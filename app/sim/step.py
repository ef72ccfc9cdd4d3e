"""Stepping the simulator: apply a needle or light command with joint limits and contact checks.

The simulator never moves an instrument through the retina: a motion that would bring the
instrument's surface to the retina is stopped where it touches, and the contact is reported.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

from app.config import JointLimits
from app.sim.state import NeedleCommand, Pose, SimState


@dataclass(frozen=True)
class StepResult:
    state: SimState
    applied: NeedleCommand  # what actually moved, after limits and the contact stop
    contact: bool  # the needle touched the retina during this step
    clipped: str | None = None  # why the command was not applied in full


def clearance_mm(pose: Pose, rcm_mm: Sequence[float], shaft_radius_mm: float, eye_radius_mm: float) -> float:
    """Gap between an instrument's surface and the retina.

    A shaft entering at a trocar on the sphere is a chord, and the distance to the sphere is
    concave along a chord, so the tip is the shaft's closest point to the retina. ``rcm_mm``: the
    trocar as three floats (a tuple is fastest: this runs a few times per step).
    """
    x, y, z = pose.tip_xyz(rcm_mm)
    return eye_radius_mm - math.sqrt(x * x + y * y + z * z) - shaft_radius_mm


def _clip_to_limits(pose: Pose, limits: JointLimits) -> Pose:
    return Pose(
        min(max(pose.r_mm, limits.r_min_mm), limits.r_max_mm),
        pose.theta_h_deg,
        min(max(pose.theta_v_deg, limits.theta_v_min_deg), limits.theta_v_max_deg),
    )


def move_instrument(
    pose: Pose,
    cmd: NeedleCommand,
    rcm_mm: Sequence[float],
    limits: JointLimits,
    shaft_radius_mm: float,
    eye_radius_mm: float,
) -> tuple[Pose, NeedleCommand, bool, str | None]:
    """Move one instrument; returns (new pose, applied command, touched retina, clip reason)."""
    wanted = pose.moved(cmd)
    target = _clip_to_limits(wanted, limits)
    reason = "joint limit" if target != wanted else None

    def gap(fraction: float) -> float:
        p = Pose(*(a + fraction * (b - a) for a, b in zip(pose.as_tuple(), target.as_tuple(), strict=True)))
        return clearance_mm(p, rcm_mm, shaft_radius_mm, eye_radius_mm)

    touched = False
    g1 = clearance_mm(target, rcm_mm, shaft_radius_mm, eye_radius_mm)  # gap(1.0), the common case
    g0 = clearance_mm(pose, rcm_mm, shaft_radius_mm, eye_radius_mm) if g1 <= 0.0 else 1.0
    if g1 <= 0.0 and g0 > 0.0:
        lo, hi = 0.0, 1.0  # bisect for the last fraction that keeps the surface off the retina
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if gap(mid) > 0.0 else (lo, mid)
        target = Pose(*(a + lo * (b - a) for a, b in zip(pose.as_tuple(), target.as_tuple(), strict=True)))
        touched, reason = True, "retina contact"
    elif g1 <= 0.0 and g1 < g0:
        # Already touching: only motions that do not go deeper are allowed.
        target, touched, reason = pose, True, "retina contact"
    if reason is None:
        return wanted, cmd, False, None
    applied = NeedleCommand(
        target.r_mm - pose.r_mm, target.theta_h_deg - pose.theta_h_deg, target.theta_v_deg - pose.theta_v_deg
    )
    return target, applied, touched, reason


def step(state: SimState, command: NeedleCommand) -> StepResult:
    """Apply a needle command; the step counter advances even for a zero command."""
    sc, cfg = state.scene, state.config
    pose, applied, touched, reason = move_instrument(
        state.needle, command, sc.needle_rcm_xyz, cfg.needle.limits, sc.needle_radius_mm, sc.eye_radius_mm
    )
    # The constructor, not dataclasses.replace: this runs every step and replace is several times slower.
    new = SimState(sc, pose, state.light, state.target_mm, state.target_type, state.step_index + 1,
                   state.contact or touched)
    return StepResult(new, applied, touched, reason)


def move_light(state: SimState, command: NeedleCommand) -> StepResult:
    """Move the light probe about its trocar; it stops before touching the retina."""
    sc, cfg = state.scene, state.config
    pose, applied, _, reason = move_instrument(
        state.light, command, sc.light_rcm_xyz, cfg.light.limits, sc.light_radius_mm, sc.eye_radius_mm
    )
    return StepResult(replace(state, light=pose), applied, False, reason)
