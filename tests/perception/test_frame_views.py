"""A frame's image-only work on the helper thread gives what it gives in line, and the YOLO
segmenter's masks do not depend on which way it was found."""

from __future__ import annotations

import numpy as np

from app.perception.frame_views import FrameViews, helper_thread
from app.perception.past_probe import DEFAULT_GLARE, WorkImage
from app.perception.segmentation import make_segmenter
from app.perception.window import window_hull
from app.sim.approach import sample_approach_state
from app.sim.render import Renderer
from app.sim.sampling import sample_scenario
from app.sim.state import reset

SEED = 434343  # not a training scenario seed


def _frames(n: int) -> list[np.ndarray]:
    rng = np.random.default_rng(3)
    out = []
    for k, phase in enumerate(("far", "close", "near_shadow")[:n]):
        state, _ = sample_approach_state(reset(sample_scenario(SEED + k)), rng, phase=phase)
        out.append(Renderer().render(state).image)
    return out


def test_views_found_on_the_helper_equal_those_found_in_line() -> None:
    helper = helper_thread()
    for image in _frames(2):
        views = FrameViews(image, helper)
        assert np.array_equal(views.hull(), window_hull(image))
        work, alone = views.work(), WorkImage.of(image)
        assert np.array_equal(work.min_rgb, alone.min_rgb) and np.array_equal(work.value, alone.value)
        glow = work.glow(DEFAULT_GLARE)
        assert (glow is None) == (alone.glow(DEFAULT_GLARE) is None)
        if glow is not None:
            assert np.array_equal(glow, alone.glow(DEFAULT_GLARE))
    helper.shutdown()


def test_yolo_masks_are_the_same_with_the_views_found_in_line(monkeypatch) -> None:
    seg = make_segmenter("yolo")
    frames = _frames(3)
    beside = [seg.segment(im) for im in frames]
    monkeypatch.setattr(seg, "_helper", None)
    inline = [seg.segment(im) for im in frames]
    assert any(s.masks["needle"].any() for s in beside)
    for a, b in zip(beside, inline, strict=True):
        for c in a.masks:
            assert np.array_equal(a.masks[c], b.masks[c]) and a.confidence[c] == b.confidence[c]
