"""The 3D view: the eye, both instruments on their trocars, the light cone, target, shadows, trail.

World = eye frame in mm (``docs/design.md``): viser shows the same numbers, no rescaling.
Static parts are sent once per scenario; moving parts are updated in place.
"""

from __future__ import annotations

import math

import numpy as np
import viser

from app.geometry.shadow import ray_sphere_far, shaft_shadow_outline
from app.sim.observe import lit, needle_shadow_tip_mm, target_shadow_mm
from app.sim.state import SimState
from app.sim.step import clearance_mm

TRAIL_MAX_POINTS = 2000  # enough for a whole approach; older points drop off
CONE_SEGMENTS = 32
Z_AXIS = np.array([0.0, 0.0, 1.0])
# Shadow maps cost a software-rendered browser seconds per frame; the shadows that matter here are
# the computed ones drawn on the retina.
NO_SHADOW = {"cast_shadow": False, "receive_shadow": False}

COLORS = {
    "globe": (235, 190, 170),
    "limbus": (60, 60, 200),
    "needle": (170, 170, 185),
    "light": (240, 220, 120),
    "cone": (255, 240, 150),
    "target": (40, 200, 80),
    "shadow": (30, 30, 30),
    "trail": (230, 90, 40),
    "trocar": (80, 80, 80),
}


def wxyz_z_to(axis: np.ndarray) -> np.ndarray:
    """Quaternion (w, x, y, z) rotating +z onto the unit vector ``axis`` (3,)."""
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    if a[2] >= 0:  # the shortest arc from +z
        q = np.array([1.0 + a[2], -a[1], a[0], 0.0])
    else:  # the shortest arc from −z after a half turn about x (well conditioned near −z)
        q = np.array([-a[1], 1.0 - a[2], 0.0, a[0]])
    return q / np.linalg.norm(q)


def circle_segments(radius_mm: float, z_mm: float, n: int = 96) -> np.ndarray:
    """A horizontal circle as ``(n, 2, 3)`` line segments."""
    t = np.linspace(0.0, 2 * np.pi, n + 1)
    pts = np.stack([radius_mm * np.cos(t), radius_mm * np.sin(t), np.full_like(t, z_mm)], -1)
    return polyline_segments(pts)


def polyline_segments(points_mm: np.ndarray) -> np.ndarray:
    """``(N, 3)`` points → ``(N-1, 2, 3)`` segments joining consecutive points."""
    p = np.asarray(points_mm, dtype=float)
    return np.stack([p[:-1], p[1:]], axis=1)


def cone_mesh(apex_mm: np.ndarray, axis: np.ndarray, half_angle_deg: float, eye_radius_mm: float,
              n: int = CONE_SEGMENTS) -> tuple[np.ndarray, np.ndarray]:
    """The illumination cone in world mm, each rim ray cut where it meets the retina.

    Returns (vertices (n+1, 3), faces (n, 3)); vertex 0 is the apex (the light tip).
    """
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    u = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(a, u)
    half = math.radians(half_angle_deg)
    t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)[:, None]
    dirs = math.cos(half) * a + math.sin(half) * (np.cos(t) * u + np.sin(t) * v)
    reach = ray_sphere_far(np.broadcast_to(apex_mm, dirs.shape), dirs, eye_radius_mm)
    rim = apex_mm + np.nan_to_num(reach, nan=0.0)[:, None] * dirs
    vertices = np.vstack([apex_mm[None], rim]).astype(np.float32)
    i = np.arange(n)
    faces = np.stack([np.zeros(n, dtype=np.int32), 1 + i, 1 + (i + 1) % n], -1).astype(np.int32)
    return vertices, faces


