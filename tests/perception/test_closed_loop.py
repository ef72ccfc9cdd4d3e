"""The closed loop on rendered images: every frame rendered, segmented and turned into features."""

from __future__ import annotations

import numpy as np
import pytest

from app.control.overlap import DARK_TIP_SHARE
from app.eval.bench import episode_seeds
from app.eval.episode import scenario_for
from app.eval.oracle import oracle_features
from app.eval.perceive import PERCEPTIONS, ScenePerceiver
from app.eval.session import Session
from app.perception.segmentation import OracleSegmenter
from app.sim import reset
from app.sim.render import render

MAX_STEPS = 1000  # the retina shield slows the last descent on images: classical 1826701614 lands at step 719


def _run(seed: int, perception: str) -> Session:
    s = Session(scenario_for(seed), "paper", perception, max_steps=MAX_STEPS)
    while not s.done:
        s.step()
    return s


def _yolo_run(seed: int) -> Session:
    """One episode as the pooled benchmark runs it: "paper" on yolo, automatic light, 1500 steps."""
    s = Session(scenario_for(seed), "paper", "yolo", max_steps=1500, auto_light=True)
    s.run()
    return s


def test_image_kinds_are_offered() -> None:
    assert {"oracle", "classical", "yolo", "oracle-masks"} <= set(PERCEPTIONS)
    with pytest.raises(ValueError, match="allowed"):
        ScenePerceiver("sonar")


def test_classical_perceiver_sees_what_the_oracle_sees() -> None:
    state = reset(scenario_for(episode_seeds(0, 1)[0]))
    p, o = ScenePerceiver("classical"), ScenePerceiver("oracle")
    f, g = p.perceive(state), o.perceive(state)
    assert p.image.last_image is not None  # it did render a frame
    assert set(p.image.timings_ms) >= {"segment", "features"}
    assert f.needle_visible and g.needle_visible
    assert np.linalg.norm(f.needle_tip_px - g.needle_tip_px) < 5.0
    assert np.allclose(f.target_px, g.target_px)  # operator-marked static points


def test_oracle_masks_perceiver_takes_features_from_the_renderers_masks() -> None:
    # The ceiling of any segmentation model: the frame is rendered and its features are taken from
    # masks as for classical and yolo, but the masks are the renderer's own.
    state = reset(scenario_for(episode_seeds(0, 1)[0]))
    p = ScenePerceiver("oracle-masks")
    f, g = p.perceive(state), oracle_features(state)
    frame = render(state)
    for name in ("needle", "needle_shadow"):
        assert np.array_equal(p.image.last_masks[name], frame.masks[name])
    assert not p.image.reused  # truth masks are never taken from another frame's
    assert f.gap_excess_px == OracleSegmenter.gap_excess_px > 0.0  # the features' own excess, declared
    assert f.needle_visible and np.linalg.norm(f.needle_tip_px - g.needle_tip_px) < 2.0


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


@pytest.mark.parametrize("perception", ["classical", "yolo", "oracle-masks"])
def test_closed_loop_on_images_never_touches_the_retina(perception: str) -> None:
    seeds = YOLO_SEEDS if perception == "yolo" else episode_seeds(0, 2)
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


def test_yolo_never_descends_blind_after_the_light_correction_gave_up() -> None:
    """yolo seed 319577159 (bench seed 5, episode 18) touched the retina: its tip's shadow fell in
    the dark rim of the light's cone, shadow enabling rotated down and inserted with no shadow
    ever seen. Now the dark retina asks for the light, and when the correction gives up with the
    shadow still unseen the needle stops for the operator, far above the retina."""
    seed = episode_seeds(5, 30)[18]
    s = _yolo_run(seed)
    phases = [r.decision.phase for r in s.history]
    assert not s.state.contact and s.min_clearance_mm > 1.0
    first = phases.index("light_correction")  # the controller's request, answered at once
    assert s.history[first].features.needle_tip_light_share < DARK_TIP_SHARE
    assert all(r.features.needle_shadow_tip_px is None for r in s.history[:first + 1])
    if s.outcome != "landed":
        assert (s.outcome, s.reason) == ("failed", "light_correction_needed")
        assert "gave up" in s.history[-1].decision.explanation


def test_yolo_lands_where_the_needle_shadow_meets_a_floating_targets_shadow() -> None:
    """yolo seed 1207456315 (bench seed 2, episode 21) cycled 2.8 mm above a floating target to the
    step limit: as the needle's shadow closed in on the target's, the dark target shadow just past
    its end read as the light stopping there, the shadow was refused, the drop-out taken for the
    shadow sliding under the tip, and the needle backed off, again and again. The marked target
    shadow is no cut (shadow_end.light_beyond_end), and the needle lands."""
    seed = episode_seeds(2, 30)[21]
    s = _yolo_run(seed)
    assert not s.state.contact
    assert s.outcome == "landed", (s.outcome, s.reason, len(s.history))
    assert s.history[-1].decision.situation == "e"  # the floating target's hand-off


def test_yolo_finds_a_needle_that_enters_the_view_as_a_stub_at_the_rim() -> None:
    """yolo seed 483628757 (bench seed 7, episode 7) was lost from its first frame: the needle shows
    only a stub at the window's rim, seen almost end-on, which the model misses. The classical
    thresholds find it where the model sees no needle (YoloSegmenter.needle_fallbacks), a stub on the
    rim is the needle (extract.rim_stub), and the needle lands."""
    seed = episode_seeds(7, 30)[7]
    s = _yolo_run(seed)
    assert not s.state.contact
    assert s.history[0].features.needle_visible
    assert s.outcome == "landed", (s.outcome, s.reason, len(s.history))


@pytest.mark.parametrize("perception", ["yolo", "oracle-masks"])
def test_a_needle_tip_at_the_rim_is_inserted_into_view_not_steered_out_of_it(perception: str) -> None:
    """Scenario seed 5 (the dashboard's --seed 5): the tip starts 0.8 px inside the window's rim.
    Steered by the stub's line (backwards, with true masks too), horizontal alignment took it out
    of view within 4 steps and the approach ended; inserted first, the needle stays in view."""
    s = Session(scenario_for(5), "paper", perception, max_steps=40)
    first = s.step()
    assert first.applied.dr_mm > 0.0 and "inside the view's rim" in first.decision.explanation
    for _ in range(35):
        rec = s.step()
        assert oracle_features(s.state).needle_tip_px is not None, f"tip out of view at step {len(s.history)}"
        assert rec.decision.phase != "perception_lost"
    assert s.history[-1].features.needle_rim_depth_px > 20.0
