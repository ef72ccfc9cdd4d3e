"""The paper's failure case (Fig. "diffcase"), detected from image features only.

When the light tip, the needle and its shadow are almost collinear, the shadow either hides under
the needle or its line runs along the light→target ray, so p_esp (their intersection) is
undefined or ill-conditioned: an angle error δ moves it by about d·δ/sin. The controllers then
stop the needle and ask for the light ("light_correction_needed") instead of guessing. Both
"paper" and "eyels+" use these functions, so they agree on when that happens.
"""

from __future__ import annotations

import math

from app.control.measure import Measures
from app.perception.features import Features

MAX_ESP_PX = 1e5  # an intersection this far away is numerically meaningless
# A shadow tip that may not be the tip's (Features.needle_shadow_maybe_hidden) counts as met with
# the tip when read within this many σ_app: the last stretch above the retina. Farther out the
# needle covers that much of the light ray only when light and needle are nearly in line, which
# the overlap case below handles (stopping there far from the retina lost seed 1826701614).
MAYBE_HIDDEN_REACH = 2.0
# The retina where the tip's shadow must fall lit at less than this share of the light spot
# (Features.needle_tip_light_share): too dark to show a shadow. Measured on 300 held-out renders
# with the shipped YOLO weights: 23 frames below it, 21 with no shadow found; the contact of yolo
# seed 319577159 came down at shares of 0.08-0.12.
DARK_TIP_SHARE = 0.15
OVERLAP_WHY = {
    "hidden": "The needle shadow hides under the needle: move the light to separate them.",
    "collinear": "Light, needle and its shadow are almost in line: move the light to separate them.",
    "unlit": "The target's shadow is not lit: move the light over the target.",
    "stays_hidden": ("The needle shadow went under the needle and has not come out while it backed away: "
                     "move the light to separate them."),
    "dark": ("The retina where the needle tip's shadow must fall is too dark to show it, so nothing would "
             "warn of the retina: move the light toward the needle tip."),
}


def light_tip_distance_px(f: Features) -> float:
    """The light tip's distance from the needle tip in the image (0 without a needle tip)."""
    return 0.0 if f.needle_tip_px is None else math.hypot(*(f.needle_tip_px - f.light_tip_px))


def light_needle_sin(f: Features) -> float | None:
    """|sin| between the ray light tip → needle tip and the needle line (0 = in line), None if unseen."""
    if f.needle_tip_px is None or f.needle_line is None:
        return None
    lx, ly = float(f.light_tip_px[0]), float(f.light_tip_px[1])
    nx, ny = float(f.needle_tip_px[0]), float(f.needle_tip_px[1])
    dist = math.hypot(nx - lx, ny - ly)
    if not math.isfinite(dist) or dist < 1e-9:
        return 0.0
    d = f.needle_line.direction
    return abs((nx - lx) * float(d[1]) - (ny - ly) * float(d[0])) / dist


def shadow_hidden_by_needle(f: Features, collinear_sin: float) -> bool:
    """Light tip, needle tip and needle line almost collinear: the shadow falls under the needle."""
    s = light_needle_sin(f)
    return s is not None and s < collinear_sin


def maybe_met(f: Features, gap_px: float | None, sigma_app_px: float) -> bool:
    """The shadow tip seen, ``gap_px`` from the tip, may not be the tip's, which may be under the
    needle, near the retina: tip and shadow may already have met."""
    return f.needle_shadow_maybe_hidden and gap_px is not None and gap_px <= MAYBE_HIDDEN_REACH * sigma_app_px


def tip_in_dark(f: Features) -> bool:
    """The retina where the tip's shadow must fall is too dark for a shadow to be seen there
    (False where perception does not read it: the oracle)."""
    share = f.needle_tip_light_share
    return share is not None and share < DARK_TIP_SHARE and f.needle_tip_px is not None


def dark_near_target(f: Features, near_px: float) -> bool:
    """The tip within ``near_px`` of the target, in the dark (:func:`tip_in_dark`): the one test of
    the "dark" case, for controllers and guard."""
    return tip_in_dark(f) and math.hypot(*(f.needle_tip_px - f.target_px)) <= near_px


def esp_ill_conditioned(m: Measures, collinear_sin: float) -> bool:
    """p_esp cannot be trusted: no intersection, a near-parallel one, or a non-finite one."""
    if m.d_lp_esp_px is None or not math.isfinite(m.d_lp_esp_px) or abs(m.d_lp_esp_px) > MAX_ESP_PX:
        return True
    return m.esp_sin is not None and m.esp_sin < collinear_sin


def overlap_case(f: Features, m: Measures, collinear_sin: float, shadow_seen: bool, near_px: float,
                 dark: bool = True) -> str | None:
    """Which light problem this frame shows: "unlit", "hidden", "dark" (only when ``dark``: the part
    ``dark_retina``), "collinear", or None.

    "hidden" and "dark" (no shadow, and the retina where it must fall too dark to show one) need
    the tip within ``near_px`` of the target: farther away, shadow enabling brings the shadow out
    first, often into the spot, which the light aims at the target. "hidden" also needs a shadow
    seen before (a shadow never enabled is not hidden).
    """
    if f.target_shadow_px is None:
        return "unlit"
    if m.d_n_ns_px is None:
        if m.d_n_t_px > near_px:
            return None
        if shadow_seen and shadow_hidden_by_needle(f, collinear_sin):
            return "hidden"
        return "dark" if dark and dark_near_target(f, near_px) else None
    return "collinear" if esp_ill_conditioned(m, collinear_sin) else None
