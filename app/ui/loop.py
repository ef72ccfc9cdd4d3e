"""The session loop thread: the one place that steps a :class:`Session`.

Every operator action (step, run, pause, STOP, reset, light, target, switching kinds, the shared
control's mode, jogs, hand-off and abort) goes through :class:`SessionLoop`, under one lock, so an
autorun step and an operator change never interleave. STOP clears the run flag under that lock: no
step starts after STOP returns, and a held jog button stops repeating until it is pressed afresh.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from app.config import ScenarioConfig, TargetConfig
from app.control.base import LIGHT_NEEDED
from app.errors import UserError
from app.eval.session import Session, StepRecord
from app.eval.shared_control import AUTO, SharedControl
from app.sim.state import LightCommand, NeedleCommand
from app.sim.step import StepResult
from app.ui.latency import StepTimes

MIN_SPEED_STEPS_PER_S, MAX_SPEED_STEPS_PER_S = 1.0, 1000.0

Listener = Callable[[str], None]  # called with what happened: "step", "reset", "light", ...


class SessionLoop:
    """Owns a session and its autorun thread; listeners hear about every change."""

    def __init__(self, session: Session, steps_per_s: float = 60.0) -> None:
        self.session = session
        self.lock = threading.RLock()
        self._listeners: list[Listener] = []
        self._running = threading.Event()
        self._thread: threading.Thread | None = None
        self.steps_per_s = steps_per_s
        self.stopped = False  # latched by STOP until the next Run / Step / Reset / fresh jog
        self.shared = SharedControl(session)
        self.times = StepTimes()
        self.times.instrument(session)

    # -- listeners ----------------------------------------------------------------------------
    def subscribe(self, listener: Listener) -> None:
        self._listeners.append(listener)

    def _notify(self, what: str) -> None:
        for listener in list(self._listeners):
            listener(what)

    # -- speed and state ----------------------------------------------------------------------
    @property
    def steps_per_s(self) -> float:
        return self._steps_per_s

    @steps_per_s.setter
    def steps_per_s(self, value: float) -> None:
        if not MIN_SPEED_STEPS_PER_S <= value <= MAX_SPEED_STEPS_PER_S:
            raise UserError(f"speed steps_per_s: {value:g} (allowed {MIN_SPEED_STEPS_PER_S:g}.."
                            f"{MAX_SPEED_STEPS_PER_S:g})")
        self._steps_per_s = float(value)

    @property
    def running(self) -> bool:
        return self._running.is_set()

    # -- stepping -----------------------------------------------------------------------------
    def _check_auto(self, what: str) -> None:
        if self.shared.mode != AUTO:
            raise UserError(f"{what}: the mode is {self.shared.mode} (the operator drives); "
                            "switch the mode to auto first")

    def step_once(self) -> StepRecord | None:
        with self.lock:
            self._check_auto("step")
            if self.running:
                raise UserError("step: autorun is on; pause it first")
            self.stopped = False
            rec = self.times.step(self.session)
        self._notify("step")
        return rec

    def run(self) -> bool:
        """Start autorun in the background; False when the episode is already over."""
        with self.lock:
            self._check_auto("run")
            if self.session.done:
                return False
            self.stopped = False
            if self.running:
                return True
            # A fresh flag per run: a thread of an earlier run, still sleeping out its last step's
            # share of a second, sees its own flag cleared and ends, and never steps beside this one.
            self._running = threading.Event()
            self._running.set()
            self._thread = threading.Thread(target=self._autorun, args=(self._running,), name="eyels-autorun",
                                            daemon=True)
            self._thread.start()
        self._notify("run")
        return True

    def pause(self) -> None:
        with self.lock:
            self._running.clear()
        self._notify("pause")

    def stop(self) -> None:
        """STOP: halt all motion now. Takes the lock, so an in-flight step finishes first."""
        self._running.clear()
        with self.lock:
            self._running.clear()
            self.stopped = True
        self._notify("stop")

    def _autorun(self, running: threading.Event) -> None:
        while running.is_set():
            t0 = time.perf_counter()
            with self.lock:
                if not running.is_set():
                    break
                if self.session.done:
                    running.clear()
                    break
                rec = self.times.step(self.session)
                if rec is not None and rec.decision.phase == LIGHT_NEEDED:
                    running.clear()  # the operator's turn: move the light, then Run again
            self._notify("step")
            time.sleep(max(0.0, 1.0 / self._steps_per_s - (time.perf_counter() - t0)))
        self._notify("pause")

    def run_until_done(self, max_steps: int | None = None) -> str | None:
        """Step in the calling thread until the episode ends (the headless mode)."""
        n = 0
        while not self.session.done and (max_steps is None or n < max_steps):
            with self.lock:
                self.session.step()
            n += 1
        self._notify("step")
        return self.session.outcome

    def join(self, timeout_s: float | None = None) -> None:
        t = self._thread
        if t is not None:
            t.join(timeout_s)

    # -- operator changes ---------------------------------------------------------------------
    def reset(self, scenario: ScenarioConfig | None = None) -> None:
        self.stop()
        with self.lock:
            self.session.reset(scenario)
            self.shared.reset()
            self.stopped = False
        self._notify("reset")

    # -- shared control -----------------------------------------------------------------------
    def set_mode(self, mode: str) -> None:
        """Switch who drives; leaving auto pauses autorun first (the needle stays where it is)."""
        with self.lock:
            if mode != AUTO:
                self._running.clear()
            self.shared.set_mode(mode)
        self._notify("mode")

    def jog(self, cmd: NeedleCommand, fresh: bool = True) -> StepRecord:
        """One operator jog (manual or assist mode). ``fresh``: a new press, not a held button's
        repeat; after STOP only a new press moves the needle again."""
        with self.lock:
            if self.stopped and not fresh:
                raise UserError("jog: STOP was pressed; release the button and press it again to jog")
            rec = self.times.timed(lambda: self.shared.jog(cmd))
            self.stopped = False
        self._notify("jog")
        return rec

    def _operator(self, what: str, action):
        """An operator action that ends or interrupts the approach: autorun stops first."""
        with self.lock:
            self._running.clear()
            result = action()
        self._notify(what)
        return result

    def retract_to_safe_depth(self) -> StepRecord | None:
        return self._operator("retract", self.shared.retract_to_safe_depth)

    def abort(self) -> StepRecord | None:
        return self._operator("abort", self.shared.abort)

    def hand_off(self) -> dict:
        return self._operator("hand_off", self.shared.hand_off)

    def move_light(self, cmd: LightCommand) -> StepResult:
        with self.lock:
            result = self.session.move_light(cmd)
            self.shared.refresh()  # manual and assist: the suggestion for the new shadows
        self._notify("light")
        return result

    def set_target(self, target: TargetConfig) -> None:
        with self.lock:
            self.session.set_target(target)
            self.shared.refresh(controller_reset=True)
        self._notify("target")

    def set_controller(self, name: str) -> None:
        with self.lock:
            self.session.set_controller(name)
            self.times.instrument(self.session)
            self.shared.refresh(controller_reset=True)
        self._notify("controller")

    def set_perception(self, name: str) -> None:
        with self.lock:
            self.session.set_perception(name)
            self.times.instrument(self.session)
            self.shared.refresh()
        self._notify("perception")
