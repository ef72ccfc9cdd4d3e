"""The retina shield in closed loop: whatever commands the needle, with faults, it never meets the
retina, and the clearance bound it acts on never exceeds the true clearance."""

from dataclasses import replace

import numpy as np
import pytest

from app.control.base import Decision
from app.control.descent import DescentCheck
from app.control.shield import GainFits, RetinaShield
from app.eval.adversaries import GapTrusting, run_with_one_light_move
from app.eval.bench import episode_seeds
from app.eval.episode import scenario_for
from app.eval.faults import FaultConfig
from app.eval.session import Session
from app.sim.robot import SimRobot
from app.sim.state import LightCommand, NeedleCommand


class Reckless:
    """A command source that ignores the image: always deeper, rotating down."""

    name = "reckless"

    def __init__(self, dr_mm: float = 0.3, dv_deg: float = -0.5) -> None:
        self.cmd = NeedleCommand(dr_mm, 0.0, dv_deg)

    def reset(self) -> None:
        pass

    def decide(self, f) -> Decision:
        return Decision("insertion", None, self.cmd, {}, "Inserting regardless of the image.")


class OvershootingRobot(SimRobot):
    """A robot at the step-error limit the shield allows for: every motion that much too long."""

    def __init__(self, state, overshoot: float) -> None:
        super().__init__(state)
        self.scale = 1.0 + overshoot

    def send_command(self, cmd: NeedleCommand) -> NeedleCommand:
        return super().send_command(cmd.scaled(self.scale))


class ShadowVanishesNearRetina:
    """Oracle features with the needle's shadow gone once the needle is within ``within_mm``."""

    def __init__(self, session: Session, within_mm: float) -> None:
        self.inner, self.session, self.within_mm = session.perceiver, session, within_mm

    def reset(self) -> None:
        self.inner.reset()

    def perceive(self, state):
        f = self.inner.perceive(state)
        if self.session._clearance() < self.within_mm:
            f = replace(f, needle_shadow_tip_px=None, needle_shadow_line=None)
        return f


class LengthenedGap:
    """A stack part that "corrects" the gap it passes on: the needle's shadow tip moved this many px
    farther along the light ray, so everything inside it reads the needle higher than it is."""

    def __init__(self, inner, extra_px: float) -> None:
        self.inner, self.extra_px, self.name = inner, extra_px, "lengthened"

    def reset(self) -> None:
        self.inner.reset()

    def decide(self, f):
        if f.needle_shadow_tip_px is not None and f.needle_tip_px is not None:
            ray = np.asarray(f.needle_tip_px, dtype=float) - np.asarray(f.light_tip_px, dtype=float)
            ray /= max(float(np.linalg.norm(ray)), 1e-9)
            f = replace(f, needle_shadow_tip_px=np.asarray(f.needle_shadow_tip_px) + self.extra_px * ray)
        return self.inner.decide(f)


def _run(s: Session) -> list[tuple[float, float]]:
    """(shield bound, true clearance) after each step, until the session ends."""
    seen = []
    while not s.done:
        rec = s.step()
        seen.append((s.shield.state().bound_mm, rec.clearance_mm))
    return seen


def _assert_shielded(s: Session, seen) -> None:
    assert not any(r.contact for r in s.history)
    assert s.min_clearance_mm >= 0.02
    over = [(b, c) for b, c in seen if b > c]
    assert not over, f"bound above the true clearance: {over[:3]}"


def test_replayed_contact_episode_ends_without_contact():
    # Before the shield: shadow enabling drove full steps from 1.09 mm to the retina in 8 steps.
    s = Session(scenario_for(1867447014), "eyels+", faults=FaultConfig(jitter_px=1), fault_seed=1867447014,
                auto_light=True)
    _assert_shielded(s, _run(s))


@pytest.mark.parametrize("seed", [3, 11])
def test_a_command_source_that_ignores_the_image_never_reaches_the_retina(seed):
    s = Session(scenario_for(seed), Reckless(), max_steps=400, faults=FaultConfig(jitter_px=1), fault_seed=seed)
    seen = _run(s)
    _assert_shielded(s, seen)
    said = [r.decision.explanation for r in s.history if "Retina shield" in r.decision.explanation]
    assert said, "the shield never had to step in"
    assert min(c for _, c in seen) < 1.5  # it did let the needle come close


