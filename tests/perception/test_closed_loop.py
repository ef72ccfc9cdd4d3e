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


# Above a retinal target the hand-off comes higher than the oracle's: within ~25 px of the tip a
# shadow tip seen from masks may be the end of the shaft's shadow coming out from under the needle
# (Features.needle_shadow_maybe_hidden), so the needle is not let nearer (~1.3 mm against the
# oracle's ~0.7 mm). The paper's own hand-off allows a 2σ_app gap: 2 mm at the flattest light.
MAX_RETINAL_HEIGHT_MM = 2.0


def _landed_close(s: Session, oracle: Session) -> bool:
    """Within 1.5× the oracle's xy error (+ 0.2 mm), and its depth error for a floating target;
    above a retinal target, at most MAX_RETINAL_HEIGHT_MM."""
    d, d_oracle = (x.state.needle_tip_mm - x.state.target_mm for x in (s, oracle))
    xy_ok = np.hypot(*d[:2]) < 1.5 * np.hypot(*d_oracle[:2]) + 0.2
    if s.state.target_type == "retinal":
        return bool(xy_ok and 0.0 < d[2] < MAX_RETINAL_HEIGHT_MM)
    return bool(xy_ok and abs(d[2]) < 1.5 * abs(d_oracle[2]) + 0.2)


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
