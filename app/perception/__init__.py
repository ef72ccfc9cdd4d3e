"""Perception: image + the operator's marks → masks → :class:`Features` (nothing here reads the simulator)."""

from app.perception.features import Features, Line2D, line_through
from app.perception.marks import Marks, Operator
from app.perception.pipeline import IMAGE_PERCEPTIONS, Perceiver
from app.perception.trocar import TrocarEstimator

__all__ = ["IMAGE_PERCEPTIONS", "Features", "Line2D", "Marks", "Operator", "Perceiver", "TrocarEstimator",
           "line_through"]
