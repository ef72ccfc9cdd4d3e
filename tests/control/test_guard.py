"""The retina guard: table-driven rules on hand-built frames, and what it does to whole episodes."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import app.control.guard as guard_module
from app.control import make_controller
from app.control.base import ControllerHooks, Decision, Filter
from app.control.config import ControllerConfig
from app.control.guard import MARGIN_MM, PRIOR_K_PX_PER_MM, RetinaGuard, SafetyModel
from app.control.joined_shadow import JoinedShadow
from app.eval.bench import episode_seeds
from app.eval.episode import run_episode
from app.perception.features import Features, line_through
from app.sim.state import NeedleCommand

CFG = ControllerConfig()
LIGHT = np.array([200.0, 500.0])
FLOOR_PX = PRIOR_K_PX_PER_MM * (CFG.needle_radius_mm + MARGIN_MM)  # the guard's floor without a gain


def frame(gap_px: float | None, across_px: float = 0.0, tip=(500.0, 500.0)) -> Features:
    """Needle tip ``tip`` pointing +x; its shadow ``gap_px`` beyond it on the light ray, ``across_px`` off it."""
    tip = np.array(tip)
    shadow = None if gap_px is None else tip + [gap_px, across_px]
    return Features(np.array([520.0, 500.0]), LIGHT, np.array([540.0, 500.0]), needle_tip_px=tip,
                    needle_line=line_through(tip - [100.0, 0.0], tip), needle_shadow_tip_px=shadow,
                    needle_shadow_line=None if shadow is None else line_through(shadow - [100.0, 0.0], shadow),
                    needle_trocar_px=tip - [400.0, 0.0])


class Scripted(ControllerHooks):
    """An inner controller that always asks for the same command (and may tell the guard a model)."""

    name = "scripted"

    def __init__(self, cmd: NeedleCommand, model: SafetyModel | None = None) -> None:
        self.cmd, self.model, self.sent = cmd, model, []

    def reset(self) -> None:
        self.sent = []

    def decide(self, f: Features) -> Decision:
        return Decision("insertion", "d", self.cmd, {}, "Inserting.")

    def notify_sent(self, cmd: NeedleCommand) -> None:
        self.sent.append(cmd)

    def safety_model(self, f: Features) -> SafetyModel | None:
        return self.model


def guarded(cmd: NeedleCommand, model: SafetyModel | None = None) -> RetinaGuard:
    return RetinaGuard(Scripted(cmd, model), CFG)


INSERT = NeedleCommand(0.167, 0.0, -0.2)
CASES = [
    # name, gap px, command, expected phase, expected (dr sign, dv sign)
    ("far above: passes", 60.0, INSERT, "insertion", (1, -1)),
    ("at the floor: backs off", 0.9 * FLOOR_PX, INSERT, "safety", (-1, 1)),
    ("at the floor, retracting: passes", 0.9 * FLOOR_PX, NeedleCommand(-0.1, 0.0, 0.1), "insertion", (-1, 1)),
    ("at the floor, turning only: passes", 0.9 * FLOOR_PX, NeedleCommand(0.0, 0.2, 0.0), "insertion", (0, 0)),
]


@pytest.mark.parametrize(("name", "gap", "cmd", "phase", "signs"), CASES, ids=[c[0] for c in CASES])
def test_guard_rules(name, gap, cmd, phase, signs):
    g = guarded(cmd)
    d = g.decide(frame(gap))
    assert d.phase == phase
    assert (np.sign(d.command.dr_mm), np.sign(d.command.dv_deg)) == signs
    if phase == "safety":
        assert "Retina guard" in d.explanation and d.numbers["guard_h_low_mm"] <= CFG.needle_radius_mm + MARGIN_MM
    assert g.inner.sent[-1] == d.command  # the inner controller learns what was really sent


def test_image_noise_raises_the_floor():
    # A gap that passes in a clean image is refused once the frames show noise across the light ray.
    gap = 1.5 * FLOOR_PX
    clean = guarded(INSERT)
    assert clean.decide(frame(gap)).command.dr_mm > 0
    noisy = guarded(INSERT)
    rng = np.random.default_rng(0)
    for _ in range(60):
        d = noisy.decide(frame(gap, across_px=float(rng.normal(0.0, 4.0))))
    assert noisy.noise.sigma_px > 2.0
    assert d.phase == "safety" and d.command.dr_mm < 0


def test_shadow_vanishing_near_the_floor_blocks_descents():
    g = guarded(INSERT)
    g.decide(frame(1.5 * FLOOR_PX))  # seen near the retina
    d = g.decide(frame(None))  # then gone
    assert d.command.dr_mm == 0.0 and d.command.dv_deg == 0.0
    assert "vanished" in d.explanation
    far = guarded(INSERT)
    far.decide(frame(20 * FLOOR_PX))
    assert far.decide(frame(None)).command.dr_mm > 0  # far above, a lost shadow is not a reason


def test_a_shadow_tip_that_may_be_under_the_needle_blocks_descents():
    # 28 px passes on its own (twice the floor); flagged, it may be where the shaft's shadow comes
    # out from under the needle, the tip's own shadow nearer, down to 0.
    assert guarded(INSERT).decide(frame(28.0)).command.dr_mm > 0
    g = guarded(INSERT)
    d = g.decide(replace(frame(28.0), needle_shadow_maybe_hidden=True))
    assert d.command.dr_mm == 0.0 and d.command.dv_deg == 0.0 and "under the needle" in d.explanation
    assert g.decide(frame(None)).command.dr_mm == 0.0  # and once it is gone, rule 3 holds
    up = guarded(NeedleCommand(-0.1, 0.0, 0.1))
    assert up.decide(replace(frame(28.0), needle_shadow_maybe_hidden=True)).command.dr_mm < 0
    # Far out (light and needle nearly in line, the needle covering much of the ray) it is no reason.
    far = guarded(INSERT)
    assert far.decide(replace(frame(20 * FLOOR_PX), needle_shadow_maybe_hidden=True)).command.dr_mm > 0


def test_no_descent_without_a_shadow_where_the_retina_is_too_dark_to_show_one():
    d = guarded(INSERT).decide(replace(frame(None), needle_tip_light_share=0.05))  # tip 20 px from the target
    assert d.command.dr_mm == 0.0 and d.command.dv_deg == 0.0 and "too dark" in d.explanation
    assert guarded(INSERT).decide(replace(frame(None), needle_tip_light_share=0.6)).command.dr_mm > 0  # lit
    far = replace(frame(None, tip=(100.0, 500.0)), needle_tip_light_share=0.05)  # 420 px from the target
    assert guarded(INSERT).decide(far).command.dr_mm > 0
    up = guarded(NeedleCommand(-0.1, 0.0, 0.1))
    assert up.decide(replace(frame(None), needle_tip_light_share=0.05)).command.dr_mm < 0  # backing off passes


def test_worst_case_step_is_shrunk_to_what_fits():
    # With a measured gain (20 px/mm) and a steep needle, a full step would cross the floor.
    model = SafetyModel(k_high_px_per_mm=20.0, descent_per_mm_high=0.9, lever_mm_high=15.0)
    g = guarded(NeedleCommand(0.167, 0.0, 0.0), model)
    d = g.decide(frame(9.0))  # 0.45 mm by the gain, 0.1 mm above the floor
    room = 9.0 / 20.0 - (CFG.needle_radius_mm + MARGIN_MM)
    assert 0 < d.command.dr_mm < 0.167
    assert d.command.dr_mm * 0.9 * 1.5 == pytest.approx(room, rel=1e-6)
    assert "shrinking the descent" in d.explanation


def test_a_gap_that_may_read_long_is_shortened_or_voids_the_measured_gain():
    model = SafetyModel(k_high_px_per_mm=20.0, descent_per_mm_high=0.9, lever_mm_high=15.0)
    cmd = NeedleCommand(0.167, 0.0, 0.0)
    # 9 px at a measured 20 px/mm: 0.1 mm of room. A gap that may read 0.8 px long leaves less.
    exact = guarded(cmd, model).decide(frame(9.0))
    slight = guarded(cmd, model).decide(replace(frame(9.0), gap_excess_px=0.8))
    assert 0 < slight.command.dr_mm < exact.command.dr_mm
    assert slight.numbers["guard_gap_excess_px"] == 0.8 and slight.numbers["guard_measured_gain"] == 1.0
    # 20 px passes by the measured gain (1 mm). From a perception whose gap may read 6 px long, the
    # measured gain is not used: the prior's 0.5 mm leaves room for a part of the step only.
    assert guarded(cmd, model).decide(frame(20.0)).command == cmd
    d = guarded(cmd, model).decide(replace(frame(20.0), gap_excess_px=6.0))
    assert 0 < d.command.dr_mm < cmd.dr_mm
    assert d.numbers["guard_measured_gain"] == 0.0 and d.numbers["guard_k_high_px_per_mm"] == PRIOR_K_PX_PER_MM
    # At the floor the backing-off explanation names the excess it allowed for.
    low = guarded(INSERT, model).decide(replace(frame(7.5), gap_excess_px=0.8))
    assert low.phase == "safety" and "too long as perceived" in low.explanation
    # The paper's σ_app rule (the prior) is not moved by it: the slack is built into the prior.
    assert guarded(INSERT).decide(replace(frame(1.2 * FLOOR_PX), gap_excess_px=6.0)).phase == "insertion"


def test_both_controllers_come_guarded():
    for name in ("paper", "eyels+"):
        ctl = make_controller(name)
        assert isinstance(ctl.guard, RetinaGuard) and ctl.name == name
        assert isinstance(ctl.part("joined_shadow"), JoinedShadow) and ctl.part("joined_shadow").inner is ctl.guard
    # The faithful "paper" keeps the guard: it is safety, not a part.
    assert make_controller("paper", parts="none").names == ("guard", "policy")


class _NoGuard(Filter):
    """The guard's place in the stack, passing every command (to compare against)."""

    part = "guard"

    def __init__(self, inner, config=None) -> None:
        super().__init__(inner)

    def decide(self, f: Features) -> Decision:
        return self.inner.decide(f)


@pytest.mark.parametrize("seed", episode_seeds(0, 3))
def test_guard_leaves_clean_paper_episodes_unchanged(seed, monkeypatch):
    guarded_rec = run_episode(seed, "paper", parts="all").record
    monkeypatch.setattr(guard_module, "RetinaGuard", _NoGuard)
    bare_rec = run_episode(seed, "paper", parts="all").record
    for key in ("outcome", "steps", "final_tip_mm", "min_clearance_mm"):
        assert guarded_rec[key] == bare_rec[key], key
