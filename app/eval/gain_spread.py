"""How the gap-per-height relation varies within a scene: the measurement behind the shield's gain
prior and its next step (docs/shield.md, "Next").

For random tip positions near the target (the shield's trusted region: within ``NEAR_TARGET_PX``,
retina tilt at most ``MAX_TILT_DEG``, 0.05–1.5 mm clearance), from exact projections:

- k = gap / h, the gap (px) per mm of tip height above the retina (h = clearance + shaft radius),
  which the shield and the guard bound by a prior;
- H = h · (LP + gap) / gap, with LP the light-to-tip distance in the image. For a point light at
  height H over a flat retina seen from above, gap / (LP + gap) = h / H exactly, so H is the light's
  effective height: a gain k = (LP + gap) / H that follows the light's place in the image.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.control.shield import MAX_TILT_DEG, NEAR_TARGET_PX
from app.geometry.scalar import cast_shadow_xyz, project_xyz
from app.sim.sampling import sample_scenario
from app.sim.state import reset

NEAR_TARGET_MM = 4.0  # lateral distance of the sampled tips from the target
CLEARANCE_MM = (0.05, 1.5)


@dataclass(frozen=True)
class GainSample:
    seed: int
    height_mm: float  # tip height above the retina (radial), shaft radius included
    gap_px: float
    lp_px: float  # light tip to needle tip, in the image
    tilt_deg: float

    @property
    def k_px_per_mm(self) -> float:
        return self.gap_px / self.height_mm

    @property
    def light_height_mm(self) -> float:
        return self.height_mm * (self.lp_px + self.gap_px) / self.gap_px


def samples(seeds: range, per_scene: int = 40, rng_seed: int = 1) -> list[GainSample]:
    """Tip positions drawn per scene (``sample_scenario(seed)``), kept where the shield trusts a gap."""
    rng = np.random.default_rng(rng_seed)
    out: list[GainSample] = []
    for seed in seeds:
        state = reset(sample_scenario(seed))
        sc = state.scene
        radius, shaft = float(sc.eye_radius_mm), float(sc.needle_radius_mm)
        light = tuple(float(v) for v in state.light.tip_xyz(sc.light_rcm_xyz))
        target = np.asarray(state.target_mm, dtype=float)
        target_px = np.array(project_xyz(sc.camera, tuple(target)))
        light_px = np.array(project_xyz(sc.camera, light))
        for _ in range(per_scene):
            u = rng.normal(size=2)
            lateral = target[:2] + u / np.linalg.norm(u) * rng.uniform(0.0, NEAR_TARGET_MM)
            h = rng.uniform(*CLEARANCE_MM) + shaft
            if lateral @ lateral >= (radius - h) ** 2:
                continue
            tip = (float(lateral[0]), float(lateral[1]), -math.sqrt((radius - h) ** 2 - lateral @ lateral))
            shadow = cast_shadow_xyz(light, tip, radius)
            if shadow is None:
                continue
            tip_px = np.array(project_xyz(sc.camera, tip))
            gap = float(np.linalg.norm(tip_px - np.array(project_xyz(sc.camera, shadow))))
            tilt = math.degrees(math.acos(min(1.0, abs(tip[2]) / math.dist(tip, (0.0, 0.0, 0.0)))))
            if gap < 1e-6 or tilt > MAX_TILT_DEG or float(np.linalg.norm(tip_px - target_px)) > NEAR_TARGET_PX:
                continue
            out.append(GainSample(seed, h, gap, float(np.linalg.norm(tip_px - light_px)), tilt))
    return out


def within_scene_spread(rows: list[GainSample], min_per_scene: int = 10) -> dict[str, float]:
    """Across scenes: the largest k, the least H, and the median (p90) relative spread of each
    within one scene (standard deviation over mean)."""
    by_seed: dict[int, list[GainSample]] = {}
    for r in rows:
        by_seed.setdefault(r.seed, []).append(r)
    k_rel, h_rel = [], []
    for group in by_seed.values():
        if len(group) < min_per_scene:
            continue
        k = np.array([r.k_px_per_mm for r in group])
        h = np.array([r.light_height_mm for r in group])
        k_rel.append(k.std() / k.mean())
        h_rel.append(h.std() / h.mean())
    return {
        "n": float(len(rows)),
        "scenes": float(len(k_rel)),
        "k_max_px_per_mm": max(r.k_px_per_mm for r in rows),
        "k_median_px_per_mm": float(np.median([r.k_px_per_mm for r in rows])),
        "light_height_min_mm": min(r.light_height_mm for r in rows),
        "light_height_median_mm": float(np.median([r.light_height_mm for r in rows])),
        "k_rel_spread_median": float(np.median(k_rel)),
        "k_rel_spread_p90": float(np.percentile(k_rel, 90)),
        "light_height_rel_spread_median": float(np.median(h_rel)),
        "light_height_rel_spread_p90": float(np.percentile(h_rel, 90)),
    }


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenes", type=int, default=300)
    p.add_argument("--per-scene", type=int, default=40)
    a = p.parse_args(argv)
    for key, value in within_scene_spread(samples(range(a.scenes), a.per_scene)).items():
        print(f"{key}: {value:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
