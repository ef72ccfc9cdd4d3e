"""Telling the needle from the light probe among needle-class blobs, and the trocar-constrained line."""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.extract import ExtractConfig, extract_needle_and_shadow, line_angle_deg
from app.perception.features import Line2D
from app.perception.mask_features import feature_from_mask, largest_blob, through_pivot
from app.perception.segmentation import Segmentation
from tests.perception.test_mask_features import SIZE, bar_mask

CONF = {"needle": 0.9, "needle_shadow": 0.0}


def _image(masks_values: list[tuple[np.ndarray, int]]) -> np.ndarray:
    img = np.full((SIZE, SIZE, 3), (120, 40, 20), np.uint8)  # red fundus
    for m, v in masks_values:
        img[m] = v
    return img


def _seg(needle_mask: np.ndarray) -> Segmentation:
    return Segmentation({"needle": needle_mask, "needle_shadow": np.zeros_like(needle_mask)}, CONF)


def test_the_light_probe_is_not_taken_for_the_needle() -> None:
    # The probe (larger, dark) ends at the light tip; the needle is the smaller, bright blob.
    light_tip = np.array([420.0, 330.0])
    probe = bar_mask([60, 60], light_tip + [10, 8], 60.0, round_cap=True)
    needle = bar_mask([1000, 250], [640, 520], 30.0, round_cap=True)
    img = _image([(probe, 32), (needle, 110)])
    n, _ = extract_needle_and_shadow(_seg(probe | needle), None, ExtractConfig(), light_tip, None, img)
    assert n is not None and np.linalg.norm(n.tip_px - [640, 520]) < 20
    # Only the probe in the mask: not visible, rather than steering the probe's tip.
    n, _ = extract_needle_and_shadow(_seg(probe), None, ExtractConfig(), light_tip, None, _image([(probe, 32)]))
    assert n is None
    # Without the light tip the largest blob would win: the probe.
    n, _ = extract_needle_and_shadow(_seg(probe | needle), None, ExtractConfig(), None, None, img)
    assert n is not None and np.linalg.norm(n.tip_px - [640, 520]) > 200


def test_a_lit_needle_under_the_light_tip_is_kept() -> None:
    light_tip = np.array([600.0, 510.0])
    needle = bar_mask([1000, 250], [610, 515], 30.0, round_cap=True)
    img = _image([(needle, 110)])
    n, _ = extract_needle_and_shadow(_seg(needle), None, ExtractConfig(), light_tip, None, img)
    assert n is not None and np.linalg.norm(n.tip_px - [610, 515]) < 20
    # The same blob, dark: the probe.
    assert extract_needle_and_shadow(_seg(needle), None, ExtractConfig(), light_tip, None,
                                     _image([(needle, 30)]))[0] is None


def test_track_continuity_picks_the_blob_that_continues_the_needle() -> None:
    a = bar_mask([1000, 250], [640, 520], 30.0)
    b = bar_mask([1000, 700], [560, 840], 40.0)  # larger, elsewhere
    prior = Line2D(np.array([642.0, 518.0]), np.array([-360.0, 270.0]) / 450.0)
    n, _ = extract_needle_and_shadow(_seg(a | b), None, ExtractConfig(), None, prior, None)
    assert n is not None and np.linalg.norm(n.tip_px - [640, 520]) < 20


def test_orientation_follows_the_prior_without_a_trocar() -> None:
    # A needle reaching past the image centre: the far-from-centre rule alone would flip it.
    back, tip = np.array([900.0, 200.0]), np.array([110.0, 880.0])
    mask = bar_mask(back, tip, 30.0)
    assert np.linalg.norm(feature_from_mask(mask).tip_px - tip) > 300  # the flip
    d = (tip - back) / np.linalg.norm(tip - back)
    prior = Line2D(tip - 3 * d, d)
    n, _ = extract_needle_and_shadow(_seg(mask), None, ExtractConfig(needle_end_offset=0.0), None, prior, None)
    assert n is not None and np.linalg.norm(n.tip_px - tip) < 3


def test_line_through_the_trocar_is_steady_on_a_coarse_mask() -> None:
    """A mask made at 1/4 resolution (a YOLO-like staircase) still gives the line within 0.2°."""
    trocar = np.array([1110.0, 160.0])
    errs = []
    for ang in np.radians([130.0, 133.0, 136.5, 140.0]):
        d = np.array([np.cos(ang), np.sin(ang)])
        tip = trocar + 720.0 * d
        fine = bar_mask(trocar, tip, 34.0, round_cap=True)
        coarse = cv2.resize(cv2.resize(fine.astype(np.uint8), (256, 256), interpolation=cv2.INTER_AREA),
                            (SIZE, SIZE), interpolation=cv2.INTER_NEAREST).astype(bool)
        free = feature_from_mask(coarse, trocar)
        fixed = through_pivot(largest_blob(coarse), free, trocar)
        assert fixed is not None and fixed.line.distance_px(trocar) < 1e-6
        assert fixed.free_line is free.line
        errs.append(line_angle_deg(fixed.line, Line2D(tip, d)))
    assert max(errs) < 0.2
