"""The benchmark's figures: a type with no landed episode gives a panel that says so, not a warning."""

import warnings

import pytest

import app.eval.plots as plots
from app.eval.plots import depth_error_figure, xy_error_figure, z_trajectory_figure


def _record(kind: str, outcome: str = "landed") -> dict:
    return {"controller": "paper", "target_type": kind, "outcome": outcome, "depth_error_mm": 0.3,
            "depth_to_retina_mm": 0.5, "final_tip_mm": [0.1, 0.2, -11.0], "target_mm": [0.0, 0.0, -11.3],
            "shadow_xy_error_mm": 0.2}


@pytest.mark.parametrize("records", [
    [_record("floating"), _record("retinal")],
    [_record("floating"), _record("retinal", outcome="stuck")],  # no retinal episode landed
    [],
])
def test_figures_are_written_without_warnings(tmp_path, records):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # matplotlib's "no artists with labels" included
        depth_error_figure(records, tmp_path / "depth.png")
        xy_error_figure(records, tmp_path / "xy.png")
        z_trajectory_figure({"paper": {"floating": {"z": [(-9.0, -11.5), (-9.2, -11.5)], "target_z": -9.5,
                                                    "seed": 1}}}, tmp_path / "z.png")
    for name in ("depth.png", "xy.png", "z.png"):
        assert (tmp_path / name).stat().st_size > 1000


def test_a_panel_with_no_landed_episode_says_so_and_lists_nothing(tmp_path, monkeypatch):
    figures = []
    monkeypatch.setattr(plots.plt, "close", figures.append)  # keep the figure to look at it
    xy_error_figure([_record("floating"), _record("retinal", outcome="stuck")], tmp_path / "xy.png")
    floating_needle, floating_shadow, retinal_needle, retinal_shadow = figures[0].axes
    for ax in (floating_needle, floating_shadow):
        assert [t.get_text() for t in ax.get_legend().get_texts()] == ["paper"]
    for ax in (retinal_needle, retinal_shadow):
        assert ax.get_legend() is None and [t.get_text() for t in ax.texts] == ["no landed episodes"]