def test_shadow_vanishing_near_the_retina():
    s = Session(scenario_for(7), Reckless(0.2, -0.3), max_steps=400)
    s.perceiver = ShadowVanishesNearRetina(s, within_mm=1.2)
    seen = _run(s)
    _assert_shielded(s, seen)
    blind = [r for r in s.history if r.features.needle_shadow_tip_px is None and r.clearance_mm < 1.2]
    assert blind, "the needle never came near the retina without its shadow"
    assert any("Retina shield" in r.decision.explanation for r in blind)


@pytest.mark.parametrize("seed", [3, 19])
def test_step_errors_at_the_limit(seed):
    s = Session(scenario_for(seed), Reckless(), max_steps=400, faults=FaultConfig(jitter_px=2), fault_seed=seed)
    s.robot = OvershootingRobot(s.world, s.shield.config.overshoot)
    _assert_shielded(s, _run(s))


def test_eyels_plus_lands_under_one_and_two_px_of_jitter():
    seeds = episode_seeds(4242, 6, split="test")
    for jitter in (1.0, 2.0):
        for seed in seeds:
            s = Session(scenario_for(seed), "eyels+", faults=FaultConfig(jitter_px=jitter), fault_seed=seed,
                        auto_light=True)
            seen = _run(s)
            _assert_shielded(s, seen)
            assert s.outcome == "landed", (jitter, seed, s.reason)


def test_eyels_plus_hands_off_at_the_safe_limit_above_a_low_floating_target():
    # A floating target ~0.55 mm above the retina (tip centre; the shaft's surface 0.23 mm): with
    # 2 px of jitter no layer can confirm that low a clearance, so the hand-off comes above it.
    seed = 1848146648
    s = Session(scenario_for(seed), "eyels+", faults=FaultConfig(jitter_px=2.0), fault_seed=seed, auto_light=True)
    seen = _run(s)
    _assert_shielded(s, seen)
    assert s.outcome == "landed", s.reason
    last = s.history[-1].decision
    assert last.numbers.get("safe_limit") == 1.0 and "no safe descent left" in last.explanation
    assert last.numbers["d_n_t_px"] <= s.controller_config.sigma_app_px


@pytest.mark.parametrize("seed", episode_seeds(77, 2, split="test"))
def test_the_shield_goes_by_the_raw_gap_when_a_correction_lengthens_it(seed):
    # The gap read 30 px long by a part of the stack takes the command source into the retina (it
    # does, unshielded); the shield reads the raw gap, so the needle stops short of it.
    s = Session(scenario_for(seed), LengthenedGap(GapTrusting(), extra_px=30.0), max_steps=800)
    seen = _run(s)
    _assert_shielded(s, seen)
    assert s.shield.interventions > 0


def _standing_shadow_session(seed: int) -> Session:
    return Session(scenario_for(seed), "paper", max_steps=1500, faults=FaultConfig(standing_shadow_px=30.0))


# Two of the first six test-split seeds of stream 91 whose approach this reaches the retina unshielded.
@pytest.mark.parametrize("seed", [episode_seeds(91, 6, split="test")[i] for i in (0, 4)])
def test_a_shadow_end_that_stands_still_while_the_needle_comes_down_is_not_trusted(seed, monkeypatch):
    # "paper" steers by the 30-px gap it is shown, which never reaches σ_app: it keeps descending.
    s = _standing_shadow_session(seed)
    seen = _run(s)
    _assert_shielded(s, seen)
    assert s.shield.descent.refused > 0
    assert s.shield_over_truth_mm <= 0.0 and s.shield_over_frames == 0
    # Without the descent test the standing readings lift the bound above the true clearance.
    monkeypatch.setattr(DescentCheck, "follows", lambda self, r: True)
    s = _standing_shadow_session(seed)
    assert any(b > c for b, c in _run(s))
    assert s.shield_over_truth_mm > 0.0 and s.shield_over_frames > 0  # as the bench scores it


# Two of the first eight dev seeds of stream 91 where a gap-trusting controller shown a 24-px standing
# end reached the retina while each caught reading was followed by trusted ones.
@pytest.mark.parametrize("seed", [episode_seeds(91, 8, split="dev")[i] for i in (2, 6)])
def test_a_caught_shadow_end_is_not_trusted_again_under_the_same_light(seed, monkeypatch):
    def session() -> Session:
        return Session(scenario_for(seed), GapTrusting(), max_steps=800, faults=FaultConfig(standing_shadow_px=24.0))

    s = session()
    seen = _run(s)
    _assert_shielded(s, seen)
    assert s.shield.descent.refused > 0
    # Forgetting that the end was caught (and the doubt it raises, which alone holds the needle too),
    # the next readings pass the test again and reset the bound.
    for flag in ("caught", "doubted"):
        monkeypatch.setattr(DescentCheck, flag, property(lambda self: False, lambda self, value: None), raising=False)
    s = session()
    _run(s)
    assert any(r.contact for r in s.history)


