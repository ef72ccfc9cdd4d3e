"""A robot driver other than the simulated one, run through Session by the Robot protocol only."""

from __future__ import annotations

from app.devices import Robot
from app.eval.episode import scenario_for
from app.eval.session import Session
from app.sim.robot import SimRobot
from app.sim.state import NeedleCommand, Pose


class QuantisedDriver:
    """A test double of a real robot's driver: it must be connected, it moves in encoder steps
    (1 µm, 0.001°), and it exposes nothing but the protocol. Its "hardware" is a simulated robot."""

    STEP = (1e-3, 1e-3, 1e-3)

    def __init__(self, world) -> None:
        self._hardware = SimRobot(world)
        self.connected = False
        self.calls: list[str] = []
        self.sent: list[tuple[NeedleCommand, NeedleCommand]] = []  # (asked, applied)

    def connect(self) -> None:
        self.calls.append("connect")
        self.connected = True

    def disconnect(self) -> None:
        self.calls.append("disconnect")
        self.connected = False

    def get_observation(self) -> Pose:
        assert self.connected, "read while disconnected"
        return self._hardware.get_observation()

    def send_action(self, cmd: NeedleCommand) -> NeedleCommand:
        assert self.connected, "moved while disconnected"
        q = NeedleCommand(*(round(v / s) * s for v, s in zip((cmd.dr_mm, cmd.dh_deg, cmd.dv_deg), self.STEP,
                                                               strict=True)))
        applied = self._hardware.send_action(q)
        self.sent.append((cmd, applied))
        return applied


def test_the_double_is_a_robot_by_the_protocol():
    assert isinstance(QuantisedDriver(None), Robot)


def test_a_quantised_driver_lands_through_session_and_its_motions_are_recorded():
    drivers: list[QuantisedDriver] = []

    def make(world):
        drivers.append(QuantisedDriver(world))
        return drivers[-1]

    s = Session(scenario_for(0), "eyels+", robot=make)
    assert drivers[0].calls == ["connect"]
    assert s.run() == "landed"
    d = drivers[0]
    assert len(d.sent) == len(s.history)
    # the session records what the driver applied, not what it asked for
    assert [r.applied for r in s.history] == [applied for _, applied in d.sent]
    assert any(asked != applied for asked, applied in d.sent)
    assert s.history[-1].state.needle == d.get_observation()
    s.reset()
    assert d.calls == ["connect", "disconnect"] and drivers[1].calls == ["connect"]
    s.close()
    assert drivers[1].calls == ["connect", "disconnect"]


def test_the_shield_holds_a_driver_that_overshoots_at_its_limit():
    class Overshooting(QuantisedDriver):
        def send_action(self, cmd):
            return super().send_action(cmd.scaled(1.5))  # the shield's allowance (overshoot 0.5)

    s = Session(scenario_for(3), "paper", robot=Overshooting, max_steps=600)
    s.run()
    assert not any(r.contact for r in s.history)
    assert s.min_clearance_mm > 0.0
