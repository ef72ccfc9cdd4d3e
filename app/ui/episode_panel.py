"""Record an episode, replay it in the dashboard, save it as JSON, export its microscope video."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import viser

from app.errors import UserError
from app.eval.session import StepRecord
from app.ui.control_lock import Guard, notify
from app.ui.loop import SessionLoop
from app.ui.recorder import Player, Recorder, Recording, export_video

OUT_DIR = Path("out")


class EpisodePanel:
    """``show_record`` draws one recorded step; ``frame_of`` renders one for the video."""

    def __init__(self, server: viser.ViserServer, loop: SessionLoop, guard: Guard,
                 show_record: Callable[[StepRecord | None], None],
                 frame_of: Callable[[StepRecord], object], out_dir: Path = OUT_DIR) -> None:
        self.loop, self.out_dir, self.frame_of = loop, Path(out_dir), frame_of
        self.recorder = Recorder()
        self.player = Player(show_record, on_end=lambda: show_record(None))
        gui = server.gui
        with gui.add_folder("Episode", expand_by_default=False):
            self.record = gui.add_checkbox("Record", initial_value=False)
            self.replay = gui.add_button("Replay last recording")
            self.stop_replay = gui.add_button("Stop replay")
            self.save = gui.add_button("Save recording (JSON)")
            self.video = gui.add_button("Export microscope video")
            self.info = gui.add_markdown("No recording yet.")
        self.record.on_update(guard(self._record, revert=self._show_record_box))
        self.replay.on_click(guard(self._replay, anyone=True))
        self.stop_replay.on_click(guard(lambda e: self.player.stop(), anyone=True))
        self.save.on_click(guard(self._save, anyone=True))
        self.video.on_click(guard(self._video, anyone=True))
        loop.subscribe(self._on_loop)

    def _on_loop(self, what: str) -> None:
        if self.recorder.recording:
            if what == "reset":  # a new episode: keep the old one, start afresh
                self._stop_recording()
                self._start_recording()
            else:  # a step, a jog, or an operator event (logged by the shared control)
                history = self.loop.session.history
                self.recorder.add(history[-1] if history else None)

    def _start_recording(self) -> None:
        s = self.loop.session
        self.recorder.start(s.scenario, s.state, self.loop.shared.events)

    def _stop_recording(self) -> Recording | None:
        rec = self.recorder.stop()
        if rec is not None:
            self.info.content = f"Recorded {len(rec)} steps."
        return rec

    def _show_record_box(self) -> None:
        self.record.value = self.recorder.recording

    def _record(self, event) -> None:
        if self.record.value:
            self._start_recording()
            self.info.content = "Recording…"
        else:
            self._stop_recording()

    def _last(self) -> Recording:
        if self.recorder.recording:
            self._stop_recording()
            self.record.value = False
        if self.recorder.last is None:
            raise UserError("replay: nothing recorded yet (tick Record, then Step or Run)")
        return self.recorder.last

    def _replay(self, event) -> None:
        rec = self._last()
        self.loop.pause()
        self.player.play(rec, self.loop.steps_per_s)

    def _save(self, event) -> None:
        path = self._last().save(self.out_dir / "recordings" / f"episode-{time.strftime('%Y%m%d-%H%M%S')}.json")
        self.info.content = f"Saved {path}"
        notify(event.client, "Saved", str(path), color="green")

    def _video(self, event) -> None:
        rec = self._last()
        base = self.out_dir / "videos" / f"episode-{time.strftime('%Y%m%d-%H%M%S')}"
        path = export_video((self.frame_of(r) for r in rec.records), base, fps=20.0)
        self.info.content = f"Video: {path} ({len(rec)} frames)"
        notify(event.client, "Video exported", str(path), color="green")
