import json

import cv2
import numpy as np
import pytest

from app.config import ScenarioConfig
from app.errors import UserError
from app.eval.session import Session
from app.sim.state import NeedleCommand
from app.ui.loop import SessionLoop
from app.ui.recorder import Player, Recorder, export_video


def _recorded(n_steps: int):
    loop = SessionLoop(Session(ScenarioConfig(), stop_on_light_correction=False))
    rec = Recorder()
    rec.start(loop.session.scenario, loop.session.state)
    loop.subscribe(lambda what: rec.add(loop.session.history[-1] if loop.session.history else None))
    for _ in range(n_steps):
        loop.step_once()
    return rec.stop()


def test_recording_keeps_every_step_once_and_saves(tmp_path):
    recording = _recorded(5)
    assert [r.step_index for r in recording.records] == [0, 1, 2, 3, 4]
    data = json.loads(recording.save(tmp_path / "ep.json").read_text())
    assert len(data["steps"]) == 5 and data["scenario"]["name"] == "default"


def test_replay_shows_every_recorded_step(tmp_path):
    recording = _recorded(4)
    shown, ended = [], []
    player = Player(shown.append, lambda: ended.append(True))
    player.play(recording, steps_per_s=200.0)
    player._thread.join(5.0)
    assert shown == recording.records and ended == [True]


def test_video_export_writes_readable_frames(tmp_path):
    frames = [np.full((96, 128, 3), 20 * i, np.uint8) for i in range(6)]
    path = export_video(frames, tmp_path / "ep", fps=10.0)
    cap = cv2.VideoCapture(str(path))
    n = 0
    while True:
        ok, frame = cap.read()
        if not ok:
            break
        assert frame.shape == (96, 128, 3)
        n += 1
    cap.release()
    assert n == 6


def test_video_of_nothing_is_refused(tmp_path):
    with pytest.raises(UserError, match="no frames"):
        export_video([], tmp_path / "ep")


def test_a_recording_keeps_manual_jogs_and_mode_switches(tmp_path):
    loop = SessionLoop(Session(ScenarioConfig(), stop_on_light_correction=False))
    rec = Recorder()
    rec.start(loop.session.scenario, loop.session.state, loop.shared.events)
    loop.subscribe(lambda what: rec.add(loop.session.history[-1] if loop.session.history else None))
    loop.step_once()
    loop.set_mode("manual")
    loop.jog(NeedleCommand(0.0, 1.0, 0.0))
    loop.set_mode("auto")
    loop.hand_off()
    data = json.loads(rec.stop().save(tmp_path / "ep.json").read_text())
    assert [s["decision"]["phase"] for s in data["steps"]][1:] == ["manual"]
    assert data["steps"][1]["applied"] == {"dr_mm": 0.0, "dh_deg": 1.0, "dv_deg": 0.0}
    assert [(e["kind"], e.get("mode"), e["step"]) for e in data["events"]] == [
        ("mode", "manual", 1), ("mode", "auto", 2), ("hand_off", None, 2)]
    assert data["events"][-1]["xy_error_mm"] >= 0.0
