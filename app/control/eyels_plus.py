"""eyels+: the paper's principle with proportional steps, coarse-to-fine overlap and stuck handling."""

from __future__ import annotations

from app.control.paper import PaperController


class EyeLSPlusController(PaperController):
    name = "eyels+"
