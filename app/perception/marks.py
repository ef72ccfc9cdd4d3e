"""What the operator marks in the microscope image: the target, its shadow and the light tip.

Perception reads the needle and its shadow from the image, and takes these static points from
the operator (the dashboard: clicks; the simulation: the scene, :class:`app.eval.perceive.SimOperator`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

import numpy as np

MARK_NAMES = ("target", "target_shadow", "light_tip")


class Mark(Protocol):
    """One marked point: where (px, u right, v down) and whether it is seen at all."""

    px: np.ndarray
    visible: bool


@dataclass(frozen=True)
class Point:
    """A mark as an operator gives it."""

    px: np.ndarray  # (2,)
    visible: bool = True


@dataclass(frozen=True)
class Marks:
    """The operator's marks of one frame (``points``: one :class:`Mark` per :data:`MARK_NAMES`) and
    the type of the target they placed ("floating" | "retinal")."""

    points: Mapping[str, Mark]
    target_type: str

    def __post_init__(self) -> None:
        missing = [n for n in MARK_NAMES if n not in self.points]
        if missing:
            raise ValueError(f"marks: {missing[0]} is missing (needed: {', '.join(MARK_NAMES)})")
        if self.target_type not in ("floating", "retinal"):
            raise ValueError(f"marks.target_type: {self.target_type!r} (allowed: floating, retinal)")

    @staticmethod
    def at(target_px, light_tip_px, target_type: str, target_shadow_px=None) -> Marks:
        """Marks from pixel positions; a target shadow not given is not seen."""
        def pt(p):
            return Point(np.zeros(2), False) if p is None else Point(np.asarray(p, dtype=float))

        return Marks({"target": pt(target_px), "target_shadow": pt(target_shadow_px),
                      "light_tip": pt(light_tip_px)}, target_type)


class Operator(Protocol):
    """A source of marks for the frame now."""

    def marks(self) -> Marks: ...


__all__ = ["MARK_NAMES", "Mark", "Marks", "Operator", "Point"]
