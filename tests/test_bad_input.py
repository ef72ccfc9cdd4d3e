"""Every command refuses bad input with exit status 2 and one line naming the field, changing nothing."""

import json

import pytest

from app.cli import main
from app.config import ScenarioConfig

GOOD = ScenarioConfig().model_dump(mode="json")


def _write(tmp_path, name: str, text: str) -> str:
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def _scenario(tmp_path, **changes) -> str:
    data = json.loads(json.dumps(GOOD))
    for dotted, value in changes.items():
        node = data
        *path, last = dotted.split(".")
        for k in path:
            node = node[k]
        node[last] = value
    return _write(tmp_path, "s.json", json.dumps(data))


CASES = [
    # (argv builder, text the one-line reason must name)
    (lambda t: ["scene", "--scenario", str(t / "missing.json")], "cannot read scenario file"),
    (lambda t: ["scene", "--scenario", _write(t, "b.json", "{not json")], "not valid json"),
    (lambda t: ["scene", "--scenario", _write(t, "l.yaml", "- a\n")], "mapping of fields"),
    (lambda t: ["scene", "--scenario", _scenario(t, **{"eye.radius_mm": -1})], "eye.radius_mm"),
    (lambda t: ["scene", "--scenario", _scenario(t, **{"light.cone_half_angle_deg": 120})], "cone_half_angle_deg"),
    (lambda t: ["scene", "--scenario", _write(t, "u.json", '{"wobble": 1}')], "wobble"),
    (lambda t: ["scene", "--seed", "-1"], "--seed"),
    (lambda t: ["dataset", "--n", "2", "--seed", "-1", "--out", str(t / "ds")], "--seed"),
    (lambda t: ["render", "--seed", "0", "--fundus", _write(t, "f.png", "garbage"), "--out", str(t / "o.png")],
     "not a readable image"),
    (lambda t: ["render", "--seed", "0", "--fundus", str(t / "none.png"), "--out", str(t / "o.png")], "fundus"),
    (lambda t: ["dataset", "--n", "0", "--out", str(t / "ds")], "--n"),
    (lambda t: ["bench-render", "--n", "0"], "--n"),
    (lambda t: ["serve", "--port", "99999", "--headless"], "--port"),
    (lambda t: ["serve", "--controller", "nope", "--headless"], "controller"),
    (lambda t: ["serve", "--scenario", _scenario(t, **{"target.position_mm": [0, 0, -20]}), "--headless"],
     "target.position_mm"),
    (lambda t: ["train-seg", "--data", str(t / "none.yaml"), "--out", str(t / "tr"), "--epochs", "0"], "--epochs"),
    (lambda t: ["seg-eval", "--weights", str(t / "none.pt"), "--n", "2"], "--weights"),
    (lambda t: ["seg-eval", "--weights", _write(t, "bad.pt", "not a model"), "--n", "2"], "weights"),
    (lambda t: ["feat-eval", "--weights", _write(t, "bad.pt", "not a model"), "--n", "1", "--segmenter", "yolo"],
     "weights"),
    (lambda t: ["bench-perception", "--perception", "nope", "--n", "1"], "--perception"),
    (lambda t: ["seg-runtime", "--weights", str(t / "none.pt")], "--weights"),
    (lambda t: ["seg-runtime", "--imgsz", "300"], "--imgsz"),
    (lambda t: ["autorun", "--target", "0,0", "--type", "floating"], "--target"),
    (lambda t: ["autorun", "--target", "5.9,0,-11", "--type", "floating"], "target.position_mm"),
    # a target the needle cannot reach from its trocar (insertion range too short)
    (lambda t: ["autorun", "--scenario", _scenario(t, **{"needle.limits.r_max_mm": 12.0})], "unreachable"),
    (lambda t: ["autorun", "--faults", "dropout=3"], "dropout"),
    (lambda t: ["autorun", "--light-move", "step=3,dh_deg=abc"], "dh_deg"),
    (lambda t: ["autorun", "--light-move", "step=3,dh_deg=500"], "dh_deg"),
    (lambda t: ["autorun", "--light-move", "dh_deg=5"], "step"),
    (lambda t: ["autorun", "--light-script", str(t / "none.txt")], "--light-script"),
    (lambda t: ["autorun", "--max-steps", "0"], "--max-steps"),
    (lambda t: ["autorun", "--controller", "nope"], "--controller"),
    (lambda t: ["bench", "--n", "0", "--out", str(t / "b")], "--n"),
    (lambda t: ["bench", "--n", "2", "--workers", "0", "--out", str(t / "b")], "--workers"),
    (lambda t: ["bench", "--n", "2", "--faults", "wobble=1", "--out", str(t / "b")], "wobble"),
    (lambda t: ["faults-sweep", "--n", "2", "--levels", "dropout=0.1;jitter_px=-1"], "jitter_px"),
    (lambda t: ["faults-sweep", "--n", "2", "--controller", "nope"], "--controller"),
]


@pytest.mark.parametrize(("argv", "names"), CASES, ids=[f"{i:02d}" for i in range(len(CASES))])
def test_bad_input_exit_2_one_line(argv, names, tmp_path, capsys):
    args = argv(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"eyels {args[0]}: error: ")
    assert names in err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing written


def test_a_wrong_perception_stage_in_the_environment_is_refused_first(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("EYELS_PERCEPTION_OFF", "redraw,probecut")
    assert main(["bench", "--n", "1", "--perception", "classical", "--out", str(tmp_path / "b")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [err[0]] and "EYELS_PERCEPTION_OFF: unknown stage 'probecut'" in err[0]
    assert not (tmp_path / "b").exists()
