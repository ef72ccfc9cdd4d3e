"""Live step rate and per-step latency: render, perceive, decide (medians over recent steps).

Perceive and decide are timed where the session calls them: the session's perceiver and
controller get an instance-level timing wrapper around ``perceive`` (``perceive_image`` for an image
perception) and ``decide`` (put back on after the dashboard switches either). Render is the
dashboard's microscope frame (render and overlays), timed by the dashboard itself.
"""

from __future__ import annotations

import functools
import statistics
import threading
import time
from collections import deque
from collections.abc import Callable
from typing import TypeVar

from app.eval.session import Session

WINDOW = 60  # samples each median is taken over
RATE_WINDOW_S = 2.0  # steps counted over this long for the rate
T = TypeVar("T")


class StepTimes:
    def __init__(self) -> None:
        self._mutex = threading.Lock()
        self._ms: dict[str, deque[float]] = {k: deque(maxlen=WINDOW) for k in ("step", "render", "perceive", "decide")}
        self._done_s: deque[float] = deque(maxlen=4 * WINDOW)

    def add(self, what: str, ms: float) -> None:
        with self._mutex:
            self._ms[what].append(ms)

    def instrument(self, session: Session) -> None:
        """Time the perceiver's ``perceive`` (``perceive_image`` for an image perception: the
        camera's frame is rendered before it) and the controller's ``decide`` from now on."""
        p = session.perceiver
        self._wrap(p, "perceive_image" if getattr(p, "needs_image", False) else "perceive", "perceive")
        self._wrap(session.controller, "decide")

    def _wrap(self, obj: object, name: str, what: str | None = None) -> None:
        """``obj.name`` timed from now on, its samples under ``what`` (default ``name``)."""
        method = getattr(obj, name)
        if getattr(method, "_eyels_timed", False):
            return

        @functools.wraps(method)
        def timed(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return method(*args, **kwargs)
            finally:
                self.add(what or name, 1e3 * (time.perf_counter() - t0))

        timed._eyels_timed = True  # type: ignore[attr-defined]
        setattr(obj, name, timed)

    def timed(self, action: Callable[[], T]) -> T:
        """Run one step-like action (a step or a jog), timing it and counting it for the rate."""
        t0 = time.perf_counter()
        result = action()
        t1 = time.perf_counter()
        self.add("step", 1e3 * (t1 - t0))
        with self._mutex:
            self._done_s.append(t1)
        return result

    def step(self, session: Session):
        return self.timed(session.step)

    def rate_steps_per_s(self) -> float:
        now = time.perf_counter()
        with self._mutex:
            recent = [t for t in self._done_s if now - t <= RATE_WINDOW_S]
        if len(recent) < 2:
            return 0.0
        return (len(recent) - 1) / max(recent[-1] - recent[0], 1e-9)

    def median_ms(self, what: str) -> float | None:
        with self._mutex:
            samples = list(self._ms[what])
        return statistics.median(samples) if samples else None

    def summary(self) -> str:
        """One line for the status panel."""
        parts = []
        for what in ("render", "perceive", "decide", "step"):
            ms = self.median_ms(what)
            parts.append(f"{what} {'—' if ms is None else f'{ms:.1f}'}")
        return f"Rate: {self.rate_steps_per_s():.0f} steps/s · latency ms (median): {', '.join(parts)}"
