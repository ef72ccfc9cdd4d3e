"""The float fast path of the stepper agrees with the numpy formulas it replaced."""

import math
from dataclasses import fields

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from app.config import ScenarioConfig
from app.geometry import trocar_position_mm
from app.sim import NeedleCommand, reset, step
from app.sim.state import Pose, SimState
from app.sim.step import clearance_mm

RCM = trocar_position_mm(12.0, 6.0, 2.0, 3.5)
poses = st.builds(Pose, st.floats(0.5, 24.0), st.floats(-360.0, 360.0), st.floats(-89.0, 20.0))


@settings(max_examples=300, deadline=None)
@given(poses)
def test_tip_xyz_and_clearance_match_numpy(pose):
    tip = pose.tip_mm(RCM)
    assert np.array_equal(np.array(pose.tip_xyz(tuple(map(float, RCM)))), tip)
    old = 12.0 - math.sqrt(float(tip @ tip)) - 0.32  # the formula before the float fast path
    assert math.isclose(clearance_mm(pose, tuple(map(float, RCM)), 0.32, 12.0), old, rel_tol=0, abs_tol=1e-12)
    assert clearance_mm(pose, RCM, 0.32, 12.0) == clearance_mm(pose, tuple(map(float, RCM)), 0.32, 12.0)


def test_step_carries_every_other_field():
    # step() builds the next SimState with its constructor (dataclasses.replace is slower): a field
    # added to SimState must be carried there too, or this fails.
    s0 = reset(ScenarioConfig())
    s1 = step(s0, NeedleCommand(0.1, 0.2, -0.3)).state
    moved = {"needle", "step_index", "contact"}
    for f in fields(SimState):
        if f.name not in moved:
            assert getattr(s1, f.name) is getattr(s0, f.name), f.name
    assert (s1.step_index, s1.contact) == (1, False)
    assert s1.needle == Pose(s0.needle.r_mm + 0.1, s0.needle.theta_h_deg + 0.2, s0.needle.theta_v_deg - 0.3)
