"""The closed loop on rendered images: every frame rendered, segmented and turned into features."""

from __future__ import annotations

import numpy as np
import pytest

from app.eval.bench import episode_seeds
from app.eval.episode import scenario_for
from app.eval.session import Session
from app.perception.pipeline import PERCEPTIONS, Perceiver
from app.sim import reset

MAX_STEPS = 700


def _run(seed: int, perception: str) -> Session:
    s = Session(scenario_for(seed), "paper", perception, max_steps=MAX_STEPS)
    while not s.done:
        s.step()
    return s


def test_image_kinds_are_offered() -> None:
    assert {"oracle", "classical", "yolo"} <= set(PERCEPTIONS)
    with pytest.raises(ValueError, match="allowed"):
        Perceiver("sonar")


def test_classical_perceiver_sees_what_the_oracle_sees() -> None:
    state = reset(scenario_for(episode_seeds(0, 1)[0]))
    p, o = Perceiver("classical"), Perceiver("oracle")
    f, g = p.perceive(state), o.perceive(state)
    assert p.image.last_frame is not None  # it did render a frame
    assert set(p.image.timings_ms) >= {"render", "segment", "features"}
    assert f.needle_visible and g.needle_visible
    assert np.linalg.norm(f.needle_tip_px - g.needle_tip_px) < 5.0
    assert np.allclose(f.target_px, g.target_px)  # operator-marked static points


# yolo: the two seeds whose episodes once touched the retina: 1826701614 (the light probe's tip was
# steered as the needle's; it then landed 1.59 mm off until the masks were refined on the image's
# pixels) and 579362555 (coarse masks put the shadow tip too far beyond the needle tip).
YOLO_SEEDS = [episode_seeds(0, 1)[0], episode_seeds(0, 4)[3]]


def _landed_close(s: Session, oracle: Session) -> bool:
    err_mm = np.linalg.norm(s.state.needle_tip_mm - s.state.target_mm)
    oracle_err_mm = np.linalg.norm(oracle.state.needle_tip_mm - oracle.state.target_mm)
    return bool(err_mm < 1.5 * oracle_err_mm + 0.2)


@pytest.mark.parametrize("perception", ["classical", "yolo"])
def test_closed_loop_on_images_never_touches_the_retina(perception: str) -> None:
    seeds = episode_seeds(0, 2) if perception == "classical" else YOLO_SEEDS
    landed = 0
    for seed in seeds:
        oracle = _run(seed, "oracle")
        s = _run(seed, perception)
        assert s.perceiver.image is not None and s.perceiver.image.kind == perception
        assert not s.state.contact, f"seed {seed}: retina contact with {perception} perception"
        if s.outcome == "landed" and oracle.outcome == "landed":
            landed += 1
            assert _landed_close(s, oracle), f"seed {seed}: landed too far from the target with {perception}"
    assert landed >= 1
