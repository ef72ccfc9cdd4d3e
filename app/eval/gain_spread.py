"""How the gap-per-height relation varies within a scene: the measurement behind the shield's gain
prior and its next step (docs/shield.md, "Next").

For random tip positions near the target (the shield's trusted region: within ``NEAR_TARGET_PX``,
retina tilt at most ``MAX_TILT_DEG``, 0.05–1.5 mm clearance), from exact projections:

- k = gap / h, the gap (px) per mm of tip height above the retina (h = clearance + shaft radius),
  which the shield and the guard bound by a prior;
- H = h · (LP + gap) / gap, with LP the light-to-tip distance in the image. For a point light at
  height H over a flat retina seen from above, gap / (LP + gap) = h / H exactly, so H is the light's
  effective height: a gain k = (LP + gap) / H that follows the light's place in the image;
- with ``--pairs``, how much H changes between a higher and a lower tip near each other (the
  descent test's allowance, :mod:`app.control.descent`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.control.descent import MEMORY_CLEARANCE_MM, MIN_APART_MM, NEAR_XY_MM, ratio_allowance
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


class _Scene:
    """One sampled scene's exact projections: the light, the target, the retina (mm and px)."""

    def __init__(self, seed: int) -> None:
        state = reset(sample_scenario(seed))
        sc = state.scene
        self.seed = seed
        self.camera = sc.camera
        self.radius, self.shaft = float(sc.eye_radius_mm), float(sc.needle_radius_mm)
        self.light = tuple(float(v) for v in state.light.tip_xyz(sc.light_rcm_xyz))
        self.target = np.asarray(state.target_mm, dtype=float)
        self.target_px = np.array(project_xyz(sc.camera, tuple(self.target)))
        self.light_px = np.array(project_xyz(sc.camera, self.light))

    def sample(self, lateral: np.ndarray, height_mm: float) -> GainSample | None:
        """The tip over ``lateral`` (x, y mm) at ``height_mm`` above the retina, where the shield
        would trust its gap; None elsewhere."""
        if lateral @ lateral >= (self.radius - height_mm) ** 2:
            return None
        tip = (float(lateral[0]), float(lateral[1]), -math.sqrt((self.radius - height_mm) ** 2 - lateral @ lateral))
        shadow = cast_shadow_xyz(self.light, tip, self.radius)
        if shadow is None:
            return None
        tip_px = np.array(project_xyz(self.camera, tip))
        gap = float(np.linalg.norm(tip_px - np.array(project_xyz(self.camera, shadow))))
        tilt = math.degrees(math.acos(min(1.0, abs(tip[2]) / math.dist(tip, (0.0, 0.0, 0.0)))))
        if gap < 1e-6 or tilt > MAX_TILT_DEG or float(np.linalg.norm(tip_px - self.target_px)) > NEAR_TARGET_PX:
            return None
        return GainSample(self.seed, height_mm, gap, float(np.linalg.norm(tip_px - self.light_px)), tilt)

    def lateral_near_target(self, rng: np.random.Generator) -> np.ndarray:
        u = rng.normal(size=2)
        return self.target[:2] + u / np.linalg.norm(u) * rng.uniform(0.0, NEAR_TARGET_MM)


def samples(seeds: range, per_scene: int = 40, rng_seed: int = 1) -> list[GainSample]:
    """Tip positions drawn per scene (``sample_scenario(seed)``), kept where the shield trusts a gap."""
    rng = np.random.default_rng(rng_seed)
    out: list[GainSample] = []
    for seed in seeds:
        scene = _Scene(seed)
        for _ in range(per_scene):
            lateral = scene.lateral_near_target(rng)
            s = scene.sample(lateral, rng.uniform(*CLEARANCE_MM) + scene.shaft)
            if s is not None:
                out.append(s)
    return out


def descent_pairs(seeds: range, per_scene: int = 30, rng_seed: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """How much the light's effective height H changes as the tip comes down: H at a higher tip over H
    at a lower one at least ``MIN_APART_MM`` below it (higher tips up to ``MEMORY_CLEARANCE_MM``), and
    how far apart sideways they are (up to ``NEAR_XY_MM``): the pairs
    :class:`app.control.descent.DescentCheck` compares."""
    rng = np.random.default_rng(rng_seed)
    ratios, apart = [], []
    for seed in seeds:
        scene = _Scene(seed)
        for _ in range(per_scene):
            lateral = scene.lateral_near_target(rng)
            high = rng.uniform(CLEARANCE_MM[0] + MIN_APART_MM, MEMORY_CLEARANCE_MM)
            low = rng.uniform(CLEARANCE_MM[0], high - MIN_APART_MM)
            u = rng.normal(size=2)
            d = rng.uniform(0.0, NEAR_XY_MM)
            a = scene.sample(lateral, high + scene.shaft)
            b = scene.sample(lateral + u / np.linalg.norm(u) * d, low + scene.shaft)
            if a is not None and b is not None:
                ratios.append(a.light_height_mm / b.light_height_mm)
                apart.append(d)
    return np.array(ratios), np.array(apart)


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
    p.add_argument("--pairs", action="store_true",
                   help="the light height's change between a higher and a lower tip (the descent test's ρ)")
    a = p.parse_args(argv)
    if a.pairs:
        ratios, apart = descent_pairs(range(a.scenes))
        print("sideways mm | pairs | H_high / H_low median | least | most | allowed ρ^±1 at the band's near end")
        for lo in range(int(NEAR_XY_MM)):
            band = ratios[(apart >= lo) & (apart < lo + 1)]
            rho = ratio_allowance(lo)
            print(f"{lo}–{lo + 1} | {len(band)} | {np.median(band):.3f} | {band.min():.3f} | {band.max():.3f} | "
                  f"{1 / rho:.3f}–{rho:.3f}")
        return 0
    for key, value in within_scene_spread(samples(range(a.scenes), a.per_scene)).items():
        print(f"{key}: {value:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
