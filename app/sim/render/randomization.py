"""Domain randomisation for training renders: ranges here, one draw per frame from the caller's rng."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Randomization:
    """Ranges (lo, hi) of each appearance factor; a frame draws one value of each."""

    texture_pool: int = 6  # procedural fundus variants to choose from
    light_gain: tuple[float, float] = (0.6, 1.5)
    hotspot: tuple[float, float] = (0.2, 0.7)  # cone profile: centre-to-edge darkening
    rim_width: tuple[float, float] = (0.05, 0.35)  # cone profile: softness of the edge
    blur_sigma_px: tuple[float, float] = (0.0, 2.0)
    noise_sigma: tuple[float, float] = (0.0, 8.0)  # in 8-bit levels
    vignetting: tuple[float, float] = (0.0, 0.5)
    colour_gain: tuple[float, float] = (0.85, 1.15)  # per channel
    shadow_softness_px: tuple[float, float] = (0.3, 4.0)  # added to the geometric penumbra
    shadow_depth: tuple[float, float] = (0.7, 0.95)
    gloss_exp: tuple[float, float] = (8.0, 80.0)
    specular: tuple[float, float] = (0.4, 1.2)


@dataclass(frozen=True)
class Appearance:
    """The appearance of one frame (defaults = the plain, unrandomised render)."""

    texture_index: int = 0
    light_gain: float = 1.0
    hotspot: float = 0.45
    rim_width: float = 0.15
    blur_sigma_px: float = 0.0
    noise_sigma: float = 0.0
    vignetting: float = 0.25
    colour_gain: tuple[float, float, float] = (1.0, 1.0, 1.0)
    shadow_softness_px: float = 1.0
    shadow_depth: float = 0.8
    gloss_exp: float = 40.0
    specular: float = 0.9
    noise_seed: int = 0


def draw_appearance(r: Randomization, rng: np.random.Generator) -> Appearance:
    def u(lo_hi: tuple[float, float]) -> float:
        return float(rng.uniform(*lo_hi))

    return Appearance(
        texture_index=int(rng.integers(0, max(r.texture_pool, 1))),
        light_gain=u(r.light_gain),
        hotspot=u(r.hotspot),
        rim_width=u(r.rim_width),
        blur_sigma_px=u(r.blur_sigma_px),
        noise_sigma=u(r.noise_sigma),
        vignetting=u(r.vignetting),
        colour_gain=tuple(float(g) for g in rng.uniform(*r.colour_gain, 3)),
        shadow_softness_px=u(r.shadow_softness_px),
        shadow_depth=u(r.shadow_depth),
        gloss_exp=u(r.gloss_exp),
        specular=u(r.specular),
        noise_seed=int(rng.integers(0, 2**31 - 1)),
    )
