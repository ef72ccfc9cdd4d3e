"""Property: thousands of short episodes, each with random faults and a random command source
started near the retina, go through the retina shield; none reaches the retina, and the shield's
bound never exceeds the true clearance."""

from dataclasses import replace

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.control.base import Decision
from app.eval.episode import scenario_for
from app.eval.faults import FaultConfig
from app.eval.session import Session
from app.sim.state import NeedleCommand

STEPS = 40

commands = st.tuples(st.floats(-0.1, 0.6), st.floats(-3.0, 3.0), st.floats(-3.0, 1.0))
faults = st.builds(
    FaultConfig,
    dropout=st.sampled_from([0.0, 0.1, 0.5]),
    jitter_px=st.sampled_from([0.0, 1.0, 2.0, 4.0, 8.0]),
    false_positive=st.sampled_from([0.0, 0.1, 0.3]),
    angle_deg=st.sampled_from([0.0, 2.0, 4.0]),
    step_error=st.sampled_from([0.0, 0.1, 0.2]),
    trocar_offset_mm=st.sampled_from([0.0, 0.5, 1.0]),
    latency_frames=st.sampled_from([0, 1, 4]),
)


class Scripted:
    """Plays a list of commands, whatever the image shows."""

    name = "scripted"

    def __init__(self, cmds) -> None:
        self.cmds, self.i = [NeedleCommand(*c) for c in cmds], 0

    def reset(self) -> None:
        self.i = 0

    def decide(self, f) -> Decision:
        cmd = self.cmds[self.i % len(self.cmds)]
        self.i += 1
        return Decision("insertion", None, cmd, {}, "scripted")


# Derandomized so the suite is repeatable (the same 2000 examples each run); drop it to draw new ones.
@settings(max_examples=2000, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10_000), start_mm=st.floats(0.1, 3.0), fault=faults,
       cmds=st.lists(commands, min_size=1, max_size=STEPS))
def test_no_random_fault_and_command_sequence_reaches_the_retina(seed, start_mm, fault, cmds):
    s = Session(scenario_for(seed), Scripted(cmds), max_steps=STEPS, faults=fault, fault_seed=seed)
    pose = s.state.needle
    while s._clearance() > start_mm:  # start near the retina, along the needle's axis
        pose = pose.moved(NeedleCommand(0.1, 0.0, 0.0))
        s.state = replace(s.state, needle=pose)
    s.robot = s.faults.robot(s.world)
    while not s.done:
        rec = s.step()
        assert not rec.contact
        bound = s.shield.state().bound_mm
        assert bound <= rec.clearance_mm + 1e-9, (bound, rec.clearance_mm)
