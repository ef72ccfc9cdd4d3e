"""``eyels autorun``: exit codes, phase printout and the JSONL trace."""

from __future__ import annotations

import json

import pytest

from app.cli import main


def test_landed_episode_exits_0_and_writes_a_trace(tmp_path, capsys):
    trace = tmp_path / "t.jsonl"
    assert main(["autorun", "--seed", "3", "--controller", "eyels+", "--trace", str(trace)]) == 0
    out = capsys.readouterr().out
    assert "horizontal_alignment" in out and "outcome landed" in out
    rows = [json.loads(line) for line in trace.read_text().splitlines()]
    assert rows[-1]["decision"]["phase"] == "landed" and rows[-1]["decision"]["done"]
    assert [r["step"] for r in rows] == list(range(len(rows)))
    assert {"needle_pose", "features", "decision"} <= set(rows[0])


def test_user_target_retinal_snaps_onto_the_retina(capsys):
    assert main(["autorun", "--seed", "3", "--target", "1,1,0", "--type", "retinal", "--controller", "eyels+"]) == 0
    assert "retinal target at (1.000, 1.000, -11.916)" in capsys.readouterr().out


def test_not_landed_exits_1(capsys):
    assert main(["autorun", "--seed", "3", "--max-steps", "10"]) == 1
    assert "outcome stuck" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--target", "0,0,-20"], "target is outside the eye"),
        (["--target", "0,9,-5"], "not visible through the limbus"),
        (["--target", "a,b"], "--target: 'a,b' must be three numbers"),
        (["--controller", "pid"], "--controller: unknown 'pid'"),
        (["--perception", "x"], "--perception: unknown 'x'"),
        (["--max-steps", "0"], "--max-steps: 0 must be positive"),
    ],
)
def test_bad_input_exits_2_with_one_line(argv, message, capsys):
    assert main(["autorun", "--seed", "3", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
