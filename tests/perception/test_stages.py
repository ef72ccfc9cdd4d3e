"""Perception's corrective stages switch off by name, each where it acts, and a wrong name is refused."""

from __future__ import annotations

import pytest

from app.errors import UserError
from app.perception.extract import ExtractConfig
from app.perception.image_pipeline import ImagePerception
from app.perception.stages import STAGES, STAGES_ENV, extract_config, stages_off


def test_a_name_not_listed_is_refused_with_the_allowed_ones() -> None:
    with pytest.raises(UserError, match=f"{STAGES_ENV}: unknown stage 'probecut' \\(allowed: redraw, probe_cut"):
        stages_off("redraw, probecut")


def test_the_environment_names_the_stages_off(monkeypatch) -> None:
    monkeypatch.setenv(STAGES_ENV, "light_beyond_end,smoothing")
    assert stages_off() == {"light_beyond_end", "smoothing"}
    p = ImagePerception("classical")
    assert not p.cfg.check_light_beyond and not p.smooth
    assert p.cfg.target_shadow_apart and p.cfg.rim_cut
    monkeypatch.delenv(STAGES_ENV)
    assert stages_off() == frozenset()
    assert ImagePerception("classical").cfg == ExtractConfig()


def test_every_masks_to_features_stage_has_its_own_switch() -> None:
    on = ExtractConfig()
    changed = {s for s in STAGES if extract_config(frozenset({s})) != on}
    assert changed == {"shadow_cap_fit", "shadow_axis_tip", "light_beyond_end", "target_shadow_apart",
                       "target_rim_apart", "rim_cut"}


def test_the_yolo_segmenters_stages_switch_off() -> None:
    p = ImagePerception("yolo", off=frozenset({"redraw", "probe_cut", "needle_fallback"}))
    seg = p.segmenter.inner
    assert not seg.refine_edges and not seg.cut_probe and seg.needle_fallbacks == ()
    on = ImagePerception("yolo", off=frozenset()).segmenter.inner
    assert on.refine_edges and on.cut_probe and len(on.needle_fallbacks) == 2


def test_a_perceiver_leaves_out_the_stages_it_is_given() -> None:
    from app.perception.pipeline import Perceiver

    p = Perceiver("classical", off="shadow_cap_fit, smoothing")
    assert not p.image.cfg.shadow_cap_fit and not p.image.smooth
    with pytest.raises(UserError, match="unknown stage 'smooth'"):
        Perceiver("classical", off="smooth")
    with pytest.raises(UserError, match="unknown stage 'bogus'"):
        ImagePerception("classical", off={"bogus"})
