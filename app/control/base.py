"""The controller's interface: image features in, one decision (with its reasons) out."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

from app.perception.features import Features
from app.sim.state import NeedleCommand

if TYPE_CHECKING:
    from app.control.guard import SafetyModel

# The phases the rest of the system acts on (the session, the light corrector, the dashboard).
LIGHT_NEEDED = "light_correction_needed"  # the controller stops for the light to be moved
CORRECTING = "light_correction"  # the light probe is being moved (issue 7), the needle holds
STUCK = "stuck"  # the controller's own stop for the surgeon (done)

# Phases a decision can report (the paper's major steps plus the ways an approach can stop).
PHASES = (
    "horizontal_alignment",
    "shadow_enabling",
    "shadow_alignment",
    "insertion",
    "safety",
    "landed",
    LIGHT_NEEDED,
    CORRECTING,
    "perception_lost",  # the watchdog holds, then retracts
    "awaiting_frame",  # the watchdog holds until a frame shows the last motion (latency)
    "no_needle",
    STUCK,
)
STOP = NeedleCommand()


@dataclass(frozen=True)
class Decision:
    phase: str
    situation: str | None  # the paper's Fig. case_analysis "a".."f", "safety", or None
    command: NeedleCommand
    numbers: dict[str, float] = field(default_factory=dict)  # the measurements that led to it
    explanation: str = ""  # one sentence a surgeon can read
    done: bool = False  # handed off to iOCT (landed) or given up

    def to_json(self) -> dict:
        c = self.command
        return {
            "phase": self.phase,
            "situation": self.situation,
            "command": {"dr_mm": c.dr_mm, "dh_deg": c.dh_deg, "dv_deg": c.dv_deg},
            "numbers": {k: round(float(v), 4) for k, v in self.numbers.items()},
            "explanation": self.explanation,
            "done": self.done,
        }


class Controller(Protocol):
    """What the session and the stack's parts call on a controller. The three hooks have no-op
    defaults in :class:`ControllerHooks`; a controller that does not inherit it is adopted
    (:func:`adopt`) with those defaults."""

    name: str

    def reset(self) -> None: ...

    def decide(self, f: Features) -> Decision: ...

    def notify_sent(self, cmd: NeedleCommand) -> None:
        """``cmd`` was sent after this controller's decision (the retina guard may have shrunk it),
        or without one (the watchdog's retreat)."""

    def sent_instead(self, cmd: NeedleCommand) -> None:
        """The retina shield sent ``cmd`` in place of the command this frame's decision gave."""

    def safety_model(self, f: Features) -> SafetyModel | None:
        """Upper bounds the retina guard may rely on (None: the controller measures none)."""


class ControllerHooks:
    """The protocol's hooks as no-ops: a controller that learns from its commands, or measures
    what the guard may rely on, overrides the one it needs."""

    def notify_sent(self, cmd: NeedleCommand) -> None:
        return None

    def sent_instead(self, cmd: NeedleCommand) -> None:
        return None

    def safety_model(self, f: Features) -> SafetyModel | None:
        return None


class Adopted(ControllerHooks):
    """A controller object without the hooks (only ``name``, ``reset``, ``decide``), with the no-op ones."""

    def __init__(self, controller) -> None:
        self.controller = controller
        self.name = controller.name

    def reset(self) -> None:
        self.controller.reset()

    def decide(self, f: Features) -> Decision:
        return self.controller.decide(f)


def adopt(controller) -> Controller:
    """``controller`` itself when it inherits :class:`ControllerHooks`, else it :class:`Adopted`."""
    return controller if isinstance(controller, ControllerHooks) else Adopted(controller)


class Filter(ControllerHooks):
    """A part of the control stack around the next one inward (``inner``): it may change the frame
    it passes on or the decision it gets back. Its hooks pass inward unless it overrides them."""

    part = ""  # its name in the stack (app.control.stack)

    def __init__(self, inner: Controller) -> None:
        self.inner = adopt(inner)
        self.name = inner.name

    def reset(self) -> None:
        self.inner.reset()

    def notify_sent(self, cmd: NeedleCommand) -> None:
        self.inner.notify_sent(cmd)

    def sent_instead(self, cmd: NeedleCommand) -> None:
        self.inner.sent_instead(cmd)

    def safety_model(self, f: Features) -> SafetyModel | None:
        return self.inner.safety_model(f)


CONTROLLERS = ("paper", "eyels+")

