import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from app.config import ScenarioConfig
from app.sim import reset
from app.sim.state import Pose
from app.ui.light_panel import command_between, pose_for_tip, wrap_deg


@settings(max_examples=100, deadline=None)
@given(st.floats(0.5, 20), st.floats(-359, 359), st.floats(-89, 20), st.floats(0.5, 20),
       st.floats(-179, 179), st.floats(-89, 20))
def test_the_command_between_two_poses_reaches_the_second(r0, h0, v0, r1, h1, v1):
    a, b = Pose(r0, h0, v0), Pose(r1, h1, v1)
    cmd = command_between(a, b)
    assert abs(cmd.dh_deg) <= 180.0  # the short way round
    moved = a.moved(cmd)
    assert math.isclose(moved.r_mm, r1, abs_tol=1e-9) and math.isclose(moved.theta_v_deg, v1, abs_tol=1e-9)
    assert math.isclose(wrap_deg(moved.theta_h_deg), wrap_deg(h1), abs_tol=1e-7)


def test_a_gizmo_tip_maps_back_to_the_pose_that_puts_the_tip_there():
    s = reset(ScenarioConfig())
    rcm = s.scene.light_rcm_mm
    pose = pose_for_tip(rcm, s.light_tip_mm)
    np.testing.assert_allclose(pose.tip_mm(rcm), s.light_tip_mm, atol=1e-9)
    assert math.isclose(pose.r_mm, s.light.r_mm, abs_tol=1e-9)
