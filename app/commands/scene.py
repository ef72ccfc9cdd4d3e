"""``eyels scene``: print the full state of a scenario."""

from __future__ import annotations

import argparse
import json

import numpy as np

from app.commands.common import add_scenario_args, scenario_from_args
from app.sim import keypoints, reset
from app.sim.state import SimState


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("scene", help="print a scenario's geometry in mm and px")
    add_scenario_args(p)
    p.add_argument("--json", action="store_true", help="machine-readable output")
    return p


def _kp(kp) -> dict:
    return {"mm": np.round(kp.position_mm, 4).tolist(), "px": np.round(kp.px, 2).tolist(), "visible": kp.visible}


def describe(state: SimState) -> dict:
    """The state as plain JSON-able data."""
    sc, cfg = state.scene, state.config
    kps = keypoints(state)
    return {
        "scenario": cfg.name,
        "camera": {
            "projection": cfg.camera.projection,
            "size_px": [cfg.camera.width_px, cfg.camera.height_px],
            "K": np.round(sc.camera.K, 4).tolist(),
            "T_camera_world": np.round(sc.camera.T_camera_world, 6).tolist(),
        },
        "eye": {"radius_mm": sc.eye_radius_mm, "limbus_radius_mm": sc.limbus_radius_mm,
                "limbus_z_mm": round(sc.limbus_z_mm, 4)},
        "light": {"trocar": _kp(kps["light_trocar"]), "tip": _kp(kps["light_tip"]),
                  "axis": np.round(state.light.axis(), 5).tolist(),
                  "pose": dict(zip(("r_mm", "theta_h_deg", "theta_v_deg"), state.light.as_tuple(), strict=True)),
                  "cone_half_angle_deg": cfg.light.cone_half_angle_deg},
        "needle": {"trocar": _kp(kps["needle_trocar"]), "tip": _kp(kps["needle_tip"]),
                   "axis": np.round(state.needle.axis(), 5).tolist(),
                   "pose": dict(zip(("r_mm", "theta_h_deg", "theta_v_deg"), state.needle.as_tuple(), strict=True)),
                   "shadow_tip": _kp(kps["needle_shadow_tip"])},
        "target": {"type": state.target_type, **_kp(kps["target"]), "shadow": _kp(kps["target_shadow"])},
    }


def _table(d: dict) -> str:
    def pt(k: dict) -> str:
        mm = ", ".join(f"{v:7.3f}" for v in k["mm"])
        px = ", ".join(f"{v:7.1f}" for v in k["px"])
        return f"({mm}) mm  ({px}) px  {'visible' if k['visible'] else 'hidden'}"

    cam, eye = d["camera"], d["eye"]
    lines = [f"scenario {d['scenario']}",
             f"camera   {cam['projection']} {cam['size_px'][0]}x{cam['size_px'][1]} px",
             *(f"  K      {row}" for row in cam["K"]),
             *(f"  T_cw   {row}" for row in cam["T_camera_world"]),
             f"eye      radius {eye['radius_mm']} mm, limbus radius {eye['limbus_radius_mm']} mm at z {eye['limbus_z_mm']} mm"]
    for name in ("light", "needle"):
        inst = d[name]
        pose = inst["pose"]
        lines += [f"{name:<8} r {pose['r_mm']:.3f} mm, θh {pose['theta_h_deg']:.2f}°, θv {pose['theta_v_deg']:.2f}°",
                  f"  trocar      {pt(inst['trocar'])}", f"  tip         {pt(inst['tip'])}",
                  f"  axis        {inst['axis']}"]
    lines.append(f"  shadow tip  {pt(d['needle']['shadow_tip'])}")
    lines += [f"target   {d['target']['type']}", f"  position    {pt(d['target'])}",
              f"  shadow      {pt(d['target']['shadow'])}"]
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    d = describe(reset(scenario_from_args(args)))
    print(json.dumps(d, indent=2) if args.json else _table(d))
    return 0
