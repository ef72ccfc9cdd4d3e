"""The corrective stages of image perception, by name, so that each can be switched off and
judged (issue 33: "stages earn their place"; ``benchmarks/parts_ablation.py --stages``).

Every stage is on by default. ``EYELS_PERCEPTION_OFF=stage,stage`` (or ``stages_off("…")``)
switches the named ones off for every image perception made in that process and its benchmark
workers. A name not listed here is refused.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import replace

from app.errors import UserError
from app.perception.extract import ExtractConfig

STAGES_ENV = "EYELS_PERCEPTION_OFF"
# name → what it does (the YOLO segmenter's first three; the rest act on any segmenter's masks)
STAGES: dict[str, str] = {
    "redraw": "coarse mask edges redrawn on the image's own pixels (refine.py)",
    "probe_cut": "the light probe's glowing end cut out of the needle mask (past_probe.py)",
    "needle_fallback": "thresholds asked for a needle where the model sees none (classical.py)",
    "shadow_cap_fit": "the shadow's tip from its round end cap (mask_features.py)",
    "shadow_axis_tip": "the shadow's tip where its axis crosses the light ray (extract.on_light_ray)",
    "light_beyond_end": "a shadow end with no lit fundus beyond it taken for a cut (shadow_end.py)",
    "target_shadow_apart": "a floating target's shadow cut out of the needle's (target_shadow.py)",
    "target_rim_apart": "a retinal target's dark rim cut out of the needle's shadow (target_rim.py)",
    "rim_cut": "a shadow cut along the window's rim not taken for the tip's (extract.cut_along_rim)",
    "smoothing": "tips and directions smoothed over frames (smoothing.py)",
}
# ExtractConfig's switch for each stage that lives in the masks → features step
_EXTRACT_FIELDS = {"shadow_cap_fit": "shadow_cap_fit", "shadow_axis_tip": "shadow_axis_tip",
                   "light_beyond_end": "check_light_beyond", "target_shadow_apart": "target_shadow_apart",
                   "target_rim_apart": "target_rim_apart", "rim_cut": "rim_cut"}


def stages_off(spec: str | Iterable[str] | None = None) -> frozenset[str]:
    """The stages named in ``spec`` (comma-separated, or the names; default: $EYELS_PERCEPTION_OFF,
    else none)."""
    spec = os.environ.get(STAGES_ENV, "") if spec is None else spec
    names = frozenset(s.strip() for s in (spec.split(",") if isinstance(spec, str) else spec) if s.strip())
    unknown = sorted(names - STAGES.keys())
    if unknown:
        raise UserError(f"{STAGES_ENV}: unknown stage {unknown[0]!r} (allowed: {', '.join(STAGES)})")
    return names


def extract_config(off: frozenset[str], base: ExtractConfig | None = None) -> ExtractConfig:
    """``base`` (default :class:`ExtractConfig`) with the masks → features stages in ``off`` switched off."""
    return replace(base or ExtractConfig(), **{_EXTRACT_FIELDS[s]: False for s in off if s in _EXTRACT_FIELDS})
