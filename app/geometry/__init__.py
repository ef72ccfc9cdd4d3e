"""Pure numpy geometry of the eye, the instruments on their trocars, shadows and the camera.

Every function broadcasts over leading dimensions: points are ``(..., 3)`` in mm, pixels
``(..., 2)``. No cv2, no torch here.
"""

from app.geometry.camera import Camera, make_camera, visible_through_limbus
from app.geometry.eye import (
    limbus_z_mm,
    retina_clearance_mm,
    retina_point_below,
    trocar_position_mm,
    vertical_clearance_mm,
)
from app.geometry.kinematics import axis_from_angles, pose_from_tip, tip_from_pose
from app.geometry.shadow import (
    cast_shadow,
    ray_sphere_far,
    segment_segment_distance,
    shaft_shadow_outline,
)

__all__ = [
    "Camera",
    "axis_from_angles",
    "cast_shadow",
    "limbus_z_mm",
    "make_camera",
    "pose_from_tip",
    "ray_sphere_far",
    "retina_clearance_mm",
    "retina_point_below",
    "segment_segment_distance",
    "shaft_shadow_outline",
    "tip_from_pose",
    "trocar_position_mm",
    "vertical_clearance_mm",
    "visible_through_limbus",
]
