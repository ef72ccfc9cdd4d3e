"""One benchmark episode: a seeded scenario run through a :class:`Session`, and its record."""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np
from pydantic import ValidationError

from app.config import ScenarioConfig, ScenarioError, TargetConfig, describe_validation_error
from app.control.config import ControllerConfig
from app.eval.faults import FaultConfig
from app.eval.session import DEFAULT_MAX_STEPS, Session
from app.geometry.eye import retina_point_below, vertical_clearance_mm
from app.sim.observe import needle_shadow_tip_mm, target_shadow_mm
from app.sim.sampling import sample_scenario
from app.sim.state import SimState


def _r(v, nd: int = 5) -> list[float]:
    return [round(float(x), nd) for x in v]


def scenario_for(seed: int, target: TargetConfig | None = None, base: ScenarioConfig | None = None) -> ScenarioConfig:
    """The seeded scenario, optionally with the user's target (the light is placed for it)."""
    try:
        return sample_scenario(seed, base, target)
    except ValidationError as e:
        raise ScenarioError(describe_validation_error(e)) from None
    except RuntimeError as e:
        raise ScenarioError(f"target.position_mm: {e}") from None


def parse_target(text: str, kind: str, eye_radius_mm: float = 12.0) -> TargetConfig:
    """``x,y,z`` in mm; a retinal target is snapped onto the retina below (x, y)."""
    try:
        xyz = [float(v) for v in text.split(",")]
    except ValueError:
        xyz = []
    if len(xyz) != 3 or not all(math.isfinite(v) for v in xyz):
        raise ScenarioError(f"--target: {text!r} must be three numbers x,y,z in mm")
    if kind == "retinal":
        if xyz[0] ** 2 + xyz[1] ** 2 >= eye_radius_mm**2:
            raise ScenarioError(f"--target: ({xyz[0]:g}, {xyz[1]:g}) is outside the eye (allowed x²+y² < {eye_radius_mm:g}²)")
        xyz = [float(v) for v in retina_point_below(np.array(xyz[:2]), eye_radius_mm)]
    try:
        return TargetConfig(type=kind, position_mm=tuple(xyz))
    except ValidationError as e:
        raise ScenarioError(describe_validation_error(e)) from None


def reach_problem(cfg: ScenarioConfig) -> str | None:
    """Why the needle cannot reach the target from its trocar (None when it can)."""
    rcm = cfg.needle.trocar.position_mm(cfg.eye)
    d = np.asarray(cfg.target.position_mm) - rcm
    dist = float(np.linalg.norm(d))
    lim = cfg.needle.limits
    if dist > lim.r_max_mm:
        return f"target.position_mm: unreachable, {dist:.2f} mm from the needle trocar (allowed ≤ needle.limits.r_max_mm = {lim.r_max_mm:g})"
    elev = math.degrees(math.asin(d[2] / dist))
    if not lim.theta_v_min_deg <= elev <= lim.theta_v_max_deg:
        return (f"target.position_mm: unreachable, needs θv = {elev:.1f}° (allowed "
                f"[{lim.theta_v_min_deg:g}, {lim.theta_v_max_deg:g}]°)")
    return None


@dataclass
class EpisodeResult:
    record: dict
    z_trace: list[tuple[float, float]] | None = None  # (tip z, needle-shadow z) per step


def phase_counts(history) -> dict[str, int]:
    """How many steps each decision phase took, in the order they first came: a later fix that acts
    only in some phase (a light request, a lost needle) can change only the episodes that show it."""
    return dict(Counter(rec.decision.phase for rec in history))


def run_episode(
    seed: int,
    controller: str,
    perception: str = "oracle",
    controller_config: ControllerConfig | None = None,
    max_steps: int = DEFAULT_MAX_STEPS,
    keep_z: bool = False,
    scenario: ScenarioConfig | None = None,
    faults: FaultConfig | None = None,
    auto_light: bool = False,
    parts=None,
) -> EpisodeResult:
    """``parts``: those of "paper" (:mod:`app.control.parts`; None: the perception's default)."""
    cfg = scenario or scenario_for(seed)
    s = Session(cfg, controller, perception, controller_config, max_steps, faults=faults, fault_seed=seed,
                auto_light=auto_light, parts=parts)
    start = s.state
    z: list[tuple[float, float]] = []
    while not s.done:
        s.step()
        if keep_z:
            z.append((float(s.state.needle_tip_mm[2]), float(needle_shadow_tip_mm(s.state)[2])))
    return EpisodeResult(episode_record(s, start, seed, controller, perception, auto_light), z if keep_z else None)


def episode_record(s: Session, start: SimState, seed: int, controller: str, perception: str,
                   auto_light: bool) -> dict:
    """The benchmark's record of a finished session that began in ``start`` (truth read for scoring)."""
    end = s.state
    sc = end.scene
    tip, target = end.needle_tip_mm, end.target_mm
    ns, ts = needle_shadow_tip_mm(end), target_shadow_mm(end)
    cam = sc.camera
    uv, _ = cam.project(np.stack([ns, ts]))
    last = s.history[-1]
    return {
        "seed": seed,
        "controller": controller,
        "perception": perception,
        "target_type": end.target_type,
        "target_mm": _r(target),
        "light_tip_mm": _r(end.light_tip_mm),
        "needle_trocar_mm": _r(sc.needle_rcm_mm),
        "initial_needle": _r(start.needle.as_tuple()),
        "final_needle": _r(end.needle.as_tuple()),
        "final_tip_mm": _r(tip),
        "outcome": s.outcome,
        "reason": s.reason,
        "steps": len(s.history),
        "min_clearance_mm": round(s.min_clearance_mm, 5),
        "shield_over_truth_mm": round(s.shield_over_truth_mm, 5),
        "shield_over_frames": s.shield_over_frames,
        "shield_refused": s.shield.descent.refused,  # readings the descent test caught not following the tip
        "final_clearance_mm": round(last.clearance_mm, 5),
        "depth_error_mm": round(float(tip[2] - target[2]), 5),
        "depth_to_retina_mm": round(float(vertical_clearance_mm(tip, sc.eye_radius_mm)), 5),
        "xy_error_mm": round(float(np.hypot(*(tip[:2] - target[:2]))), 5),
        "shadow_xy_error_mm": round(float(np.hypot(*(ns[:2] - ts[:2]))), 5),
        "shadow_error_px": round(float(np.hypot(*(uv[0] - uv[1]))), 3),
        "contact": bool(end.contact),
        "faults": s.faults.config.label(),
        "auto_light": auto_light,
        "light_rotated_deg": round(s.light_corrector.total_deg, 3) if s.light_corrector else 0.0,
        "phases": phase_counts(s.history),
    }
