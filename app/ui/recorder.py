"""Episodes kept for later: record the session's steps, replay them, export the microscope video."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from app.config import ScenarioConfig
from app.errors import UserError
from app.eval.session import StepRecord
from app.eval.shared_control import ControlEvent
from app.sim.state import SimState

# mp4v plays almost everywhere; MJPG in .avi is the fallback every OpenCV build can write.
CODECS = (("mp4v", ".mp4"), ("MJPG", ".avi"))


@dataclass
class Recording:
    """One recorded stretch of an episode: where it started, every step after (manual jogs are
    steps too, their decision's phase the mode they came from), and the operator's events (mode
    switches, hand-off, retraction, abort: :class:`app.eval.shared_control.ControlEvent`)."""

    scenario: ScenarioConfig
    initial: SimState
    records: list[StepRecord] = field(default_factory=list)
    events: list[ControlEvent] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.records)

    def to_json(self) -> dict:
        return {"scenario": self.scenario.model_dump(mode="json"),
                "steps": [r.to_json() for r in self.records],
                "events": [e.to_json() for e in self.events]}

    def save(self, path: str | Path) -> Path:
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(json.dumps(self.to_json()) + "\n")
        return p


class Recorder:
    """Collects step records between :meth:`start` and :meth:`stop`."""

    def __init__(self) -> None:
        self.current: Recording | None = None
        self.last: Recording | None = None
        self._log: list[ControlEvent] = []
        self._log_from = 0

    @property
    def recording(self) -> bool:
        return self.current is not None

    def start(self, scenario: ScenarioConfig, state: SimState, events: list[ControlEvent] | None = None) -> None:
        """Start recording; ``events`` is the operator's event log (a list that grows), whose new
        entries are recorded too."""
        self.current = Recording(scenario, state)
        self._log = events if events is not None else []
        self._log_from = len(self._log)

    def add(self, record: StepRecord | None) -> None:
        cur = self.current
        if cur is None:
            return
        cur.events = self._log[self._log_from:]
        if record is not None and (not cur.records or cur.records[-1] is not record):
            cur.records.append(record)

    def stop(self) -> Recording | None:
        if self.current is not None:
            self.current.events = self._log[self._log_from:]
        rec, self.current = self.current, None
        if rec is not None and rec.records:
            self.last = rec
        return rec


def export_video(frames_rgb: Iterable[np.ndarray], path: str | Path, fps: float = 20.0) -> Path:
    """Write (H, W, 3) uint8 RGB frames to a video; returns the file written (suffix per codec)."""
    if not 0 < fps <= 240:
        raise UserError(f"video fps: {fps:g} (allowed 0 < fps ≤ 240)")
    frames = iter(frames_rgb)
    first = next(frames, None)
    if first is None:
        raise UserError("video: the recording has no frames")
    h, w = first.shape[:2]
    base = Path(path)
    base.parent.mkdir(parents=True, exist_ok=True)
    for fourcc, suffix in CODECS:
        out = base.with_suffix(suffix)
        writer = cv2.VideoWriter(str(out), cv2.VideoWriter_fourcc(*fourcc), fps, (w, h))
        if writer.isOpened():
            break
        writer.release()
    else:
        raise UserError(f"video: no codec available to write {base}")
    try:
        for frame in (first, *frames):
            writer.write(cv2.cvtColor(np.ascontiguousarray(frame), cv2.COLOR_RGB2BGR))
    finally:
        writer.release()
    return out


class Player:
    """Replays a recording in a thread, calling ``show(record)`` at ``steps_per_s``."""

    def __init__(self, show: Callable[[StepRecord], None], on_end: Callable[[], None]) -> None:
        self._show, self._on_end = show, on_end
        self._playing = threading.Event()
        self._thread: threading.Thread | None = None

    @property
    def playing(self) -> bool:
        return self._playing.is_set()

    def play(self, recording: Recording, steps_per_s: float) -> None:
        self.stop()
        self._playing.set()
        self._thread = threading.Thread(target=self._run, args=(recording, steps_per_s),
                                        name="eyels-replay", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._playing.clear()
        t = self._thread
        if t is not None and t is not threading.current_thread():
            t.join(2.0)

    def _run(self, recording: Recording, steps_per_s: float) -> None:
        for record in recording.records:
            if not self._playing.is_set():
                break
            t0 = time.perf_counter()
            self._show(record)
            time.sleep(max(0.0, 1.0 / steps_per_s - (time.perf_counter() - t0)))
        self._playing.clear()
        self._on_end()
