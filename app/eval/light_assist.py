"""Light moves during a session: the operator's scripted ones and the automatic correction.

A scripted move is ``step=K,dh_deg=…,dv_deg=…,dr_mm=…`` (several joined by ``;``, or one per line
in a light-script file, ``#`` comments allowed): it is made before step K, or as soon as the
controller stops to ask for the light once every earlier move is made.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from app.control.base import CORRECTING, LIGHT_NEEDED, STOP, STUCK, Decision
from app.control.light_correction import LightCorrector
from app.control.overlap import light_tip_distance_px
from app.errors import UserError
from app.perception.features import Features
from app.sim.state import LightCommand

if TYPE_CHECKING:
    from app.eval.session import Session

MOVE_KEYS = ("step", "dh_deg", "dv_deg", "dr_mm")
MAX_MOVE = {"dh_deg": 180.0, "dv_deg": 90.0, "dr_mm": 20.0}


@dataclass(frozen=True)
class LightMove:
    step: int
    command: LightCommand


def parse_light_move(spec: str, where: str = "--light-move") -> LightMove:
    values: dict[str, float] = {}
    for item in spec.split(","):
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or key not in MOVE_KEYS:
            raise UserError(f"{where}: {item.strip()!r} is not one of {', '.join(k + '=…' for k in MOVE_KEYS)}")
        try:
            v = float(text)
        except ValueError:
            v = math.nan
        if not math.isfinite(v):
            raise UserError(f"{where}: {key}={text.strip()!r} must be a finite number")
        if key == "step" and (v < 0 or v != int(v)):
            raise UserError(f"{where}: step={text.strip()} must be a whole number ≥ 0")
        if key in MAX_MOVE and abs(v) > MAX_MOVE[key]:
            raise UserError(f"{where}: {key}={v:g} is out of range (allowed |{key}| ≤ {MAX_MOVE[key]:g})")
        values[key] = v
    if "step" not in values:
        raise UserError(f"{where}: {spec!r} needs step=K")
    cmd = LightCommand(values.get("dr_mm", 0.0), values.get("dh_deg", 0.0), values.get("dv_deg", 0.0))
    if cmd.is_zero():
        raise UserError(f"{where}: {spec!r} moves nothing (give dh_deg, dv_deg or dr_mm)")
    return LightMove(int(values["step"]), cmd)


def parse_light_moves(spec: str | None, script: str | None = None) -> list[LightMove]:
    """All moves from ``--light-move`` (``;``-separated) and a ``--light-script`` file, by step."""
    moves = [parse_light_move(s) for s in (spec or "").split(";") if s.strip()]
    if script:
        try:
            lines = Path(script).read_text().splitlines()
        except (OSError, UnicodeDecodeError) as e:
            raise UserError(f"--light-script: cannot read {script} ({getattr(e, 'strerror', None) or e})") from None
        for i, line in enumerate(lines, 1):
            text = line.split("#", 1)[0].strip()
            if text:
                moves.append(parse_light_move(text, f"--light-script {script}:{i}"))
    return sorted(moves, key=lambda m: m.step)


def auto_light_decision(session: Session, corrector: LightCorrector, f: Features,
                        decision: Decision | None) -> Decision | None:
    """One frame of automatic light correction, the needle held still meanwhile.

    ``decision`` is the controller's, or None while a correction is under way (the controller is
    not asked then, so it learns nothing from frames where it did not move). Returns the decision
    to carry out, or None when the correction is over and the controller should decide. A request
    the corrector cannot satisfy within its bound is handed back (the session stops for the operator).
    A controller's stop for the surgeon (``STUCK``: near the needle the shadow cannot tell the
    tip's height) is answered by lengthening the tip's shadow first; it stands once the bound is spent.
    """
    asked = decision is not None and decision.phase == LIGHT_NEEDED
    # (with no needle tip in view there is no distance to lengthen: the stop stands)
    stuck = decision is not None and decision.phase == STUCK and f.needle_tip_px is not None
    if decision is not None and not (asked or stuck):
        return decision
    was_active = corrector.active
    cmd = corrector.propose(f, corrector.moved, force=asked, lengthen=stuck)
    if cmd is None and stuck:
        return decision
    if cmd is None:
        # Given up in the middle of a correction with the needle shadow still unseen: the
        # controller would go on blind, for the moved light need not show why it asked (yolo seed
        # 319577159: the light ended beside the tip, the shadow never came out, and the needle went
        # on down to the retina). The operator takes over then too. With the shadow in view the
        # controller goes on: the separation may be short of the corrector's aim, yet enough.
        gave_up_blind = was_active and corrector.exhausted() and corrector.shadow_still_missing(f)
        if asked or gave_up_blind:
            return Decision(LIGHT_NEEDED, None, STOP, {} if decision is None else decision.numbers,
                            f"Automatic light correction gave up after {corrector.total_deg:.0f}°: "
                            "move the light by hand.")
        return None
    before = session.state.light_tip_mm.copy()
    result = session.move_light(cmd)
    corrector.moved = result.clipped is None and bool((session.state.light_tip_mm != before).any())
    turn = "clockwise" if cmd.dh_deg < 0 else "counter-clockwise"
    why = "to separate the needle from its shadow"
    if corrector.lengthening:
        why = (f"to lengthen the tip's shadow, which grows with the light's distance from the tip in the image "
               f"({light_tip_distance_px(f):.0f} px, aiming at {corrector.lengthen_to_px:.0f}): near the needle it "
               "could not tell the tip's height")
    return Decision(CORRECTING, None, STOP, {"light_rotated_deg": corrector.total_deg},
                    f"Automatic light correction: rotating the light {abs(cmd.dh_deg):g}° {turn} about its "
                    f"trocar (depth kept) {why}.")


def apply_due_moves(session: Session, moves: list[LightMove], report=print) -> bool:
    """Make the scripted moves that are due (in place: made ones leave ``moves``); True if any was.

    A move is due at its step, or at once when the session stopped to ask for the light."""
    made = False
    while moves and (moves[0].step <= len(session.history)
                     or (session.done and session.reason == LIGHT_NEEDED)):
        move = moves.pop(0)
        c = move.command
        result = session.move_light(c)
        what = f"dh_deg={c.dh_deg:g}, dv_deg={c.dv_deg:g}, dr_mm={c.dr_mm:g}"
        if result.clipped:
            report(f"light move before step {len(session.history)} ({what}): {result.clipped}")
        else:
            report(f"light move before step {len(session.history)} ({what}): light tip now at "
                   f"({', '.join(f'{v:.2f}' for v in session.state.light_tip_mm)}) mm")
        made = True
    return made
