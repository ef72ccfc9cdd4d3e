"""A needle whose tip is only a stub at the window's rim is inserted into view before it is steered."""

from __future__ import annotations

from dataclasses import replace

import pytest

from app.control import make_controller
from app.control.config import ControllerConfig
from app.control.guard import RetinaGuard
from app.control.rim_entry import MAX_ENTRY_MM, RimEntry
from app.perception.features import RIM_STUB_PX
from app.sim.state import NeedleCommand
from tests.control.test_guard import Scripted, frame

TURN = NeedleCommand(0.0, 0.2, 0.0)  # what the inner controller asks for: a horizontal turn


def _at_rim(rim_px: float | None):
    return replace(frame(None), needle_rim_depth_px=rim_px)


def test_a_stub_at_the_rim_is_inserted_and_the_reason_given() -> None:
    ctl = RimEntry(Scripted(TURN))
    d = ctl.decide(_at_rim(1.0))
    step = ControllerConfig().step_r_mm
    assert d.command == NeedleCommand(dr_mm=step)
    assert "reaches only 1 px inside the view's rim" in d.explanation and "inserting" in d.explanation
    assert d.numbers["rim_depth_px"] == 1.0 and d.numbers["entry_inserted_mm"] == pytest.approx(step)


def test_once_clear_of_the_rim_the_controller_steers_even_if_the_tip_comes_back() -> None:
    ctl = RimEntry(Scripted(TURN))
    ctl.decide(_at_rim(3.0))
    assert ctl.decide(_at_rim(RIM_STUB_PX)).command == TURN  # clear: the controller's turn
    assert ctl.decide(_at_rim(3.0)).command == TURN  # an entry happens once an episode
    ctl.reset()
    assert ctl.decide(_at_rim(3.0)).command.dr_mm > 0.0


def test_nothing_changes_where_the_rim_is_not_measured() -> None:
    # Ground truth sets no rim depth: its needle line is the true one, however little shows.
    ctl = RimEntry(Scripted(TURN))
    assert ctl.decide(_at_rim(None)).command == TURN
    assert not ctl.entered  # nor does it count as entered: a later measured stub is still inserted
    assert ctl.decide(_at_rim(2.0)).command.dr_mm > 0.0


def test_the_entry_insertion_is_bounded() -> None:
    ctl = RimEntry(Scripted(TURN))
    commands = [ctl.decide(_at_rim(2.0)).command for _ in range(40)]
    inserted = sum(c.dr_mm for c in commands)
    assert MAX_ENTRY_MM <= inserted < MAX_ENTRY_MM + ControllerConfig().step_r_mm
    assert commands[-1] == TURN


def test_every_controller_enters_inside_the_retina_guard() -> None:
    for name in ("paper", "eyels+"):
        stack = make_controller(name)
        assert isinstance(stack.guard, RetinaGuard) and stack.guard.inner is stack.part("rim_entry")
        assert isinstance(stack.part("rim_entry"), RimEntry) and stack.part("rim_entry").inner is stack.policy


def test_the_guard_judges_the_entry_insertions() -> None:
    # A tip just above its own shadow near the retina: the guard must hold the entry insertion too.
    guard = RetinaGuard(RimEntry(Scripted(TURN)))
    d = guard.decide(replace(frame(4.0), needle_rim_depth_px=2.0))
    assert d.command.dr_mm <= 0.0