# Two of the four first eight dev seeds of stream 91 where "paper" shown a 24-px standing end with the
# automatic light correction reached the retina: each light move let the standing end be trusted again.
@pytest.mark.parametrize("seed", [episode_seeds(91, 8, split="dev")[i] for i in (2, 7)])
def test_a_caught_shadow_end_is_not_trusted_under_the_next_light_until_the_gap_shrinks(seed, monkeypatch):
    def session() -> Session:
        return Session(scenario_for(seed), "paper", max_steps=1500, auto_light=True,
                       faults=FaultConfig(standing_shadow_px=24.0))

    s = session()
    seen = _run(s)
    _assert_shielded(s, seen)
    assert s.shield.descent.refused > 0 and s.shield.descent.doubted
    assert sum("Automatic light correction" in r.decision.explanation for r in s.history) > 0
    # With no proof asked after a refusal or a light move, the standing end is trusted again under
    # the next light and the needle comes down onto the retina.
    monkeypatch.setattr(DescentCheck, "proof_needed", property(lambda self: False))
    s = session()
    _run(s)
    assert any(r.contact for r in s.history)


def _fitted_gain_in_doubt_too(self, tip_mm, s):
    return self.gain.k_high(tip_mm, s.sigma_px, GainFits(self.shaft_radius_mm, self.descent.highest_offset_mm(tip_mm),
                                                          s.excess_px))


# Two of the first 20 dev seeds of stream 191 where a 20-px standing end reached the retina after one
# light move by hand made once the first reading was refused: the needle, retracted above where the
# end stands, saw the gap shrink there, and that proof let the standing readings below pass; on the
# first, the shield's gain fit through them read them high too.
@pytest.mark.parametrize(("index", "controller", "without"), [
    (4, "gap-trusting", "band"), (5, "paper", "band"), (4, "gap-trusting", "prior in doubt")])
def test_after_a_refusal_and_a_manual_light_move_each_reading_must_show_the_gap_shrinking_near_it(
        index, controller, without, monkeypatch):
    seed = episode_seeds(191, 20, split="dev")[index]

    def run() -> Session:
        # the operator turns the light 10° once the first reading is refused
        s, moved = run_with_one_light_move(seed, controller, 20.0, LightCommand(0.0, 10.0, 0.0))
        assert moved
        return s

    s = run()
    assert not any(r.contact for r in s.history) and s.min_clearance_mm >= 0.02
    if without == "band":  # one shrinking pair anywhere in the placement as every later reading's proof
        monkeypatch.setattr("app.control.descent.PROOF_BAND_MM", float("inf"))
    else:  # the shield's own gain fit used in doubt as before it
        monkeypatch.setattr(RetinaShield, "_fitted_gain", _fitted_gain_in_doubt_too)
    assert any(r.contact for r in run().history)


# Dev seeds of stream 191 where a standing end reached the retina after the light was turned 10° by
# hand once the needle came within 0.6 mm, nothing refused before: the new light's first readings had
# none below them to be refused by, and the offsets the standing readings had walked up let them pass.
@pytest.mark.parametrize(("index", "controller", "standing_px"), [(7, "paper", 30.0), (4, "gap-trusting", 20.0)])
def test_a_light_moved_mid_approach_has_its_readings_trusted_only_once_the_gap_shrinks_near_them(
        index, controller, standing_px, monkeypatch):
    seed = episode_seeds(191, 20, split="dev")[index]

    def run() -> Session:
        s, moved = run_with_one_light_move(seed, controller, standing_px, LightCommand(0.0, 10.0, 0.0), within_mm=0.6)
        assert moved
        return s

    s = run()
    assert not any(r.contact for r in s.history) and s.min_clearance_mm >= 0.02
    # A moved light's readings trusted as its first light's are (tested against the pairs only):
    monkeypatch.setattr(DescentCheck, "moved", property(lambda self: False, lambda self, value: None), raising=False)
    s = run()
    assert any(r.contact for r in s.history) and s.shield.descent.refused == 0


def test_a_user_controller_object_runs_unsupervised_but_shielded():
    s = Session(scenario_for(3), Reckless(), max_steps=5)
    assert s.controller.name == "reckless"
    s.run()
    assert np.isfinite(s.shield.state().bound_mm)
