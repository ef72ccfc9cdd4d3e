"""Where the shadow borders the needle: a refined needle's edge is the steel's own, so only shadow
contour points within 1 px of it are its occlusion edge."""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.extract import ExtractConfig, config_for, extract_needle_and_shadow
from app.perception.segmentation import Segmentation


def _needle_and_shadow_beside_it() -> tuple[np.ndarray, np.ndarray]:
    """A shaft whose tip is at (300, 200), and its shadow running off below it, the shadow's end
    cap 2 px below the needle's edge."""
    needle = np.zeros((400, 600), np.uint8)
    cv2.line(needle, (580, 120), (300, 200), 1, 24)
    shadow = np.zeros_like(needle)
    cv2.line(shadow, (560, 300), (300, 224), 1, 22)
    shadow &= ~cv2.dilate(needle, np.ones((3, 3), np.uint8))
    return needle.astype(bool), shadow.astype(bool)


def test_a_shadow_end_2_px_from_a_refined_needle_edge_is_not_taken_for_a_cut() -> None:
    needle, shadow = _needle_and_shadow_beside_it()
    ends = {}
    for refined in (False, True):
        seg = Segmentation({"needle": needle, "needle_shadow": shadow}, {"needle": 0.9, "needle_shadow": 0.9},
                           mask_step_px=1.0, refined=refined)
        cfg = config_for(seg)
        assert cfg.touch_px == (ExtractConfig().refined_touch_px if refined else ExtractConfig().touch_px)
        _, s = extract_needle_and_shadow(seg, np.array([900.0, 50.0]), cfg, np.array([200.0, 100.0]))
        assert s is not None and s.cap_seen
        ends[refined] = s.end_occluded
    assert ends[True] == 0.0  # its whole outline is the shadow's own
    assert ends[False] > 0.1  # an unrefined needle may lie inside the steel: the same end borders it
