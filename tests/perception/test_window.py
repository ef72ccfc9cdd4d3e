"""The microscope's window: a deep shadow inside it is inside, the black beyond the rim is not."""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.window import window_mask


def test_window_holds_its_deep_shadows_and_ends_at_the_rim() -> None:
    img = np.zeros((1024, 1024, 3), np.uint8)
    cv2.circle(img, (512, 512), 450, (170, 70, 40), cv2.FILLED)
    cv2.rectangle(img, (600, 490), (1000, 530), (0, 0, 0), cv2.FILLED)  # a shadow as black as beyond
    w = window_mask(img)
    assert w[510, 800] and w[510, 940]  # the shadow is inside the window
    assert not w[510, 990] and not w[20, 20]  # beyond the rim
    yy, xx = np.mgrid[:1024, :1024]
    disc = (xx - 512) ** 2 + (yy - 512) ** 2 <= 450**2
    assert np.count_nonzero(w ^ disc) < 0.02 * disc.sum()  # the rim within a few px
    assert not window_mask(img, erode_px=10)[512, 955]
