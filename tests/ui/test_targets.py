import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.config import ScenarioConfig, ScenarioError
from app.errors import UserError
from app.eval.session import Session
from app.ui.loop import SessionLoop
from app.ui.targets import lifted_target, retina_hit_mm, retina_point_of, typed_target

R = 12.0


@settings(max_examples=50, deadline=None)
@given(st.floats(-5, 5), st.floats(-5, 5))
def test_a_downward_click_lands_on_the_retina_below(x, y):
    hit = retina_hit_mm(np.array([x, y, 40.0]), np.array([0.0, 0.0, -3.0]), R)
    assert hit is not None
    np.testing.assert_allclose(hit, [x, y, -np.sqrt(R * R - x * x - y * y)], atol=1e-9)


def test_a_click_beside_the_eye_misses():
    assert retina_hit_mm(np.array([20.0, 0.0, 40.0]), np.array([0.0, 0.0, -1.0]), R) is None
    assert retina_hit_mm(np.zeros(3), np.zeros(3), R) is None


def test_height_lifts_a_retinal_point_into_a_floating_target():
    p = np.array([0.5, -0.5, -np.sqrt(R * R - 0.5)])
    assert lifted_target(p, 0.0, R, 0.25).type == "retinal"
    t = lifted_target(p, 2.0, R, 0.25)
    assert t.type == "floating"
    np.testing.assert_allclose(t.position_mm, p + [0, 0, 2.0])
    with pytest.raises(UserError, match="height_mm"):
        lifted_target(p, -1.0, R, 0.25)


def test_typed_retinal_target_takes_the_retina_depth():
    t = typed_target("retinal", (1.0, 2.0, 0.0), 0.25, R)
    assert abs(np.linalg.norm(t.position_mm) - R) < 1e-9 and t.position_mm[2] < 0
    with pytest.raises(UserError, match="target type"):
        typed_target("hovering", (0, 0, 0), 0.25, R)
    with pytest.raises(UserError, match="outside the eye"):
        typed_target("retinal", (12.0, 1.0, 0.0), 0.25, R)


def test_an_invalid_placement_is_refused_and_changes_nothing():
    loop = SessionLoop(Session(ScenarioConfig(), stop_on_light_correction=False))
    before = loop.session.state
    # On the retina but far up the side wall: not visible through the limbus window.
    bad = typed_target("retinal", (11.0, 0.0, 0.0), 0.25, R)
    with pytest.raises(ScenarioError, match="target"):
        loop.set_target(bad)
    assert loop.session.state is before
    # A floating target lifted less than its radius touches the retina.
    with pytest.raises(ScenarioError, match="touches the retina"):
        loop.set_target(lifted_target(retina_point_of(before), 0.1, R, 0.25))
    assert loop.session.state is before


def test_a_valid_floating_target_moves_the_session_target():
    loop = SessionLoop(Session(ScenarioConfig(), stop_on_light_correction=False))
    base = retina_point_of(loop.session.state)
    loop.set_target(lifted_target(base, 2.0, R, 0.25))
    s = loop.session.state
    assert s.target_type == "floating"
    np.testing.assert_allclose(s.target_mm, base + [0, 0, 2.0])
    np.testing.assert_allclose(retina_point_of(s), base, atol=1e-9)
