"""How lit the retina is where the tip's shadow must fall (app.perception.lit), and what the
controllers do when it is too dark to show a shadow."""

import numpy as np
import pytest

from app.control.measure import measure
from app.control.overlap import DARK_TIP_SHARE, OVERLAP_WHY, overlap_case
from app.perception.features import Features, line_through
from app.perception.lit import tip_light_share


def _frame(lit_left_of_px: int = 500) -> np.ndarray:
    """A frame lit (orange, 180 at most) left of a vertical edge and dark (8) right of it."""
    img = np.full((600, 1000, 3), 8, np.uint8)
    img[:, :lit_left_of_px] = (180, 90, 40)
    return img


def test_share_is_high_where_the_shadow_falls_in_the_light_and_low_in_the_dark():
    img = _frame()
    tip = np.array([400.0, 300.0])
    # The light left of the tip: the shadow falls to the right, within the 60 px still lit.
    assert tip_light_share(img, tip, np.array([200.0, 300.0]), 4.0) == pytest.approx(1.0, abs=0.05)
    # The tip just left of the edge, the light farther left: the shadow falls into the dark.
    dark = tip_light_share(img, np.array([495.0, 300.0]), np.array([300.0, 300.0]), 4.0)
    assert dark is not None and dark < DARK_TIP_SHARE
    # The same tip with the light to its right (in the dark part): its shadow falls into the light.
    assert tip_light_share(img, np.array([495.0, 300.0]), np.array([700.0, 300.0]), 4.0) > 0.9


def test_needle_pixels_are_not_read_and_the_light_over_the_tip_gives_none():
    img = _frame()
    img[285:316, :] = 0  # a black needle along the ray, 31 px wide, over the side samples too
    needle = np.zeros(img.shape[:2], bool)
    needle[285:316, :] = True
    tip, light = np.array([300.0, 300.0]), np.array([100.0, 300.0])
    assert tip_light_share(img, tip, light, 4.0) < DARK_TIP_SHARE  # read as dark without the mask
    assert tip_light_share(img, tip, light, 4.0, needle) is None  # every sample on the needle
    assert tip_light_share(img, tip, light, 12.0, needle) == pytest.approx(1.0, abs=0.05)
    assert tip_light_share(img, tip, tip.copy(), 4.0) is None


def _features(share: float | None, shadow: bool = False, tip=(500.0, 500.0)) -> Features:
    tip = np.array(tip)
    return Features(
        target_px=np.array([540.0, 500.0]), light_tip_px=np.array([450.0, 200.0]),
        target_shadow_px=np.array([560.0, 500.0]), needle_tip_px=tip,
        needle_line=line_through(tip - [300.0, 0.0], tip),
        needle_shadow_tip_px=np.array([520.0, 560.0]) if shadow else None,
        needle_shadow_line=line_through(np.array([400.0, 500.0]), np.array([520.0, 560.0])) if shadow else None,
        needle_tip_light_share=share,
    )


@pytest.mark.parametrize(("share", "shadow", "tip", "case"), [
    (0.05, False, (500.0, 500.0), "dark"),  # near the target, no shadow, dark where it must fall
    (0.50, False, (500.0, 500.0), None),  # lit there: shadow enabling goes on
    (None, False, (500.0, 500.0), None),  # not measured (ground truth)
    (0.05, True, (500.0, 500.0), None),  # a shadow seen after all: nothing to ask for
    (0.05, False, (100.0, 500.0), None),  # far from the target: enabling first (it moves into the spot)
])
def test_dark_case_needs_no_shadow_near_the_target(share, shadow, tip, case):
    f = _features(share, shadow, tip)
    assert overlap_case(f, measure(f), 0.05, False, 150.0) == case


@pytest.mark.parametrize("controller", ["paper", "eyels+"])
def test_controllers_ask_for_the_light_instead_of_descending_in_the_dark(controller):
    from app.control import make_controller

    c = make_controller(controller)
    f = _features(0.05).with_trocar(np.array([200.0, 500.0]))
    d = c.decide(f)
    assert d.phase == "light_correction_needed" and d.explanation == OVERLAP_WHY["dark"]
    assert d.command.is_zero()
    lit = make_controller(controller).decide(_features(0.9).with_trocar(np.array([200.0, 500.0])))
    assert lit.phase != "light_correction_needed"


def test_patch_medians_equal_one_by_one_medians_at_the_edges_too() -> None:
    from app.perception.lit import patch_medians

    bright = np.random.default_rng(5).integers(0, 256, (40, 50), dtype=np.uint8)
    x = np.array([0, 1, 2, 25, 49, 48, 10, 3])
    y = np.array([0, 39, 2, 20, 5, 38, 1, 37])
    k = 2
    naive = [np.median(bright[max(0, j - k):j + k + 1, max(0, i - k):i + k + 1]) for i, j in zip(x, y, strict=True)]
    assert np.array_equal(patch_medians(bright, x, y, k), naive)
