import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from app.geometry import (
    cast_shadow,
    make_camera,
    pose_from_tip,
    retina_clearance_mm,
    retina_point_below,
    segment_segment_distance,
    shaft_shadow_outline,
    tip_from_pose,
    trocar_position_mm,
    vertical_clearance_mm,
    visible_through_limbus,
)
from app.geometry.kinematics import wrap_angle_rad

R = 12.0
RCM = trocar_position_mm(12.0, 6.0, 2.0, 3.5)
angles_h = st.floats(-math.pi + 1e-3, math.pi - 1e-3)
angles_v = st.floats(-1.5, 1.5)
radii = st.floats(0.1, 24.0)
coords = st.floats(-5.0, 5.0)


@given(radii, angles_h, angles_v)
def test_kinematics_round_trip(r, th, tv):
    tip = tip_from_pose(RCM, np.float64(r), th, tv)
    r2, th2, tv2 = pose_from_tip(RCM, tip)
    assert math.isclose(r2, r, rel_tol=1e-9, abs_tol=1e-9)
    assert abs(wrap_angle_rad(th2 - th)) < 1e-7
    assert math.isclose(tv2, tv, abs_tol=1e-7)


@given(radii, angles_h, angles_v, st.floats(-3.0, 3.0))
def test_horizontal_rotation_keeps_depth(r, th, tv, dth):
    z0 = tip_from_pose(RCM, np.float64(r), th, tv)[2]
    z1 = tip_from_pose(RCM, np.float64(r), th + dth, tv)[2]
    assert math.isclose(z0, z1, abs_tol=1e-9)


def test_kinematics_broadcasts():
    r = np.linspace(1, 10, 12).reshape(3, 4)
    tips = tip_from_pose(RCM, r, np.zeros((3, 4)), -0.5 * np.ones((3, 4)))
    assert tips.shape == (3, 4, 3)
    assert np.allclose(np.linalg.norm(tips - RCM, axis=-1), r)


# Corners of that box (5, 5, -10) lie outside the 12 mm sphere: keep the points inside it.
inside_points = st.tuples(coords, coords, st.floats(-10.0, 5.0)).filter(lambda p: math.hypot(*p) < R - 1e-6)


@given(inside_points, inside_points)
def test_shadow_on_sphere_and_beyond_point_on_light_ray(light, point):
    light, point = np.array(light), np.array(point)
    if np.linalg.norm(point - light) < 1e-3:
        return
    s = cast_shadow(light, point, R)
    assert math.isclose(np.linalg.norm(s), R, rel_tol=1e-9)
    d_lp, d_ls = point - light, s - light
    assert np.linalg.norm(np.cross(d_lp, d_ls)) < 1e-6 * np.linalg.norm(d_ls) * np.linalg.norm(d_lp) + 1e-9
    assert np.dot(d_lp, d_ls) > 0 and np.linalg.norm(d_ls) >= np.linalg.norm(d_lp) - 1e-9


@given(st.floats(-4.0, 4.0), st.floats(-4.0, 4.0), inside_points)
def test_retinal_point_is_its_own_shadow(x, y, light):
    p = retina_point_below(np.array([x, y]), R)
    assert np.allclose(cast_shadow(np.array(light), p, R), p, atol=1e-7)


def test_shadow_broadcasts_over_points():
    pts = np.random.default_rng(0).uniform(-3, 3, (5, 7, 3))
    s = cast_shadow(np.array([-4.0, 2.0, 1.0]), pts, R)
    assert s.shape == (5, 7, 3)
    assert np.allclose(np.linalg.norm(s, axis=-1), R)


def test_shaft_shadow_outline_shape_and_width():
    light = np.array([-4.7, 2.7, 0.9])
    out = shaft_shadow_outline(light, np.array([4.0, 2.0, 2.0]), np.array([1.0, 0.5, -6.0]), 0.32, R, 16)
    assert out.shape == (16, 3, 3)
    assert np.allclose(np.linalg.norm(out, axis=-1), R)
    width = np.linalg.norm(out[:, 1] - out[:, 2], axis=-1)
    assert np.all(width > 0.64)  # a shadow is wider than its object (the light is closer)


def test_segment_distance_known_cases():
    d = segment_segment_distance(
        np.array([0.0, 0, 0]), np.array([1.0, 0, 0]), np.array([0.5, 1.0, -1.0]), np.array([0.5, 1.0, 1.0])
    )
    assert math.isclose(float(d), 1.0)
    d = segment_segment_distance(
        np.array([0.0, 0, 0]), np.array([1.0, 0, 0]), np.array([3.0, 0, 0]), np.array([4.0, 0, 0])
    )
    assert math.isclose(float(d), 2.0)


@settings(max_examples=200)
@given(st.floats(50, 1000), st.floats(-6, 6), st.floats(-6, 6), st.floats(-11.9, 5.0), st.booleans())
def test_projection_and_back_projection_agree(f_px, x, y, z, ortho):
    cam = make_camera(50.0, f_px * 3, orthographic=ortho, ortho_px_per_mm=f_px / 10)
    p = np.array([x, y, z])
    uv, depth = cam.project(p)
    origin, direction = cam.pixel_to_ray(uv)
    # The point lies on the ray through its own pixel.
    t = np.dot(p - origin, direction)
    assert t > 0
    assert np.linalg.norm(origin + t * direction - p) < 1e-6


def test_camera_axes_follow_design():
    cam = make_camera(50.0, 3300.0)
    (u0, v0), _ = cam.project(np.array([0.0, 0.0, -12.0]))
    (u1, v1), _ = cam.project(np.array([1.0, 1.0, -12.0]))
    assert (u0, v0) == (512.0, 512.0)
    assert u1 > u0 and v1 < v0  # +x is image right, +y image up


def test_limbus_visibility():
    cam = make_camera(50.0, 3300.0)
    limbus_z = math.sqrt(144 - 36)
    pts = np.array([[0, 0, -11.9], [0, 0, 11.5], [8.5, 0, -8.0], [11.0, 0, 0.0]])
    vis = visible_through_limbus(cam, pts, limbus_z, 6.0)
    assert vis.tolist() == [True, False, True, False]


def test_clearances():
    p = np.array([[0.0, 0.0, -10.0], [3.0, 0.0, -5.0]])
    assert np.allclose(retina_clearance_mm(p, R), [2.0, R - math.sqrt(34)])
    assert np.allclose(vertical_clearance_mm(p, R), [2.0, -5.0 + math.sqrt(144 - 9)])
