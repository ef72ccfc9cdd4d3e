"""A frame seen again, byte for byte, reuses its segmentation; any other frame is segmented anew."""

from __future__ import annotations

import numpy as np
import pytest

from app.eval.episode import scenario_for
from app.eval.perceive import scene_marks
from app.perception.classical import ClassicalSegmenter
from app.perception.image_pipeline import ImagePerception
from app.perception.memo import MemoSegmenter
from app.perception.segmentation import OracleSegmenter
from app.sim.render import Renderer, render
from app.sim.state import reset


class Counting(ClassicalSegmenter):
    """The classical segmenter, counting the frames it really segments."""

    def __init__(self) -> None:
        super().__init__()
        self.calls = 0

    def segment(self, image, truth=None, focus=None):
        self.calls += 1
        return super().segment(image, truth, focus)


@pytest.fixture(scope="module")
def image() -> np.ndarray:
    return Renderer().render(reset(scenario_for(3))).image


def test_the_same_image_is_segmented_once_and_answers_the_same(image):
    inner = Counting()
    memo = MemoSegmenter(inner)
    first = memo.segment(image)
    assert not memo.reused
    again = memo.segment(image.copy())  # another array, the same bytes
    assert memo.reused and inner.calls == 1
    assert first.confidence == again.confidence
    for c in first.masks:
        np.testing.assert_array_equal(first.masks[c], again.masks[c])


@pytest.mark.parametrize("pixel", [(0, 0), (1, 1)])  # on the fingerprint's grid, and off it
def test_a_changed_pixel_is_a_new_frame(image, pixel):
    inner = Counting()
    memo = MemoSegmenter(inner)
    memo.segment(image)
    other = image.copy()
    other[pixel[0], pixel[1], 0] ^= 1
    memo.segment(other)
    assert not memo.reused and inner.calls == 2
    memo.segment(other)  # the new frame is the one kept now
    assert memo.reused and inner.calls == 2


def test_a_caller_changing_the_masks_does_not_change_what_is_kept(image):
    memo = MemoSegmenter(Counting())
    seg = memo.segment(image)
    kept = {c: m.copy() for c, m in seg.masks.items()}
    for m in seg.masks.values():
        m[:] = ~m
    again = memo.segment(image)
    for c in kept:
        np.testing.assert_array_equal(again.masks[c], kept[c])


def test_only_the_last_frames_are_kept(image):
    inner = Counting()
    memo = MemoSegmenter(inner, size=2)
    frames = [image.copy() for _ in range(3)]
    for i, f in enumerate(frames):
        f[0, 0, 0] = i
        memo.segment(f)
    memo.segment(frames[0])  # evicted by the third
    assert not memo.reused and inner.calls == 4
    memo.segment(frames[2])
    assert memo.reused and inner.calls == 4


def test_the_oracle_segmenter_and_a_zero_size_are_refused():
    with pytest.raises(ValueError, match="oracle"):
        MemoSegmenter(OracleSegmenter())
    with pytest.raises(ValueError, match="size"):
        MemoSegmenter(Counting(), size=0)


def test_the_closed_loop_perceives_a_repeated_state_the_same_and_says_it_reused_it():
    perception = ImagePerception("classical", smooth=False)
    state = reset(scenario_for(3))
    frame = render(state)
    marks = scene_marks(state)
    first = perception.perceive(frame.image, marks)
    assert not perception.segmenter.reused
    again = perception.perceive(render(state).image, marks)
    assert perception.segmenter.reused
    assert first.to_json() == again.to_json()
