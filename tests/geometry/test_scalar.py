"""The one-point float twins (app.geometry.scalar) give the very values of the numpy functions."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from app.geometry import cast_shadow, make_camera, visible_through_limbus
from app.geometry.scalar import cast_shadow_xyz, project_xyz, visible_xyz

R = 12.0
LIMBUS_Z = math.sqrt(R**2 - 6.0**2)
inside = st.tuples(st.floats(-7.0, 7.0), st.floats(-7.0, 7.0), st.floats(-11.0, 10.0)).filter(
    lambda p: p[0] ** 2 + p[1] ** 2 + p[2] ** 2 < (R - 0.1) ** 2)
lights = st.tuples(st.floats(-4.0, 4.0), st.floats(-4.0, 4.0), st.floats(-2.0, 8.0))
CAMERAS = (make_camera(60.0, 3000.0), make_camera(45.0, 2200.0, 800, 600),
           make_camera(60.0, 0.0, orthographic=True, ortho_px_per_mm=50.0))


@settings(max_examples=300, deadline=None)
@given(lights, inside)
def test_cast_shadow_xyz_is_the_numpy_shadow(light, p):
    if math.dist(light, p) < 1e-6:
        return
    ref = cast_shadow(np.array(light), np.array([p, p]), R)[0]  # batched, as the old oracle called it
    assert np.array_equal(np.array(cast_shadow_xyz(light, p, R)), ref)


@settings(max_examples=300, deadline=None)
@given(inside, st.sampled_from(range(len(CAMERAS))))
def test_project_and_visible_xyz_are_the_numpy_ones(p, cam_index):
    cam = CAMERAS[cam_index]
    pts = np.array([p, (0.0, 0.0, -11.0)])
    uv, _ = cam.project(pts)
    assert np.array_equal(np.array(project_xyz(cam, p)), uv[0])
    seen = visible_through_limbus(cam, pts, LIMBUS_Z, 6.0, uv)
    assert visible_xyz(cam, p, tuple(uv[0]), LIMBUS_Z, 6.0) == bool(seen[0])