class Scene3D:
    """Owns the scene nodes under ``/eye``; :meth:`show` puts a state on screen."""

    def __init__(self, scene: viser.SceneApi) -> None:
        self.scene = scene
        self.trail_mm: list[np.ndarray] = []
        self._config = None
        self._nodes: dict[str, object] = {}
        self._trail = None
        self._shadow = None

    # -- static parts -------------------------------------------------------------------------
    def _build(self, state: SimState) -> None:
        sc, cfg, s = state.scene, state.config, self.scene
        R = sc.eye_radius_mm
        # Only the globe's inner wall (its back faces): the fundus the needle approaches, seen through
        # the near side as through the cornea. Drawing the near side too doubled the browser's fill per
        # frame, the larger part of a jog's redraw in a software-rendered browser (docs/teleop.md).
        s.add_icosphere("/eye/globe", radius=R, color=COLORS["globe"], subdivisions=4,
                        opacity=0.18, side="back", **NO_SHADOW)
        s.add_line_segments("/eye/limbus", circle_segments(sc.limbus_radius_mm, sc.limbus_z_mm),
                            COLORS["limbus"], thickness=3.0, thickness_units="screen")
        s.add_line_segments("/eye/equator", circle_segments(R, 0.0), (150, 150, 150),
                            thickness=1.0, thickness_units="screen")
        for name, p in (("needle", sc.needle_rcm_mm), ("light", sc.light_rcm_mm)):
            s.add_icosphere(f"/eye/trocar_{name}", radius=0.45, color=COLORS["trocar"], position=p, **NO_SHADOW)
        n = self._nodes
        n["needle"] = s.add_cylinder("/eye/needle", radius=sc.needle_radius_mm, height=1.0,
                                     color=COLORS["needle"], **NO_SHADOW)
        n["light"] = s.add_cylinder("/eye/light", radius=sc.light_radius_mm, height=1.0,
                                    color=COLORS["light"], **NO_SHADOW)
        self._cone_pose = None
        n["light_tip"] = s.add_icosphere("/eye/light_tip", radius=0.3, color=(255, 250, 200), **NO_SHADOW)
        n["target"] = s.add_icosphere("/eye/target", radius=max(cfg.target.radius_mm, 0.3),
                                      color=COLORS["target"], **NO_SHADOW)
        n["target_shadow"] = s.add_icosphere("/eye/target_shadow", radius=0.2, color=COLORS["shadow"], **NO_SHADOW)
        n["needle_shadow_tip"] = s.add_icosphere("/eye/needle_shadow_tip", radius=0.15,
                                                 color=COLORS["shadow"], **NO_SHADOW)
        # The needle's clearance to the retina, live, beside its tip (what the retina shield keeps).
        n["clearance"] = s.add_label("/eye/clearance", "", anchor="bottom-left", font_screen_scale=0.9)
        self._config = cfg

    # -- moving parts -------------------------------------------------------------------------
    @staticmethod
    def _place_shaft(handle, base_mm: np.ndarray, tip_mm: np.ndarray) -> None:
        d = tip_mm - base_mm
        length = float(np.linalg.norm(d))
        handle.position = tuple((base_mm + tip_mm) / 2)
        handle.wxyz = tuple(wxyz_z_to(d))
        handle.scale = (1.0, 1.0, max(length, 1e-3))

    def show(self, state: SimState, *, new_episode: bool = False) -> None:
        """Draw ``state``; ``new_episode`` restarts the trail (and rebuilds for a new scenario)."""
        if state.config is not self._config:
            self._build(state)
            new_episode = True
        if new_episode:
            self.trail_mm = []
            if self._trail is not None:
                self._trail.remove()
                self._trail = None
        sc, n = state.scene, self._nodes
        tip, light = state.needle_tip_mm, state.light_tip_mm
        self._place_shaft(n["needle"], sc.needle_rcm_mm, tip)
        self._place_shaft(n["light"], sc.light_rcm_mm, light)
        if state.light != self._cone_pose:  # the cone reaches as far as the retina along the axis
            self._cone_pose = state.light
            verts, faces = cone_mesh(light, state.light.axis(), state.config.light.cone_half_angle_deg,
                                     sc.eye_radius_mm)
            n["cone"] = self.scene.add_mesh_simple(
                "/eye/light_cone", verts, faces, color=COLORS["cone"], opacity=0.25, side="double",
                **NO_SHADOW)
        n["light_tip"].position = tuple(light)
        n["clearance"].position = tuple(tip)
        clear = clearance_mm(state.needle, sc.needle_rcm_xyz, sc.needle_radius_mm, sc.eye_radius_mm)
        n["clearance"].text = f"clearance {clear:.3f} mm"
        n["target"].position = tuple(state.target_mm)
        n["target"].radius = max(state.config.target.radius_mm, 0.3)  # visible at overview zoom
        ts = target_shadow_mm(state)
        n["target_shadow"].position = tuple(ts)
        n["target_shadow"].visible = state.target_type == "floating"
        ns = needle_shadow_tip_mm(state)
        n["needle_shadow_tip"].position = tuple(ns)
        n["needle_shadow_tip"].visible = bool(np.all(np.isfinite(ns)) and lit(state, ns)
                                              and ns[2] < sc.limbus_z_mm)
        outline = shaft_shadow_outline(light, sc.needle_rcm_mm, tip, sc.needle_radius_mm, sc.eye_radius_mm)
        centre = outline[:, 0]
        # Only where a shadow can be: on the lit retina below the limbus (not on the sclera above).
        centre = centre[np.all(np.isfinite(centre), axis=-1)]
        centre = centre[(centre[:, 2] < sc.limbus_z_mm) & lit(state, centre)]
        if len(centre) >= 2:
            self._shadow = self.scene.add_line_segments(
                "/eye/needle_shadow", polyline_segments(centre), COLORS["shadow"], thickness=4.0,
                thickness_units="screen")
        elif self._shadow is not None:
            self._shadow.visible = False
        if not self.trail_mm or np.linalg.norm(self.trail_mm[-1] - tip) > 1e-6:
            self.trail_mm.append(tip.copy())
            del self.trail_mm[:-TRAIL_MAX_POINTS]
        if len(self.trail_mm) >= 2:
            self._trail = self.scene.add_line_segments("/eye/trail", polyline_segments(np.array(self.trail_mm)),
                                         COLORS["trail"], thickness=2.0, thickness_units="screen")

    @property
    def light_tip_position(self) -> np.ndarray:
        """Where the light tip is drawn now (what a browser sees), ``(3,)`` mm."""
        return np.asarray(self._nodes["light_tip"].position, dtype=float)

    @property
    def clearance_label(self) -> str:
        """The clearance shown beside the needle tip now."""
        return str(self._nodes["clearance"].text)

    @property
    def target_position(self) -> np.ndarray:
        return np.asarray(self._nodes["target"].position, dtype=float)
