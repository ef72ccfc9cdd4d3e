"""Image measurements the decision rules use, from :class:`Features` only (pixels, u right, v down).

Signs follow the robot: a positive ``angle_deg`` / ``line_offset_px`` means the target lies
counter-clockwise of the needle as seen with image y up, which a +ΔH rotation reduces.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.perception.features import Features


def _xy(p: np.ndarray) -> tuple[float, float]:
    return float(p[0]), float(p[1])


def _cross(ax: float, ay: float, bx: float, by: float) -> float:
    return ax * by - ay * bx


@dataclass(frozen=True)
class Measures:
    d_n_t_px: float  # needle tip → target
    angle_deg: float  # signed heading error (trocar-based, or tip-based before a trocar estimate)
    trocar_based: bool
    line_offset_px: float  # signed distance of the target to the needle line
    ahead_px: float  # target beyond the tip along the needle line (+) or behind it (−)
    d_n_ns_px: float | None = None  # tip → its shadow
    d_ns_ts_px: float | None = None  # shadow tip → target shadow
    d_lp_esp_px: float | None = None
    d_lp_ts_px: float | None = None
    esp_sin: float | None = None  # sine between light→target and the shadow line (conditioning)

    def numbers(self) -> dict[str, float]:
        return {k: float(v) for k, v in self.__dict__.items() if v is not None}


def measure(f: Features) -> Measures:
    """All the distances and angles of Algorithm 1 for one frame (the needle must be visible)."""
    assert f.needle_tip_px is not None and f.needle_line is not None
    nx, ny = _xy(f.needle_tip_px)
    tx, ty = _xy(f.target_px)
    dx, dy = _xy(f.needle_line.direction)
    to_tx, to_ty = tx - nx, ty - ny
    d_n_t = math.hypot(to_tx, to_ty)
    if f.needle_trocar_px is not None:
        cx, cy = _xy(f.needle_trocar_px)
        ax, ay, bx, by = nx - cx, ny - cy, tx - cx, ty - cy
        trocar_based = True
    else:
        ax, ay, bx, by = dx, dy, to_tx, to_ty
        trocar_based = False
    # Image y is down, so the counter-clockwise (y up) angle is minus the pixel-frame angle.
    angle_deg = -math.degrees(math.atan2(_cross(ax, ay, bx, by), ax * bx + ay * by))
    line_offset = -_cross(dx, dy, to_tx, to_ty)
    ahead = dx * to_tx + dy * to_ty
    m: dict[str, float | None] = {}
    if f.needle_shadow_tip_px is not None and f.needle_shadow_line is not None:
        sx, sy = _xy(f.needle_shadow_tip_px)
        m["d_n_ns_px"] = math.hypot(sx - nx, sy - ny)
        if f.target_shadow_px is not None:
            tsx, tsy = _xy(f.target_shadow_px)
            lx, ly = _xy(f.light_tip_px)
            m["d_ns_ts_px"] = math.hypot(sx - tsx, sy - tsy)
            m["d_lp_ts_px"] = math.hypot(tsx - lx, tsy - ly)
            # p_esp: where the light→target line crosses the shadow's predicted trajectory.
            ux, uy = tx - lx, ty - ly
            un = math.hypot(ux, uy)
            px, py = _xy(f.needle_shadow_line.point_px)
            vx, vy = _xy(f.needle_shadow_line.direction)
            if un > 1e-9:
                ux, uy = ux / un, uy / un
                s = _cross(ux, uy, vx, vy)
                m["esp_sin"] = abs(s)
                if abs(s) > 1e-9:
                    t = _cross(px - lx, py - ly, vx, vy) / s
                    m["d_lp_esp_px"] = t  # signed: negative means behind the light tip
    return Measures(d_n_t, angle_deg, trocar_based, line_offset, ahead, **m)
