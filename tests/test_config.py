import json

import pytest
from pydantic import ValidationError

from app.cli import main
from app.config import ScenarioConfig, ScenarioError, dump_scenario, load_scenario, parse_scenario
from app.sim import sample_scenario


def test_defaults_follow_design():
    c = ScenarioConfig()
    assert c.eye.radius_mm == 12.0 and c.eye.limbus_radius_mm == 6.0
    assert abs(c.eye.limbus_z_mm - 10.392) < 1e-3
    assert c.needle.outer_diameter_mm == 0.64 and c.light.cone_half_angle_deg == 40.0
    assert c.camera.width_px == c.camera.height_px == 1024


@pytest.mark.parametrize("suffix", [".json", ".yaml"])
def test_round_trip(tmp_path, suffix):
    cfg = sample_scenario(11)
    path = tmp_path / f"s{suffix}"
    dump_scenario(cfg, path)
    assert load_scenario(path) == cfg


def test_frozen_and_unknown_fields():
    c = ScenarioConfig()
    with pytest.raises(ValidationError):
        c.eye = None  # type: ignore[misc]
    with pytest.raises(ScenarioError, match="colour"):
        parse_scenario({"eye": {"colour": "blue"}})


OUT_OF_EYE_POSE = {"r_mm": 19.0, "theta_h_deg": -150.0, "theta_v_deg": -30.0}


@pytest.mark.parametrize(
    "data, field, allowed",
    [
        ({"light": {"pose": OUT_OF_EYE_POSE}}, "light.pose", "allowed > 0"),
        ({"needle": {"pose": {**OUT_OF_EYE_POSE, "theta_h_deg": -10.0}}}, "needle.pose", "allowed > 0"),
        ({"target": {"type": "floating", "position_mm": [0, 0, -13]}}, "target.position_mm", "allowed < 12"),
        ({"target": {"type": "retinal", "position_mm": [0, 0, -11]}}, "target.position_mm", "allowed 12 ± 0.05"),
        ({"target": {"type": "floating", "position_mm": [0, 0, -11.85]}}, "target.position_mm", "allowed >"),
        ({"target": {"type": "retinal", "position_mm": [9.5, 0, -7.3282]}}, "target.position_mm", "limbus"),
        ({"light": {"pose": {"r_mm": 3.0, "theta_h_deg": -30, "theta_v_deg": -20}},
          "target": {"type": "floating", "position_mm": [0, 0, 8.0]}}, "light.pose", "above the target"),
        ({"eye": {"radius_mm": 0}}, "eye.radius_mm", "greater than 0"),
        ({"needle": {"outer_diameter_mm": -1}}, "needle.outer_diameter_mm", "greater than 0"),
        ({"light": {"cone_half_angle_deg": 95}}, "light.cone_half_angle_deg", "less than 90"),
        ({"needle": {"pose": {"r_mm": -2, "theta_h_deg": 0, "theta_v_deg": 0}}}, "needle.pose.r_mm", "greater than or equal to 0"),
        ({"eye": {"limbus_radius_mm": 13}}, "eye.limbus_radius_mm", "smaller than"),
    ],
)
def test_validation_names_field_and_range(data, field, allowed):
    with pytest.raises(ScenarioError) as e:
        parse_scenario(data)
    msg = str(e.value)
    assert field in msg and allowed in msg and "\n" not in msg


def test_bad_scenario_file_exits_2(tmp_path, capsys):
    p = tmp_path / "bad.json"
    p.write_text(json.dumps({"target": {"type": "floating", "position_mm": [0, 0, -13]}}))
    assert main(["scene", "--scenario", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert "target.position_mm" in err and len(err.splitlines()) == 1
    p.write_text("{not json")
    assert main(["scene", "--scenario", str(p)]) == 2
    assert main(["scene", "--scenario", str(tmp_path / "missing.yaml")]) == 2
