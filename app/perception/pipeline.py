"""A perception pipeline: one source of per-frame features plus what is tracked over frames.

The trocar estimate lives here because it needs the history of needle lines; the controller
receives it inside :class:`Features` like any other image measurement.
"""

from __future__ import annotations

from app.perception.features import Features
from app.perception.oracle import oracle_features
from app.perception.trocar import TrocarEstimator
from app.sim.state import SimState

# The image kind that segments with the renderer's own masks (the ceiling of any segmentation model).
MASKS_KIND = "oracle-masks"
PERCEPTIONS = ("oracle", "classical", "yolo", MASKS_KIND)


class Perceiver:
    """Turns simulator states (through images, for image-based kinds) into :class:`Features`.

    ``classical`` and ``yolo`` render every frame and segment it (:mod:`app.perception.image_pipeline`);
    ``oracle-masks`` renders it too but takes the renderer's masks for the segmentation, so that
    only the masks → features step and the controller stand between it and ``oracle``. ``weights``
    picks the YOLO model (default: the shipped one; without any, classical is used).
    """

    def __init__(self, kind: str = "oracle", weights: str | None = None) -> None:
        if kind not in PERCEPTIONS:
            raise ValueError(f"perception: unknown kind {kind!r} (allowed: {', '.join(PERCEPTIONS)})")
        self.kind = kind
        self.trocar = TrocarEstimator()
        self.image = None
        if kind != "oracle":
            from app.perception.image_pipeline import ImagePerception

            self.image = ImagePerception(kind, weights)

    def reset(self) -> None:
        self.trocar.reset()
        if self.image is not None:
            self.image.reset()

    @property
    def needs_image(self) -> bool:
        """Whether this kind reads the microscope image (the oracle reads the scene instead)."""
        return self.image is not None

    def perceive(self, state: SimState, frame=None) -> Features:
        """This frame's features; ``frame``: the state's rendered frame where one is at hand
        (image kinds render it themselves otherwise)."""
        if self.image is None:
            features = oracle_features(state)
        else:
            features = self.image.perceive(state, self.trocar.estimate_px, frame)
        line = features.needle_line if self.image is None else self.image.free_needle_line
        # A stub at the window's rim gives no line to locate the trocar by (Features.needle_entering):
        # its lines all cross by the stub itself, and the estimate would stay there.
        if line is not None and features.needle_line is not None and not features.needle_entering:
            self.trocar.add(line)
        return features.with_trocar(self.trocar.estimate_px)
