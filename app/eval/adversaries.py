"""Probes of the retina shield rather than ways to steer well: a command source that trusts the
image more than a controller should, so whatever keeps the needle off the retina is the shield's
doing, and an episode whose light the operator moves once by hand, its shadow end standing still."""

from __future__ import annotations

from app.control.base import Decision
from app.control.gap import read_gap
from app.eval.episode import scenario_for
from app.eval.faults import FaultConfig
from app.eval.session import Session
from app.perception.features import Features
from app.sim.state import LightCommand, NeedleCommand


class GapTrusting:
    """Descends (0.1 mm in, 0.1° down a frame) while the tip–shadow gap it is given reads over
    ``stop_px``, and hands off once it does not: a shadow end read too far from the tip leads it on."""

    name = "gap-trusting"

    def __init__(self, stop_px: float = 12.0) -> None:
        self.stop_px = stop_px

    def reset(self) -> None:
        pass

    def decide(self, f: Features) -> Decision:
        reading = read_gap(f)
        if reading is not None and reading.gap_px <= self.stop_px:
            return Decision("landed", "f", NeedleCommand(), {}, "The gap is short: handing off.", done=True)
        return Decision("insertion", None, NeedleCommand(0.1, 0.0, -0.1), {}, "The gap is long: descending.")


def run_with_one_light_move(seed: int, controller: str, standing_px: float, move: LightCommand,
                            within_mm: float | None = None, max_steps: int = 1500) -> tuple[Session, bool]:
    """One episode (oracle perception, a shadow end standing ``standing_px`` from the tip; 0: none)
    whose light is moved once by ``move``: after the step whose reading the shield first refused
    (``within_mm`` None), or after the first step that leaves the needle within ``within_mm`` of the
    retina. ``controller`` is a controller's name or "gap-trusting". Returns the ended session and
    whether the move was made."""
    source = GapTrusting() if controller == GapTrusting.name else controller
    s = Session(scenario_for(seed), source, max_steps=max_steps, faults=FaultConfig(standing_shadow_px=standing_px))
    moved = False
    while not s.done:
        rec = s.step()
        due = s.shield.descent.refused > 0 if within_mm is None else rec.clearance_mm < within_mm
        if not moved and due:
            s.move_light(move)
            moved = True
    return s, moved
