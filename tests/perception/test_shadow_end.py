"""A shadow's end: the tip's shadow (lit fundus beyond it) or a cut where the light stops."""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.mask_features import feature_from_mask
from app.perception.shadow_end import light_beyond_end


def _scene(cut: bool) -> tuple[np.ndarray, np.ndarray]:
    """A lit red fundus with a dark bar from the right edge to x=300; with ``cut`` the light stops
    at x=300 (everything left of it as dark as the bar), else the bar ends in a round cap."""
    img = np.zeros((400, 600, 3), np.uint8)
    img[:] = (170, 70, 40)
    mask = np.zeros((400, 600), np.uint8)
    cv2.rectangle(mask, (300, 185), (599, 215), 1, cv2.FILLED)
    if cut:
        img[:, :300] = (25, 10, 6)
    else:
        cv2.circle(mask, (300, 200), 15, 1, cv2.FILLED)
    img[mask > 0] = (25, 10, 6)
    img = cv2.GaussianBlur(img, (0, 0), 2.0)
    return img, mask.astype(bool)


def _feature(mask: np.ndarray):
    f = feature_from_mask(mask, back_hint_px=np.array([599.0, 200.0]))
    assert f is not None and f.tip_px[0] < 320
    return f


def test_a_round_end_in_the_light_is_the_tip() -> None:
    img, mask = _scene(cut=False)
    assert light_beyond_end(img, _feature(mask), mask)


def test_an_end_where_the_light_stops_is_a_cut() -> None:
    img, mask = _scene(cut=True)
    assert not light_beyond_end(img, _feature(mask), mask)


def test_a_uniform_image_cannot_say_so_the_end_stands() -> None:
    _, mask = _scene(cut=False)
    flat = np.full((400, 600, 3), 90, np.uint8)
    assert light_beyond_end(flat, _feature(mask), mask)


def test_the_targets_shadow_beyond_the_end_is_no_cut() -> None:
    """A floating target's shadow, dark, just beyond a round end: the image cannot say it is a cut
    when that spot is the marked target shadow, and does say so when nothing marks it."""
    img, mask = _scene(cut=False)
    f = _feature(mask)
    beyond = f.tip_px + 0.9 * f.width_px * f.line.direction
    spot = np.zeros(mask.shape, np.uint8)
    cv2.circle(spot, (int(beyond[0]), int(beyond[1])), 14, 1, cv2.FILLED)
    img = img.copy()
    img[spot > 0] = (25, 10, 6)
    assert not light_beyond_end(img, f, mask)
    assert light_beyond_end(img, f, mask, target_shadow_px=beyond + np.array([-10.0, 0.0]))
    assert not light_beyond_end(img, f, mask, target_shadow_px=beyond + np.array([-4.0 * f.width_px, 0.0]))
