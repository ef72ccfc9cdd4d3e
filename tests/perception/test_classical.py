"""The classical segmenter against the light probe: its glow, its lit stub and its shaft across the needle.

Renders from the renderer (plain, and randomised held-out frames rebuilt from their scenario
seed, as `eyels feat-eval` draws them); the tip is measured against the rendered key point.
"""

from __future__ import annotations

import numpy as np
import pytest

from app.config import LightConfig, ScenarioConfig
from app.perception.classical import ClassicalSegmenter
from app.perception.extract import features_from_segmentation
from app.perception.glare import glow_centre
from app.sim.approach import sample_approach_state
from app.sim.render import MicroscopeFrame, Randomization, Renderer
from app.sim.sampling import sample_scenario
from app.sim.state import SimState, reset

SEG = ClassicalSegmenter()


def overlap_render(seed: int) -> tuple[SimState, MicroscopeFrame]:
    """A plain render with the needle tip under the light (the paper's overlap case)."""
    state, phase = sample_approach_state(reset(sample_scenario(seed)), np.random.default_rng(seed), "overlap")
    assert phase == "overlap"
    return state, Renderer().render(state)


def heldout_render(scenario_seed: int) -> tuple[SimState, MicroscopeFrame]:
    """One randomised held-out frame, drawn exactly as app.sim.heldout draws it."""
    rng = np.random.default_rng([scenario_seed, 1])
    base = ScenarioConfig(light=LightConfig(cone_half_angle_deg=float(rng.uniform(30.0, 50.0))))
    state, _ = sample_approach_state(reset(sample_scenario(scenario_seed, base)), rng)
    return state, Renderer(randomization=Randomization()).render(state, rng)


def _tip_error_px(state: SimState, frame: MicroscopeFrame) -> float:
    seg = SEG.segment(frame.image)
    f = features_from_segmentation(seg, frame.keypoints, state.target_type, image=frame.image)
    assert f.needle_tip_px is not None, "needle not found"
    return float(np.linalg.norm(f.needle_tip_px - frame.keypoints["needle_tip"].px))


@pytest.mark.parametrize("seed", [0, 2, 15])
def test_needle_tip_next_to_the_light_glow(seed: int) -> None:
    # The glow and the stub of the probe it lights are grey-white like the needle and touch its
    # tip (the tip within ~40 px of the light tip here); the tip must still be the needle's.
    state, frame = overlap_render(seed)
    assert np.linalg.norm(frame.keypoints["needle_tip"].px - frame.keypoints["light_tip"].px) < 50
    assert _tip_error_px(state, frame) < 8.0


def test_glow_centre_is_the_light_tip() -> None:
    for seed in (0, 2, 15):
        _, frame = overlap_render(seed)
        small = frame.image[::2, ::2]  # work scale, roughly
        c = glow_centre(small.min(axis=2))
        assert c is not None
        assert np.linalg.norm(2 * c + 0.5 - frame.keypoints["light_tip"].px) < 6.0


@pytest.mark.parametrize("scenario_seed", [
    1037536941,  # the needle in the dark at the window's edge, the probe's lit stub brighter and larger
    3234524191,  # the same in the 'far' phase
])
def test_needle_in_the_dark_beside_a_lit_probe_shaft(scenario_seed: int) -> None:
    state, frame = heldout_render(scenario_seed)
    assert _tip_error_px(state, frame) < 8.0


@pytest.mark.parametrize("scenario_seed", [3734005469, 448203962])
def test_needle_seen_on_both_sides_of_the_probe_shaft(scenario_seed: int) -> None:
    # The probe's shaft lies over the needle and cuts its image in two; the tip is beyond the probe.
    state, frame = heldout_render(scenario_seed)
    assert _tip_error_px(state, frame) < 8.0


def test_no_glow_no_cut() -> None:
    # An image without the fibre's glow (a dark frame with a grey bar): nothing is taken for the probe.
    img = np.zeros((1024, 1024, 3), np.uint8)
    img[:, :] = (120, 40, 20)
    img[500:540, 200:800] = (140, 142, 150)
    seg = SEG.segment(img)
    assert SEG.probe is None
    ys, xs = np.nonzero(seg.masks["needle"])
    assert xs.min() < 215 and xs.max() > 785  # the whole bar, uncut


def _lit_fundus() -> np.ndarray:
    """A lit red fundus in a round window on black, 1024²."""
    img = np.zeros((1024, 1024, 3), np.uint8)
    yy, xx = np.mgrid[:1024, :1024]
    img[(xx - 512) ** 2 + (yy - 512) ** 2 < 480**2] = (170, 60, 30)
    return img


def test_a_thin_dark_crescent_is_not_a_shadow_but_a_wide_dark_bar_is() -> None:
    img = _lit_fundus()
    yy, xx = np.mgrid[:1024, :1024]
    r = np.hypot(xx - 512, yy - 512)
    crescent = (r > 392) & (r < 402) & (xx > 700)  # a thin dark arc, like the window's vignetted rim
    img[crescent] = (img[crescent] * 0.15).astype(np.uint8)
    seg = SEG.segment(img)
    assert not seg.masks["needle_shadow"][crescent].any()
    bar = (np.abs(yy - 500) < 25) & (xx > 300) & (xx < 700)  # a shadow as wide as a needle's
    img[bar] = (img[bar] * 0.15).astype(np.uint8)
    seg = SEG.segment(img)
    m = seg.masks["needle_shadow"]
    assert m.any() and np.count_nonzero(m & bar) > 0.8 * np.count_nonzero(bar)


def test_needle_seen_on_both_sides_of_a_floating_target() -> None:
    # A pale floating target in front of the needle near its tip: not steel (too little blue),
    # so not part of the needle, but what hides it; the tip beyond is the needle's.
    state, frame = heldout_render(2580710574)
    assert state.target_type == "floating"
    assert _tip_error_px(state, frame) < 8.0
