"""The microscope renderer: image + ground-truth masks + key points of any :class:`SimState`."""

from __future__ import annotations

from functools import lru_cache

from app.sim.render.randomization import Appearance, Randomization
from app.sim.render.renderer import MASK_CLASSES, MicroscopeFrame, Renderer
from app.sim.state import SimState


@lru_cache(maxsize=4)
def _renderer(fundus_path: str | None) -> Renderer:
    return Renderer(fundus_path)


@lru_cache(maxsize=2)
def cached_renderer(randomize: bool = True) -> Renderer:
    """This process's renderer for randomised frames (datasets, held-out sets): a worker builds its
    views and fundus textures once and keeps them for all the frames it renders."""
    return Renderer(randomization=Randomization() if randomize else None)


def render(state: SimState, fundus_path: str | None = None) -> MicroscopeFrame:
    """Render with a cached plain (unrandomised) :class:`Renderer`."""
    return _renderer(fundus_path).render(state)


__all__ = ["MASK_CLASSES", "Appearance", "MicroscopeFrame", "Randomization", "Renderer", "cached_renderer", "render"]
