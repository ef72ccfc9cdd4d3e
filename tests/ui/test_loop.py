import threading
import time

import pytest

from app.config import ScenarioConfig
from app.control.base import Decision
from app.errors import UserError
from app.eval.session import Session
from app.sim.state import LightCommand, NeedleCommand
from app.ui.loop import LIGHT_NEEDED, SessionLoop
from app.ui.targets import lifted_target, retina_point_of


def make_loop(speed: float = 200.0) -> SessionLoop:
    return SessionLoop(Session(ScenarioConfig(), stop_on_light_correction=False), steps_per_s=speed)


def test_step_once_steps_and_tells_listeners():
    loop = make_loop()
    heard = []
    loop.subscribe(heard.append)
    loop.step_once()
    loop.step_once()
    assert len(loop.session.history) == 2 and heard == ["step", "step"]


def test_stop_halts_autorun_at_once():
    loop = make_loop(speed=100.0)
    assert loop.run()
    deadline = time.monotonic() + 5
    while len(loop.session.history) < 5 and time.monotonic() < deadline:
        time.sleep(0.01)
    loop.stop()
    n = len(loop.session.history)
    assert not loop.running and loop.stopped
    time.sleep(0.2)  # 20 steps' worth at this speed
    assert len(loop.session.history) == n
    loop.join(1.0)


def test_stop_then_run_at_once_leaves_one_autorun_thread_at_the_set_speed():
    # The first run's thread sleeps out its step's share of a second while STOP and Run come; it
    # must not go on stepping beside the new one (twice the set speed).
    loop = make_loop(speed=10.0)
    assert loop.run()
    time.sleep(0.05)  # inside its first step's 0.1 s
    loop.stop()
    assert loop.run()
    time.sleep(0.3)  # the first thread has woken by now
    try:
        alive = [t for t in threading.enumerate() if t.name == "eyels-autorun" and t.is_alive()]
        assert len(alive) == 1
        n = len(loop.session.history)
        time.sleep(1.0)
        assert len(loop.session.history) - n <= 12  # 10 steps/s, and some slack for the clock
    finally:
        loop.stop()
        loop.join(1.0)


def test_the_latency_line_times_perceive_for_image_perception_too():
    loop = make_loop()
    loop.step_once()
    assert loop.times.median_ms("perceive") is not None and loop.times.median_ms("decide") is not None
    oracle_ms = loop.times.median_ms("perceive")
    loop.set_perception("classical")  # an image perception: the session calls its perceive_image
    loop.step_once()
    loop.step_once()
    assert loop.times.median_ms("perceive") > max(1.0, 10 * oracle_ms)  # the median of 3: a classical one
    fresh = SessionLoop(Session(ScenarioConfig(), perception="classical", stop_on_light_correction=False))
    fresh.step_once()
    assert fresh.times.median_ms("perceive") is not None


def test_step_is_refused_while_autorun_is_on():
    loop = make_loop(speed=5.0)
    loop.run()
    try:
        with pytest.raises(UserError, match="pause"):
            loop.step_once()
    finally:
        loop.stop()


def test_speed_outside_the_range_is_refused():
    loop = make_loop()
    with pytest.raises(UserError, match="steps_per_s"):
        loop.steps_per_s = 0.0
    assert loop.steps_per_s == 200.0


def test_the_light_never_goes_below_the_target():
    loop = make_loop()
    loop.set_target(lifted_target(retina_point_of(loop.session.state), 6.0, 12.0, 0.25))
    before = loop.session.state
    assert before.light_tip_mm[2] > before.target_mm[2]
    result = loop.move_light(LightCommand(dr_mm=8.0))  # deeper along its axis, past the target's depth
    assert result.clipped == "light must stay above the target"
    assert loop.session.state.light == before.light
    ok = loop.move_light(LightCommand(dr_mm=1.0))  # a small move that stays above is applied
    assert ok.clipped is None and loop.session.state.light.r_mm == before.light.r_mm + 1.0


def test_run_until_done_lands_the_default_scenario():
    loop = make_loop()
    assert loop.run_until_done() == "landed"
    assert not loop.run()  # nothing left to run


def test_reset_starts_a_fresh_episode():
    loop = make_loop()
    loop.step_once()
    heard = []
    loop.subscribe(heard.append)
    loop.reset()
    assert loop.session.history == [] and "reset" in heard


def test_autorun_pauses_when_the_controller_asks_for_the_light():
    loop = make_loop(speed=1000.0)
    asked = []

    class AsksForLight:
        name = "asks-for-light"

        def reset(self):
            pass

        def decide(self, features):
            asked.append(features)
            return Decision(LIGHT_NEEDED, None, NeedleCommand(), {}, "needle and shadow overlap")

    loop.session.controller = AsksForLight()  # a stand-in controller that always asks
    loop.run()
    loop.join(2.0)
    assert not loop.running and len(asked) == 1 and not loop.session.done


def test_leaving_auto_pauses_autorun_and_run_is_refused_until_auto_again():
    loop = make_loop(speed=100.0)
    loop.run()
    deadline = time.monotonic() + 5
    while len(loop.session.history) < 5 and time.monotonic() < deadline:
        time.sleep(0.01)
    loop.set_mode("manual")
    n, pose = len(loop.session.history), loop.session.state.needle
    assert not loop.running
    time.sleep(0.1)
    assert len(loop.session.history) == n and loop.session.state.needle == pose
    with pytest.raises(UserError, match="mode is manual"):
        loop.run()
    with pytest.raises(UserError, match="mode is manual"):
        loop.step_once()
    loop.set_mode("auto")
    assert loop.step_once() is not None and len(loop.session.history) == n + 1


def test_after_stop_a_held_jogs_repeats_are_refused_and_a_new_press_jogs():
    loop = make_loop()
    loop.set_mode("manual")
    loop.jog(NeedleCommand(0.0, 0.5, 0.0))
    loop.stop()
    n = len(loop.session.history)
    with pytest.raises(UserError, match="STOP"):
        loop.jog(NeedleCommand(0.0, 0.5, 0.0), fresh=False)
    assert len(loop.session.history) == n
    loop.jog(NeedleCommand(0.0, 0.5, 0.0), fresh=True)
    assert len(loop.session.history) == n + 1 and not loop.stopped
