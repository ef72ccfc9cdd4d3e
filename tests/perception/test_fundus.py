"""Image perception renders with the scenario's fundus photograph, as the dashboard does."""

from __future__ import annotations

import cv2
import numpy as np

from app.eval.bench import episode_seeds
from app.eval.episode import scenario_for
from app.eval.perceive import ScenePerceiver
from app.sim.render import Renderer
from app.sim.state import reset


def test_perceiver_renders_the_scenario_fundus(tmp_path) -> None:
    rng = np.random.default_rng(3)
    photo = rng.integers(0, 256, (128, 128, 3), dtype=np.uint8)
    path = tmp_path / "fundus.png"
    cv2.imwrite(str(path), photo)
    base = scenario_for(episode_seeds(0, 1)[0])
    with_photo = reset(base.model_copy(update={"fundus_path": str(path)}))
    p = ScenePerceiver("classical")
    p.perceive(with_photo)
    seen = p.image.last_image
    photo_render = Renderer(fundus_path=str(path)).render(with_photo).image
    procedural = Renderer().render(reset(base)).image
    assert np.array_equal(seen, photo_render)
    assert np.abs(seen.astype(int) - procedural).mean() > 2.0  # the photo did change the image
