"""The session's perception of the simulated scene: the oracle, or images with the operator's marks.

``oracle`` reads the simulator's truth, as the paper's simulation study did; the image kinds get the
camera's image and the simulated operator's marks (the scene's target, its shadow and the light tip,
where an operator would click) and see nothing else (:class:`app.perception.pipeline.Perceiver`).
"""

from __future__ import annotations

from app.eval.oracle import oracle_features
from app.perception.features import Features
from app.perception.marks import MARK_NAMES, Marks
from app.perception.pipeline import IMAGE_PERCEPTIONS, MASKS_KIND, Perceiver, with_trocar
from app.perception.trocar import TrocarEstimator
from app.sim.observe import keypoints
from app.sim.render import MicroscopeFrame, render
from app.sim.state import SimState
from app.sim.world import SimWorld

PERCEPTIONS = ("oracle", *IMAGE_PERCEPTIONS)


def scene_marks(state: SimState) -> Marks:
    """The marks an operator makes in the frame of ``state``: where its key points are seen."""
    kps = keypoints(state)
    return Marks({name: kps[name] for name in MARK_NAMES}, state.target_type)


class SimOperator:
    """The simulated operator: marks the scene's target, target shadow and light tip."""

    def __init__(self, world: SimWorld) -> None:
        self.world = world

    def marks(self) -> Marks:
        return scene_marks(self.world.state)


class ScenePerceiver:
    """Perception by kind (:data:`PERCEPTIONS`), or an image :class:`Perceiver` of your own."""

    def __init__(self, kind: str = "oracle", weights: str | None = None, perceiver: Perceiver | None = None) -> None:
        if perceiver is None and kind not in PERCEPTIONS:
            raise ValueError(f"perception: unknown kind {kind!r} (allowed: {', '.join(PERCEPTIONS)})")
        if perceiver is None and kind != "oracle":
            perceiver = Perceiver(kind, weights)
        self.images = perceiver
        self.kind = kind if perceiver is None else perceiver.kind
        self.trocar = TrocarEstimator() if perceiver is None else perceiver.trocar

    @property
    def needs_image(self) -> bool:
        return self.images is not None

    @property
    def image(self):
        """The image perception's per-frame state (its last image and masks, timings), or None."""
        return None if self.images is None else self.images.image

    def reset(self) -> None:
        self.trocar.reset()
        if self.images is not None:
            self.images.reset()

    def perceive(self, state: SimState, frame: MicroscopeFrame | None = None) -> Features:
        """The features of ``state`` (an image kind renders it, unless its ``frame`` is given)."""
        if self.images is None:
            f = oracle_features(state)
            return with_trocar(self.trocar, f, f.needle_line)
        frame = frame if frame is not None else render(state)
        return self.perceive_image(frame.image, scene_marks(state), frame.masks)

    def perceive_image(self, image, marks: Marks, masks=None) -> Features:
        """An image kind's features of one image; ``masks`` (the true ones) reach ``oracle-masks`` only."""
        return self.images.perceive(image, marks, masks if self.kind == MASKS_KIND else None)
