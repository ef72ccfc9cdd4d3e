"""The paper's decision rules, one hand-built image per situation of its Fig. case_analysis."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from app.control import ControllerConfig, make_controller
from app.perception.features import Features, Line2D

LIGHT = np.array([100.0, 500.0])
TARGET = np.array([500.0, 500.0])
TROCAR = np.array([900.0, 100.0])


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def frame(
    d_n_t: float = 200.0,
    heading_deg: float = 0.0,
    esp_x: float | None = None,
    shadow_tip: tuple[float, float] | None = None,
    target_type: str = "floating",
    ts_x: float = 700.0,
    beyond: bool = False,
    trocar: bool = True,
    shadow_dir=(0.0, 1.0),
) -> Features:
    """A needle coming from the upper right toward the target (headings in degrees, y up = CCW).

    The needle shadow's predicted line runs along ``shadow_dir`` (vertical by default) through
    (esp_x, 500), so it crosses the horizontal light→target line at distance ``esp_x − 100`` from
    the light; its tip is ``shadow_tip`` (default 60 px above that crossing). ``esp_x=None``: no
    needle shadow in view.
    """
    to_t = _unit(TARGET - TROCAR)
    a = math.radians(heading_deg)  # rotate the needle's direction by +a counter-clockwise (y up)
    c, s = math.cos(a), math.sin(a)
    direction = np.array([c * to_t[0] + s * to_t[1], -s * to_t[0] + c * to_t[1]])
    dist = np.linalg.norm(TARGET - TROCAR) + (d_n_t if beyond else -d_n_t)
    tip = TROCAR + dist * direction
    s_tip = s_line = None
    if esp_x is not None:
        sd = _unit(shadow_dir)
        s_tip = np.array(shadow_tip) if shadow_tip is not None else np.array([esp_x, 500.0]) - 60.0 * sd
        s_line = Line2D(np.array([esp_x, 500.0]), sd)
    ts = TARGET if target_type == "retinal" else np.array([ts_x, 500.0])
    return Features(
        target_px=TARGET, light_tip_px=LIGHT, target_shadow_px=ts, needle_tip_px=tip,
        needle_line=Line2D(tip, direction), needle_shadow_tip_px=s_tip, needle_shadow_line=s_line,
        needle_trocar_px=TROCAR if trocar else None, target_type=target_type,
    )


def tip_of(**kw) -> np.ndarray:
    return frame(**kw).needle_tip_px


def decide(f: Features, config: ControllerConfig | None = None):
    return make_controller("paper", config).decide(f)


# situation, features, expected phase, expected sign of (dr, dh, dv)
CASES = [
    ("a far: insert", frame(d_n_t=200.0), "shadow_enabling", "a", (1, 0, 0)),
    ("a close: rotate down", frame(d_n_t=80.0), "shadow_enabling", "a", (0, 0, -1)),
    ("b: trajectory below → up", frame(d_n_t=80.0, esp_x=650.0), "shadow_alignment", "b", (0, 0, 1)),
    ("c: trajectory above → down", frame(d_n_t=80.0, esp_x=750.0), "shadow_alignment", "c", (0, 0, -1)),
    ("d: aligned, behind → insert", frame(d_n_t=80.0, esp_x=705.0), "insertion", "d", (1, 0, 0)),
    ("d: aligned, beyond → retract", frame(d_n_t=60.0, esp_x=705.0, beyond=True), "insertion", "d", (-1, 0, 0)),
    ("e: floating reached", frame(d_n_t=5.0, esp_x=700.0, shadow_tip=(700.0, 490.0)), "landed", "e", (0, 0, 0)),
]


@pytest.mark.parametrize(("name", "features", "phase", "situation", "signs"), CASES, ids=[c[0] for c in CASES])
def test_situations(name, features, phase, situation, signs):
    d = decide(features)
    assert (d.phase, d.situation) == (phase, situation), d.explanation
    got = tuple(int(np.sign(round(v, 9))) for v in (d.command.dr_mm, d.command.dh_deg, d.command.dv_deg))
    assert got == signs
    assert d.explanation and d.numbers["d_n_t_px"] == pytest.approx(features_d_n_t(features))


def features_d_n_t(f: Features) -> float:
    return float(np.linalg.norm(f.needle_tip_px - f.target_px))


def test_e_needs_the_shadow_on_the_target_shadow_too():
    f = frame(d_n_t=5.0, esp_x=760.0, shadow_tip=(760.0, 490.0))  # tip on target, shadow 60 px off
    d = decide(f)
    assert d.phase != "landed" and not d.done


def test_f_retinal_target_lands_even_with_tip_and_shadow_together():
    # Tip 5 px from a retinal target, its shadow 8 px from it: line 3 (iOCT) beats the safety rule.
    tip = TARGET + np.array([3.0, -4.0])
    shadow = TARGET + np.array([-8.0, 0.0])
    f = Features(target_px=TARGET, light_tip_px=LIGHT, target_shadow_px=TARGET, needle_tip_px=tip,
                 needle_line=Line2D(tip, _unit(TARGET - TROCAR)), needle_shadow_tip_px=shadow,
                 needle_shadow_line=Line2D(shadow, _unit([1.0, 2.0])), needle_trocar_px=TROCAR,
                 target_type="retinal")
    d = decide(f)
    assert (d.phase, d.situation, d.done) == ("landed", "f", True)
    assert d.command.is_zero()


def test_safety_has_priority_over_every_motion():
    # Misaligned heading, far from the target, trajectory below: safety still comes first.
    tip = tip_of(d_n_t=200.0, heading_deg=10.0)
    f = frame(d_n_t=200.0, heading_deg=10.0, esp_x=650.0, shadow_tip=(tip[0] + 6.0, tip[1] + 8.0))
    d = decide(f)
    assert (d.phase, d.situation) == ("safety", "safety")
    cfg = ControllerConfig()
    assert d.command.dr_mm == -cfg.step_r_mm and d.command.dv_deg == cfg.step_v_deg and d.command.dh_deg == 0


def test_a_shadow_tip_that_may_be_under_the_needle_counts_as_met_unless_it_lands():
    # The tip 20 px before the target, its shadow 22 px beyond it: no safety on the gap alone, so
    # the paper inserts. Flagged (the tip's shadow may be under the needle, the end seen where the
    # shaft's shadow comes out) it retracts and rotates up, and says why.
    tip = tip_of(d_n_t=20.0)
    f = frame(d_n_t=20.0, esp_x=705.0, shadow_tip=(tip[0] + 22.0, tip[1]))
    assert decide(f).phase == "insertion"
    d = decide(replace(f, needle_shadow_maybe_hidden=True))
    assert (d.phase, d.situation) == ("safety", "safety") and d.command.dr_mm < 0 < d.command.dv_deg
    assert "under the needle" in d.explanation and "22.0 px" in d.explanation
    # The hand-off still comes first: the true gap can only be shorter, the tip only lower.
    t = TARGET + np.array([4.0, -3.0])
    landing = Features(target_px=TARGET, light_tip_px=LIGHT, target_shadow_px=TARGET, needle_tip_px=t,
                       needle_line=Line2D(t, _unit(TARGET - TROCAR)), needle_shadow_tip_px=TARGET + [12.0, 0.0],
                       needle_shadow_line=Line2D(TARGET + [12.0, 0.0], _unit([1.0, 2.0])), needle_trocar_px=TROCAR,
                       target_type="retinal", needle_shadow_maybe_hidden=True)
    assert decide(landing).phase == "landed"
    # Far out, a flag means light and needle nearly in line, not the retina: no reason to retract.
    far = frame(d_n_t=200.0, esp_x=705.0, shadow_tip=(tip_of(d_n_t=200.0)[0] + 80.0, tip_of(d_n_t=200.0)[1]))
    assert decide(replace(far, needle_shadow_maybe_hidden=True)).phase == decide(far).phase != "safety"


@pytest.mark.parametrize(("heading_deg", "sign"), [(6.0, -1), (-6.0, 1)])
def test_angle_based_alignment_turns_toward_the_target(heading_deg, sign):
    # Needle turned CCW of the target: turn clockwise (−ΔH), and vice versa.
    d = decide(frame(d_n_t=200.0, heading_deg=heading_deg))
    assert d.phase == "horizontal_alignment"
    assert np.sign(d.command.dh_deg) == sign and d.command.dr_mm == 0 and d.command.dv_deg == 0


def test_angle_within_threshold_is_left_alone_far_but_not_close():
    far = decide(frame(d_n_t=200.0, heading_deg=2.0))  # 2° < σ_align^ang = 3°
    assert far.phase != "horizontal_alignment"
    close = decide(frame(d_n_t=90.0, heading_deg=2.0))  # 2° at the target is several px off the line
    assert close.phase == "horizontal_alignment" and close.command.dh_deg < 0


def test_before_a_trocar_estimate_a_small_turn_is_made():
    ctl = make_controller("paper")
    d1 = ctl.decide(frame(d_n_t=200.0, heading_deg=0.01, trocar=False))
    d2 = ctl.decide(frame(d_n_t=200.0, heading_deg=-0.01, trocar=False))
    assert d1.phase == d2.phase == "horizontal_alignment"
    assert abs(d1.command.dh_deg) == ControllerConfig().step_h_deg
    assert d1.command.dh_deg == d2.command.dh_deg  # keeps turning one way so the lines spread


def test_collinear_light_and_shadow_needs_light_correction():
    f = frame(d_n_t=80.0, esp_x=705.0, shadow_dir=(1.0, 0.001))  # shadow line along light→target
    d = decide(f)
    assert d.phase == "light_correction_needed" and d.command.is_zero() and not d.done


def test_unlit_target_shadow_needs_light_correction():
    from dataclasses import replace

    d = decide(replace(frame(d_n_t=80.0, esp_x=705.0), target_shadow_px=None))
    assert d.phase == "light_correction_needed" and d.command.is_zero()


def test_no_needle_stops():
    from dataclasses import replace

    d = decide(replace(frame(), needle_tip_px=None, needle_line=None))
    assert d.phase == "no_needle" and d.done and d.command.is_zero()


def test_steps_follow_the_config():
    cfg = ControllerConfig(step_r_mm=0.01, step_v_deg=0.05, step_h_deg=0.05)
    assert decide(frame(d_n_t=200.0), cfg).command.dr_mm == 0.01
    assert decide(frame(d_n_t=80.0, esp_x=750.0), cfg).command.dv_deg == -0.05
    assert decide(frame(d_n_t=200.0, heading_deg=6.0), cfg).command.dh_deg == -0.05


def test_an_angle_correction_minimises_the_angle_not_just_enters_the_band():
    # Paper, Horizontal Alignment: "minimizing the intersection angle ... within σ_align^ang".
    ctl = make_controller("paper")
    assert ctl.decide(frame(d_n_t=200.0, heading_deg=4.0)).phase == "horizontal_alignment"  # out of the band
    inside = ctl.decide(frame(d_n_t=200.0, heading_deg=2.0))  # in the band, but the correction goes on
    assert inside.phase == "horizontal_alignment" and inside.command.dh_deg < 0
    assert ctl.decide(frame(d_n_t=200.0, heading_deg=0.05)).phase != "horizontal_alignment"  # minimised
    assert ctl.decide(frame(d_n_t=200.0, heading_deg=2.0)).phase != "horizontal_alignment"  # no new one


def test_an_angle_correction_stops_where_the_angle_changes_sign():
    ctl = make_controller("paper")
    assert ctl.decide(frame(d_n_t=200.0, heading_deg=-4.0)).command.dh_deg > 0
    assert ctl.decide(frame(d_n_t=200.0, heading_deg=0.15)).phase != "horizontal_alignment"  # passed 0


@pytest.mark.parametrize("seed", [2134656235, 1835401190])
def test_stuck_seeds_of_the_angle_band_edge_now_land(seed):
    # Both approached 2.9° off at the trocar (~50 px beside the target), were held by the safety
    # rule just outside σ_close and cycled for 3000 steps (eyels bench --n 1926 --seed 0).
    from app.eval.episode import run_episode

    rec = run_episode(seed, "paper", max_steps=1500, parts="all").record  # the part angle_minimising
    assert rec["outcome"] == "landed" and not rec["contact"] and rec["min_clearance_mm"] > 0.1


def test_a_shadow_that_stays_under_the_needle_asks_for_the_light():
    # The shadow vanished 10 px from the tip: taken as met, the needle backs away. Where it has
    # not come out after MAX_INFERRED_FRAMES back-offs, it was not the tip's: ask for the light.
    from app.control.paper import MAX_INFERRED_FRAMES

    c = make_controller("paper", ControllerConfig())
    tip = tip_of(d_n_t=150.0)
    assert c.decide(frame(d_n_t=150.0, esp_x=705.0, shadow_tip=(tip[0] + 10.0, tip[1]))).phase == "safety"
    gone = frame(d_n_t=150.0)
    phases = [c.decide(gone).phase for _ in range(MAX_INFERRED_FRAMES + 2)]
    assert phases[:MAX_INFERRED_FRAMES] == ["safety"] * MAX_INFERRED_FRAMES
    assert phases[MAX_INFERRED_FRAMES:] == ["light_correction_needed"] * 2
    assert "has not come out" in c.decide(gone).explanation
    # Seen again (the light moved), the rules go on, and the count starts over.
    assert c.decide(frame(d_n_t=150.0, esp_x=705.0, shadow_tip=(tip[0] + 12.0, tip[1]))).phase == "safety"
    assert c.decide(gone).phase == "safety"


@pytest.mark.parametrize(("d_n_t", "share", "forgotten"), [
    (150.0, 0.05, True),  # far from the target, in the dark: a phantom, forgotten
    (150.0, 0.6, False),  # lit: a real shadow stays under the needle, ask for the light
    (80.0, 0.05, False),  # near the target: the "dark" case asks for the light
])
def test_a_vanished_shadow_far_from_the_target_in_the_dark_is_forgotten(d_n_t, share, forgotten):
    # yolo seed 708591124 (traced: a one-frame false shadow mask on the tip, 6 mm above the retina,
    # in the dark) and five more like it: the back-offs ended in a light request no light move
    # could answer.
    from app.control.paper import MAX_INFERRED_FRAMES, PHANTOM_WHY, PaperController

    c = PaperController()  # the rules alone: the retina guard holds descents a while after a loss
    tip = tip_of(d_n_t=d_n_t)
    seen = replace(frame(d_n_t=d_n_t, esp_x=705.0, shadow_tip=(tip[0] + 1.0, tip[1])), needle_tip_light_share=share)
    assert c.decide(seen).phase == "safety"
    gone = replace(frame(d_n_t=d_n_t), needle_tip_light_share=share)
    assert [c.decide(gone).phase for _ in range(MAX_INFERRED_FRAMES)] == ["safety"] * MAX_INFERRED_FRAMES
    d = c.decide(gone)
    if not forgotten:
        assert d.phase == "light_correction_needed"
        return
    assert d.phase == "shadow_enabling" and d.command.dr_mm > 0 and d.explanation.startswith(PHANTOM_WHY)
    nxt = c.decide(gone)  # forgotten for good: no retreat, no note
    assert nxt.phase == "shadow_enabling" and not nxt.explanation.startswith(PHANTOM_WHY)


def _cycle_frames(d_n_t: float, gaps_px=(10.0, 12.0)) -> list[Features]:
    """Frames with the shadow ``gaps_px`` from the tip, ``d_n_t`` px from a retinal target."""
    tip = tip_of(d_n_t=d_n_t, target_type="retinal")
    toward = _unit(TARGET - tip)
    return [frame(d_n_t=d_n_t, target_type="retinal", esp_x=705.0, shadow_tip=tuple(tip + g * toward))
            for g in gaps_px]


def _held_in_a_cycle(d_n_t: float, max_frames: int = 200, controller=None):
    """A "paper" (fresh unless given) fed in turn two frames that the safety rule holds (the shadow
    10 or 12 px from the tip) until it stops, or ``max_frames``: its decisions, and it."""
    from app.control.paper import PaperController

    c = controller or PaperController()
    frames = _cycle_frames(d_n_t)
    decisions = []
    for i in range(max_frames):
        decisions.append(c.decide(frames[i % 2]))
        if decisions[-1].done:
            break
    return decisions, c


def _all_tuning_spent(cycle: list[Features]):
    """A fresh "paper" fed the two frames of ``cycle`` in turn until every tuning is spent (the
    widest hand-off, inserting while rotating), none of them stopping it."""
    from app.control.paper import LAST_HANDOFF_SCALE, PaperController

    c = PaperController()
    spent = 0
    while not (c.handoff_scale == LAST_HANDOFF_SCALE and c.insert_while_rotating):
        assert not c.decide(cycle[spent % 2]).done
        spent += 1
    return c


def test_a_cycle_that_outlasts_every_tuning_widens_the_hand_off_to_the_model_tests_sigma():
    # yolo seed 669652943: held by the safety rule with the tip 33.7 px from the target, the step
    # tuning, a hand-off of 2 σ_app (30 px) and inserting while rotating all left it in one cycle.
    from app.control.paper import LAST_HANDOFF_SCALE, MAX_HANDOFF_SCALE

    (*held, last), c = _held_in_a_cycle(40.0)
    assert {d.phase for d in held} == {"safety"}
    assert last.phase == "landed" and c.insert_while_rotating
    assert c.handoff_scale == LAST_HANDOFF_SCALE > MAX_HANDOFF_SCALE
    assert "widened from σ_app = 15.0 px" in last.explanation and "45.0 px" in last.explanation
    # Within 2 σ_app it lands before any of that: the paper's tuning as it was.
    (*_, last), c = _held_in_a_cycle(25.0)
    assert last.phase == "landed"
    assert c.handoff_scale <= MAX_HANDOFF_SCALE and not c.insert_while_rotating


def test_a_cycle_that_outlasts_the_widest_hand_off_stops_for_the_surgeon():
    # yolo seeds 1440696407, 1923481260, 1927747983: at the widest hand-off, safety and shadow
    # alignment undid each other's step, 45-62 px from the target, until the 1500th step.
    from app.control.paper import STUCK_PERIODS

    c = _all_tuning_spent(_cycle_frames(60.0))
    # From there, one frame that is not the cycle's starts the count again.
    held, c = _held_in_a_cycle(60.0, 2 * STUCK_PERIODS - 1, controller=c)
    assert not held[-1].done
    c.decide(_cycle_frames(60.0, (11.0,))[0])
    held, c = _held_in_a_cycle(60.0, 4 * STUCK_PERIODS, controller=c)
    *going, last = held
    assert {d.phase for d in going} == {"safety"} and len(going) >= 2 * STUCK_PERIODS - 1
    assert last.phase == "stuck" and last.done and last.command.is_zero()
    assert any(f"read {a} and {b} px" in last.explanation for a, b in (("10.0", "12.0"), ("12.0", "10.0")))
    assert "60 px from the target" in last.explanation
    assert "stopping for the surgeon" in last.explanation


def test_a_cycle_with_the_shadow_gone_at_one_pose_stops_for_the_surgeon_too():
    # yolo seed 1927747983: at one pose the shadow read 42.9 px from the tip, at the other it was
    # gone (taken as under the tip: safety), the tip at one pixel, for its last 400 steps.
    from app.control.paper import STUCK_PERIODS

    seen = _cycle_frames(60.0)
    c = _all_tuning_spent(seen)
    gone = replace(seen[0], needle_shadow_tip_px=None, needle_shadow_line=None)
    cycle = [seen[0], gone]
    decisions = []
    for i in range(4 * STUCK_PERIODS):
        decisions.append(c.decide(cycle[i % 2]))
        if decisions[-1].done:
            break
    *going, last = decisions
    assert "safety" in {d.phase for d in going} and len(going) >= 2 * STUCK_PERIODS - 1
    assert last.phase == "stuck" and last.done
    assert "read 10.0 px from the tip at one and was gone at the other" in last.explanation


def _hover_frames(n: int, seed: int = 0) -> list[Features]:
    """``n`` frames of a tip held 10 px from a retinal target with its shadow read 17.5–18.5 px from
    the target, wandering round it (no frame repeats): outside the hand-off, outside safety."""
    rng = np.random.default_rng(seed)
    frames = []
    for k in range(n):
        a = math.radians(60.0 + 0.1 * k)  # below the target (image y down), ~26 px from the tip
        r = 18.0 + rng.uniform(-0.5, 0.5)
        frames.append(frame(d_n_t=10.0, target_type="retinal", esp_x=500.0,
                            shadow_tip=(500.0 + r * math.cos(a), 500.0 + r * math.sin(a))))
    return frames


def test_a_hover_that_repeats_no_frame_still_tunes_and_lands_on_a_wider_hand_off():
    from app.control.paper import MIN_STEP_SCALE, STALL_FRAMES, PaperController

    c = PaperController()
    decisions = []
    for f in _hover_frames(6 * STALL_FRAMES):
        assert math.hypot(*(f.needle_shadow_tip_px - f.needle_tip_px)) > c.config.sigma_app_px
        decisions.append(c.decide(f))
        if len(decisions) == STALL_FRAMES - 1:
            assert c.step_scale == 1.0  # not before STALL_FRAMES frames without coming nearer
        if len(decisions) == STALL_FRAMES + 1:
            assert c.step_scale == 0.5
        if decisions[-1].done:
            break
    last = decisions[-1]
    assert last.phase == "landed" and "widened from σ_app = 15.0 px" in last.explanation
    # Four halvings to the finest step first, then one widening (15 → 18.75 px) is enough.
    assert c.step_scale == MIN_STEP_SCALE and c.handoff_scale == 1.25
    assert 5 * STALL_FRAMES <= len(decisions) <= 5 * STALL_FRAMES + 5


def test_without_hover_tuning_a_hover_that_repeats_no_frame_is_not_tuned():
    from app.control.paper import STALL_FRAMES, PaperController
    from app.control.parts import ALL

    c = PaperController(parts=ALL - {"hover_tuning"})
    assert not any(c.decide(f).done for f in _hover_frames(6 * STALL_FRAMES))
    assert c.step_scale == 1.0 and c.handoff_scale == 1.0


def test_a_hover_that_keeps_coming_nearer_is_not_tuned():
    from app.control.paper import STALL_FRAMES, PaperController

    c = PaperController()
    for i in range(3 * STALL_FRAMES):  # the shadow read 0.05 px nearer the target every frame
        c.decide(frame(d_n_t=10.0, target_type="retinal", esp_x=500.0,
                       shadow_tip=tuple(TARGET + (40.0 - 0.05 * i) * np.array([0.0, 1.0]))))
    assert c.step_scale == 1.0 and c.handoff_scale == 1.0


def test_a_step_halved_far_from_the_target_doubles_back_as_the_hand_off_nears():
    from app.control.paper import MIN_STEP_SCALE, RECOVER_GAIN_PX, PaperController

    c = PaperController()
    up, down = frame(d_n_t=250.0, esp_x=650.0), frame(d_n_t=250.0, esp_x=750.0)  # rotating up, then down
    i = 0
    while c.handoff_scale < 2.0:  # an exact two-frame cycle: the finest step, then the widened hand-off
        c.decide((up, down)[i % 2])
        i += 1
    assert c.step_scale == MIN_STEP_SCALE
    scales = []
    for k in range(200):  # aligned and inserting: tip and shadow 1 px nearer the target each frame
        d = c.decide(frame(d_n_t=250.0 - k, esp_x=705.0, shadow_tip=(705.0, 440.0)))
        scales.append(c.step_scale)
        if c.step_scale == 1.0:
            break
    assert c.step_scale == 1.0 and c.handoff_scale == 1.0 and not c.insert_while_rotating
    assert d.command.dr_mm == pytest.approx(c.config.step_r_mm)  # the full step again
    # One doubling per RECOVER_GAIN_PX the hand-off's larger distance came nearer (four of them).
    assert sorted(set(scales)) == [MIN_STEP_SCALE, 0.125, 0.25, 0.5, 1.0]
    assert len(scales) >= 4 * RECOVER_GAIN_PX
