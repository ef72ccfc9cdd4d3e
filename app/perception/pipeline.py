"""A perception pipeline: one source of per-frame features plus what is tracked over frames.

The trocar estimate lives here because it needs the history of needle lines; the controller
receives it inside :class:`Features` like any other image measurement.
"""

from __future__ import annotations

from dataclasses import replace

from app.perception.features import Features
from app.perception.oracle import oracle_features
from app.perception.trocar import TrocarEstimator
from app.sim.state import SimState

PERCEPTIONS = ("oracle",)


class Perceiver:
    """Turns simulator states (through images, for image-based kinds) into :class:`Features`."""

    def __init__(self, kind: str = "oracle") -> None:
        if kind not in PERCEPTIONS:
            raise ValueError(f"perception: unknown kind {kind!r} (allowed: {', '.join(PERCEPTIONS)})")
        self.kind = kind
        self.trocar = TrocarEstimator()

    def reset(self) -> None:
        self.trocar.reset()

    def perceive(self, state: SimState) -> Features:
        features = oracle_features(state)
        if features.needle_line is not None:
            self.trocar.add(features.needle_line)
        return replace(features, needle_trocar_px=self.trocar.estimate_px)
