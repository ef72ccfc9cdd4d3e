import numpy as np
import viser
from hypothesis import given, settings
from hypothesis import strategies as st
from viser import transforms as tf

from app.config import ScenarioConfig
from app.sim import reset, step
from app.sim.state import NeedleCommand
from app.ui.scene3d import Scene3D, cone_mesh, wxyz_z_to


@settings(max_examples=100, deadline=None)
@given(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1))
def test_wxyz_turns_z_onto_the_axis(x, y, z):
    a = np.array([x, y, z])
    if np.linalg.norm(a) < 1e-3:
        return
    a /= np.linalg.norm(a)
    np.testing.assert_allclose(tf.SO3(wxyz_z_to(a)).apply(np.array([0.0, 0.0, 1.0])), a, atol=1e-9)


def test_the_cone_rim_lies_on_the_retina_at_the_cone_angle():
    apex, axis = np.array([-4.7, 2.7, 0.9]), np.array([0.3, -0.2, -0.9])
    verts, faces = cone_mesh(apex, axis, 40.0, 12.0)
    rim = verts[1:].astype(float)
    np.testing.assert_allclose(np.linalg.norm(rim, axis=-1), 12.0, atol=1e-4)
    d = rim - apex
    cos = d @ (axis / np.linalg.norm(axis)) / np.linalg.norm(d, axis=-1)
    np.testing.assert_allclose(np.degrees(np.arccos(cos)), 40.0, atol=1e-3)
    assert faces.shape == (len(rim), 3) and faces.max() == len(rim)


def test_the_scene_follows_the_state_and_keeps_a_trail():
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        scene = Scene3D(server.scene)
        s = reset(ScenarioConfig())
        scene.show(s, new_episode=True)
        np.testing.assert_allclose(scene.light_tip_position, s.light_tip_mm)
        np.testing.assert_allclose(scene.target_position, s.target_mm)
        for _ in range(3):
            s = step(s, NeedleCommand(dr_mm=0.2)).state
            scene.show(s)
        assert len(scene.trail_mm) == 4
        np.testing.assert_allclose(scene.trail_mm[-1], s.needle_tip_mm)
        scene.show(reset(ScenarioConfig()), new_episode=True)
        assert len(scene.trail_mm) == 1
    finally:
        server.stop()
