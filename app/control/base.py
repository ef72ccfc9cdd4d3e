"""The controller's interface: image features in, one decision (with its reasons) out."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from app.control.config import ControllerConfig
from app.perception.features import Features
from app.sim.state import NeedleCommand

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
    name: str

    def reset(self) -> None: ...

    def decide(self, f: Features) -> Decision: ...


def tell_sent_instead(controller: object, cmd: NeedleCommand) -> None:
    """Tell a controller stack that ``cmd`` was sent in place of the command its last decision
    gave (the retina shield changed it): the optional hook ``sent_instead``, which a part that
    learns from or counts its own commands defines (and passes on inward)."""
    hook = getattr(controller, "sent_instead", None)
    if callable(hook):
        hook(cmd)


CONTROLLERS = ("paper", "eyels+")


class ControllerWrapper:
    """A controller around another, with its interface (``name``, ``reset``, ``decide``).

    Reads of attributes it lacks reach the inner controller (the dashboard and tests read its state);
    writes stay on the wrapper, so set inner state through ``.inner``."""

    def __init__(self, inner: Controller) -> None:
        self.inner = inner
        self.name = inner.name

    def __getattr__(self, item: str):
        if item == "inner":  # not yet set (e.g. while unpickling): no recursion
            raise AttributeError(item)
        return getattr(self.inner, item)


def make_controller(name: str, config: ControllerConfig | None = None) -> Controller:
    """A fresh controller by name ("paper" | "eyels+"); ValueError naming the allowed ones.

    Every controller comes wrapped in the retina guard (:mod:`app.control.guard`), which has the
    last word on each command: no branch of any controller can command a motion onto the retina.
    Around it, a floating target's shadow read as the needle's is told apart by how fast the gap
    closes (:mod:`app.control.joined_shadow`): both the controller and the guard see that frame so.
    Inside the guard, a needle that is only a stub at the window's rim is first inserted into view
    (:mod:`app.control.rim_entry`)."""
    cfg = config or ControllerConfig()
    from app.control.guard import RetinaGuard
    from app.control.joined_shadow import JoinedShadow
    from app.control.rim_entry import RimEntry

    if name == "paper":
        from app.control.paper import PaperController

        return JoinedShadow(RetinaGuard(RimEntry(PaperController(cfg), cfg), cfg))
    if name == "eyels+":
        from app.control.eyels_plus import EyeLSPlusController

        return JoinedShadow(RetinaGuard(RimEntry(EyeLSPlusController(cfg), cfg), cfg))
    raise ValueError(f"controller: unknown {name!r} (allowed: {', '.join(CONTROLLERS)})")
