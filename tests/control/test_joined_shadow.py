"""At a floating target, a tip–shadow gap that reads far nearer than the insertions since can bring
it is the target's shadow taken in with the needle's: the controller and the retina guard go by the
gap those insertions leave, for a few frames at most."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

import app.control.joined_shadow as js
from app.control.base import Decision
from app.control.joined_shadow import JoinedShadow
from app.perception.features import Features
from app.sim.state import NeedleCommand
from tests.control.test_guard import Scripted, frame

STEP_MM = 0.167
CLOSING_PX = 6.0  # what one insertion closes the gap by, in the approach below
INSERT = NeedleCommand(STEP_MM, 0.0, 0.0)


class Recording(Scripted):
    """Always inserts, and keeps every frame it was given."""

    def __init__(self, cmd: NeedleCommand = INSERT) -> None:
        super().__init__(cmd)
        self.seen: list[Features] = []

    def decide(self, f: Features) -> Decision:
        self.seen.append(f)
        return super().decide(f)


def _floating(gap_px: float, target_type: str = "floating", tip=(500.0, 500.0)) -> Features:
    return replace(frame(gap_px, tip=tip), target_type=target_type)


def _approach(ctl: JoinedShadow, n: int = 6, start_px: float = 80.0, target_type: str = "floating") -> float:
    """``n`` frames of a steady approach, each gap ``CLOSING_PX`` nearer; the next gap due."""
    gap = start_px
    for _ in range(n):
        ctl.decide(_floating(gap, target_type))
        gap -= CLOSING_PX
    return gap


def _read_gap(f: Features) -> float:
    return float(np.hypot(*(f.needle_shadow_tip_px - f.needle_tip_px)))


def test_a_steady_approach_is_passed_on_unchanged() -> None:
    inner = Recording()
    ctl = JoinedShadow(inner)
    _approach(ctl, 8)
    assert [_read_gap(f) for f in inner.seen] == [80.0 - CLOSING_PX * k for k in range(8)]
    assert ctl.rate_px_per_mm() is not None and abs(ctl.rate_px_per_mm() - CLOSING_PX / STEP_MM) < 1e-6


def test_a_gap_that_collapses_in_one_insertion_is_taken_where_the_insertion_leaves_it() -> None:
    inner = Recording()
    ctl = JoinedShadow(inner)
    due = _approach(ctl)
    d = ctl.decide(_floating(3.0))  # the mask's end on the target's shadow, by the needle tip
    seen = inner.seen[-1]
    assert abs(_read_gap(seen) - due) < 1e-6  # where the insertion left it: on the light ray, beyond the tip
    assert abs(seen.needle_shadow_tip_px[1] - seen.needle_tip_px[1]) < 1e-9
    assert not seen.needle_shadow_maybe_hidden
    assert "floating target's shadow taken in" in d.explanation and d.numbers["joined_read_gap_px"] == 3.0
    # The next insertion's frames, still joined, go on closing at the episode's rate: a joined
    # reading the prediction closes in on is believed only within BACK_PX of it.
    ctl.decide(_floating(2.0))
    assert abs(_read_gap(inner.seen[-1]) - (due - CLOSING_PX)) < 1e-6
    ctl.decide(_floating(due - 2 * CLOSING_PX - 2 * js.BACK_PX))
    assert abs(_read_gap(inner.seen[-1]) - (due - 2 * CLOSING_PX)) < 1e-6 and ctl.predicted_frames == 3


def test_a_reading_back_with_the_prediction_is_believed_again() -> None:
    inner = Recording()
    ctl = JoinedShadow(inner)
    due = _approach(ctl)
    ctl.decide(_floating(3.0))
    back = due - CLOSING_PX - 3.0  # within BACK_PX of what is due: the mask reads true again
    d = ctl.decide(_floating(back))
    assert _read_gap(inner.seen[-1]) == back and ctl.predicted_frames == 0
    assert "joined_read_gap_px" not in d.numbers


def test_a_collapse_that_stays_is_believed_after_a_few_frames() -> None:
    inner = Recording()
    ctl = JoinedShadow(inner)
    _approach(ctl, 4, start_px=400.0)  # far up: the gap left stays above the collapse for long
    for _ in range(js.MAX_FRAMES):
        ctl.decide(_floating(3.0))
    assert all(_read_gap(f) > 3.0 + js.COLLAPSE_PX for f in inner.seen[-js.MAX_FRAMES:])
    ctl.decide(_floating(3.0))
    assert _read_gap(inner.seen[-1]) == 3.0  # the reading itself, and the safety rule on it


def test_nothing_is_judged_without_a_rate_or_at_a_retinal_target() -> None:
    inner = Recording()
    ctl = JoinedShadow(inner)
    _approach(ctl, js.MIN_SAMPLES)  # MIN_SAMPLES frames give MIN_SAMPLES - 1 samples
    ctl.decide(_floating(3.0))
    assert _read_gap(inner.seen[-1]) == 3.0
    inner = Recording()
    ctl = JoinedShadow(inner)
    _approach(ctl, target_type="retinal")
    ctl.decide(_floating(3.0, "retinal"))
    assert _read_gap(inner.seen[-1]) == 3.0


def test_turns_and_retreats_teach_no_rate_but_are_counted() -> None:
    # Only pure insertions between two believed readings give the rate; a retreat the watchdog
    # sent in the controller's place is told to it and breaks the sample.
    inner = Recording(NeedleCommand(0.0, 0.2, 0.0))
    ctl = JoinedShadow(inner)
    _approach(ctl, 8)
    assert ctl.rate_px_per_mm() is None
    inner = Recording()
    ctl = JoinedShadow(inner)
    gap = _approach(ctl)
    ctl.notify_sent(NeedleCommand(-STEP_MM, 0.0, 0.0))
    rates = len(ctl._rates)
    ctl.decide(_floating(gap))
    assert len(ctl._rates) == rates and inner.sent[-1].dr_mm < 0  # told on to the inner controller too


def test_a_gap_that_shrinks_with_a_jump_of_the_needle_tip_is_believed() -> None:
    # The tip read on the floating target itself moves the gap with it: the shadow is not to blame.
    inner = Recording()
    ctl = JoinedShadow(inner)
    due = _approach(ctl)
    ctl.decide(_floating(due - 2 * js.COLLAPSE_PX, tip=(500.0, 500.0 + 2 * js.TIP_STEADY_PX)))
    assert _read_gap(inner.seen[-1]) == due - 2 * js.COLLAPSE_PX and ctl.predicted_frames == 0
