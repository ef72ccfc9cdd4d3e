"""What the controller may see: image-space features, all in pixels (u right, v down).

Perception (oracle, classical or YOLO) fills :class:`Features`; the controller never sees 3D truth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

# A needle that reaches no farther than this inside the window's rim (px, about the shaft's width
# in the image) shows a stub of shaft, or runs along the rim: its fitted line may be no heading.
RIM_STUB_PX = 20.0


@dataclass(frozen=True)
class Line2D:
    """An image line through ``point_px`` with unit ``direction`` pointing trocar → tip."""

    point_px: np.ndarray  # (2,)
    direction: np.ndarray  # (2,) unit

    def distance_px(self, p_px: np.ndarray) -> float:
        """Perpendicular distance of a point to the (infinite) line."""
        d = np.asarray(p_px, dtype=float) - self.point_px
        return float(abs(d[0] * self.direction[1] - d[1] * self.direction[0]))

    def intersect(self, other: Line2D) -> tuple[np.ndarray | None, float]:
        """Intersection point and the sine of the angle between the lines (0 = parallel)."""
        a, b = self.direction, other.direction
        sin_angle = float(a[0] * b[1] - a[1] * b[0])
        if abs(sin_angle) < 1e-9:
            return None, sin_angle
        d = other.point_px - self.point_px
        t = (d[0] * b[1] - d[1] * b[0]) / sin_angle
        return self.point_px + t * a, sin_angle

    def as_list(self) -> list[float]:
        return [*map(float, self.point_px), *map(float, self.direction)]


def line_through(p_from_px: np.ndarray, p_to_px: np.ndarray) -> Line2D | None:
    """The line from one point to another, directed toward ``p_to_px`` (None if they coincide)."""
    b = np.asarray(p_to_px, dtype=float)
    # Float arithmetic on the two coordinates (this runs for two lines every control step); np.hypot
    # as before, so the direction is the very same float64 pair.
    dx, dy = float(b[0]) - float(p_from_px[0]), float(b[1]) - float(p_from_px[1])
    n = float(np.hypot(dx, dy))
    if not math.isfinite(n) or n < 1e-9:
        return None
    return Line2D(b, np.array([dx / n, dy / n]))


@dataclass(frozen=True)
class Features:
    """One frame's features. ``None`` means "not visible / not detected".

    ``needle_trocar_px`` is the trocar as estimated from the image (least-squares intersection of
    the needle lines seen so far, :mod:`app.perception.trocar`), never taken from truth; None until
    two distinct lines have been seen.
    """

    target_px: np.ndarray
    light_tip_px: np.ndarray
    target_shadow_px: np.ndarray | None
    needle_tip_px: np.ndarray | None = None
    needle_line: Line2D | None = None
    needle_shadow_tip_px: np.ndarray | None = None
    needle_shadow_line: Line2D | None = None
    needle_trocar_px: np.ndarray | None = None
    target_type: str = "retinal"  # known to the operator who placed the target
    confidence: dict[str, float] = field(default_factory=dict)
    # How much longer than the truth this perception may read the tip–shadow gap near the retina
    # (px): a calibrated bound from its segmenter (0 for ground truth), which the retina guard
    # takes off the gap. Frame-to-frame noise is measured online; this bias is not visible there.
    gap_excess_px: float = 0.0
    # The shadow tip seen is so near the needle tip (allowing for gap_excess_px) that the tip's own
    # shadow may lie under the needle, out of sight: the end seen may be where the shaft's shadow
    # comes out from under the needle, and the true gap anything down to 0. Not set where the
    # shadow's end and its axis agree the tip is clear of the needle (extract.tip_clear_of_cover).
    needle_shadow_maybe_hidden: bool = False
    # The retina's brightness where the tip's shadow must fall, as a share of the light spot's
    # (app.perception.lit); None where not measured (ground truth sees every shadow that is lit).
    needle_tip_light_share: float | None = None
    # How far inside the microscope window's rim the needle reaches (px): the deeper of the two ends
    # of its blob, so that a needle read backwards still reaches as far. None where not measured
    # (ground truth: its needle line is the true one however little of the shaft shows).
    needle_rim_depth_px: float | None = None

    def with_trocar(self, trocar_px: np.ndarray | None) -> Features:
        """This frame with the trocar estimate filled in.

        The same as ``dataclasses.replace(self, needle_trocar_px=trocar_px)`` (there is no
        ``__post_init__`` to rerun) at a fraction of its cost: the pipeline does it every step.
        """
        new = object.__new__(Features)
        new.__dict__.update(self.__dict__)
        new.__dict__["needle_trocar_px"] = trocar_px
        return new

    @property
    def needle_visible(self) -> bool:
        return self.needle_tip_px is not None and self.needle_line is not None

    @property
    def needle_entering(self) -> bool:
        """The needle reaches less than :data:`RIM_STUB_PX` inside the window's rim: a stub of the
        shaft shows, and the line fitted to it may be far off the needle's (app.control.rim_entry)."""
        return self.needle_rim_depth_px is not None and self.needle_rim_depth_px < RIM_STUB_PX

    @property
    def shadow_visible(self) -> bool:
        return self.needle_shadow_tip_px is not None and self.needle_shadow_line is not None

    def to_json(self) -> dict:
        def pt(p):
            return None if p is None else [round(float(v), 3) for v in p]

        def ln(line):
            return None if line is None else [round(v, 5) for v in line.as_list()]

        return {
            "target_px": pt(self.target_px),
            "target_shadow_px": pt(self.target_shadow_px),
            "light_tip_px": pt(self.light_tip_px),
            "needle_tip_px": pt(self.needle_tip_px),
            "needle_line": ln(self.needle_line),
            "needle_shadow_tip_px": pt(self.needle_shadow_tip_px),
            "needle_shadow_line": ln(self.needle_shadow_line),
            "needle_trocar_px": pt(self.needle_trocar_px),
            "target_type": self.target_type,
            "confidence": {k: round(v, 4) for k, v in self.confidence.items()},
            "gap_excess_px": self.gap_excess_px,
            "needle_shadow_maybe_hidden": self.needle_shadow_maybe_hidden,
            "needle_tip_light_share": (None if self.needle_tip_light_share is None
                                       else round(self.needle_tip_light_share, 4)),
            "needle_rim_depth_px": None if self.needle_rim_depth_px is None else round(self.needle_rim_depth_px, 2),
        }
