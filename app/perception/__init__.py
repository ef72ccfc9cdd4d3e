"""Perception: image → masks → :class:`Features` (and the oracle that reads ground truth)."""

from app.perception.features import Features, Line2D, line_through
from app.perception.oracle import oracle_features
from app.perception.pipeline import PERCEPTIONS, Perceiver
from app.perception.trocar import TrocarEstimator

__all__ = ["PERCEPTIONS", "Features", "Line2D", "Perceiver", "TrocarEstimator", "line_through", "oracle_features"]
