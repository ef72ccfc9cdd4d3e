"""The rules added to Algorithm 1 as named parts, and the control stack they live in."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

import app.control.paper as paper
from app.cli import main
from app.control import PARTS, ControllerHooks, ControlStack, make_controller
from app.control.base import Decision
from app.control.eyels_plus import EyeLSPlusController
from app.control.guard import RetinaGuard
from app.control.joined_shadow import JoinedShadow
from app.control.paper import PaperController
from app.control.parts import (
    ALL,
    IMAGE_DEFAULT,
    IMAGE_OFF,
    NONE,
    default_parts,
    label,
    parse_parts,
    resolve_parts,
)
from app.control.rim_entry import RimEntry
from app.control.watchdog import Watchdog, WatchdogConfig
from app.errors import UserError
from app.eval.bench import SETTING_FLAGS
from app.eval.episode import run_episode, scenario_for
from app.eval.run_dir import RunDir
from app.eval.session import Session
from app.sim.state import NeedleCommand
from tests.control.test_paper import frame, tip_of


def test_the_registry_names_each_part_in_one_line():
    assert set(PARTS) == {"step_tuning", "handoff_widening", "cycle_stop", "inferred_overlap", "phantom_shadow",
                          "maybe_met", "angle_minimising", "dark_retina", "rim_entry", "joined_shadow", "hover_tuning"}
    for name, what in PARTS.items():
        assert what and "\n" not in what and len(what) < 160, name


def test_parts_are_chosen_by_word_or_list():
    assert parse_parts("all") == ALL and parse_parts("none") == NONE and parse_parts(None) == "default"
    assert parse_parts("step_tuning, rim_entry") == {"step_tuning", "rim_entry"}
    assert resolve_parts("default", "oracle") == NONE == default_parts("oracle")
    assert resolve_parts("default", "yolo") == IMAGE_DEFAULT == resolve_parts(None, "classical")
    assert IMAGE_DEFAULT == ALL - IMAGE_OFF and IMAGE_OFF < ALL and "handoff_widening" in IMAGE_DEFAULT
    assert "phantom_shadow" in IMAGE_DEFAULT and "hover_tuning" in IMAGE_DEFAULT
    assert label(ALL) == "all" and label(NONE) == "none" and label({"rim_entry", "step_tuning"}) == "step_tuning,rim_entry"


@pytest.mark.parametrize("text", ["bogus", "step_tuning,bogus", ","])
def test_an_unknown_part_names_the_field_and_the_allowed_names(text):
    with pytest.raises(UserError) as e:
        parse_parts(text, "--parts")
    msg = str(e.value)
    assert msg.startswith("--parts: ") and "\n" not in msg and all(n in msg for n in ("all", "none", "default", *PARTS))


@pytest.mark.parametrize("command", [["bench", "--n", "2"], ["autorun"], ["faults-sweep", "--n", "2"]])
def test_the_cli_refuses_an_unknown_part_with_exit_2(command, tmp_path, capsys):
    out = [] if command[0] == "autorun" else ["--out", str(tmp_path / "o")]
    assert main([*command, "--parts", "step_tuning,bogus", *out]) == 2
    err = capsys.readouterr().err
    assert "--parts: unknown part 'bogus'" in err and "joined_shadow" in err
    assert not (tmp_path / "o").exists()


def test_the_stack_names_its_parts():
    stack = make_controller("paper", parts="all", watchdog=WatchdogConfig())
    assert stack.names == ("watchdog", "joined_shadow", "guard", "rim_entry", "policy")
    assert isinstance(stack.part("watchdog"), Watchdog) and isinstance(stack.part("joined_shadow"), JoinedShadow)
    assert isinstance(stack.guard, RetinaGuard) and isinstance(stack.part("rim_entry"), RimEntry)
    assert isinstance(stack.policy, PaperController) and stack.policy.parts == ALL and stack.parts == ALL
    with pytest.raises(ValueError, match="'rim_entry' is not in this stack"):
        make_controller("paper", parts="none").part("rim_entry")
    only = make_controller("paper", parts=["rim_entry"])
    assert only.names == ("guard", "rim_entry", "policy") and only.policy.parts == {"rim_entry"}
    # eyels+ runs with every part, whatever is asked
    plus = make_controller("eyels+", parts="none")
    assert isinstance(plus.policy, EyeLSPlusController) and plus.policy.parts == ALL and plus.has("joined_shadow")


def test_no_attribute_is_forwarded_through_a_part():
    stack = make_controller("paper")
    with pytest.raises(AttributeError):
        stack.guard.step_scale  # noqa: B018 (the policy's state is read on the policy)
    assert stack.policy.step_scale == 1.0


def test_a_switched_off_part_is_not_consulted(monkeypatch):
    asked = []
    monkeypatch.setattr(paper, "maybe_met", lambda *a: asked.append(a) or True)
    tip = tip_of(d_n_t=20.0)
    f = replace(frame(d_n_t=20.0, esp_x=705.0, shadow_tip=(tip[0] + 22.0, tip[1])), needle_shadow_maybe_hidden=True)
    without = [p for p in ALL if p != "maybe_met"]
    assert PaperController(parts=without).decide(f).phase == "insertion" and not asked
    assert PaperController(parts=ALL).decide(f).phase == "safety" and asked


def test_without_step_tuning_a_repeated_frame_keeps_the_paper_step():
    f = frame(d_n_t=80.0, esp_x=650.0)  # shadow alignment: rotate up by Δ_V
    tuned, fixed = PaperController(parts=ALL), PaperController(parts=NONE)
    for _ in range(3):
        t, x = tuned.decide(f), fixed.decide(f)
    assert tuned.step_scale == 0.25 and t.command.dv_deg == pytest.approx(0.05)
    assert fixed.step_scale == 1.0 and x.command.dv_deg == pytest.approx(fixed.config.step_v_deg)


def test_without_inferred_overlap_a_vanished_shadow_is_no_shadow():
    tip = tip_of(d_n_t=150.0)
    seen, gone = frame(d_n_t=150.0, esp_x=705.0, shadow_tip=(tip[0] + 10.0, tip[1])), frame(d_n_t=150.0)
    for parts, phase in ((ALL, "safety"), (NONE, "shadow_enabling")):
        c = PaperController(parts=parts)
        assert c.decide(seen).phase == "safety"  # Algorithm 1's own safety rule, both
        assert c.decide(gone).phase == phase


def test_the_faithful_angle_stage_stops_at_the_edge_of_the_band():
    faithful, minimising = PaperController(parts=NONE), PaperController(parts=ALL)
    for c in (faithful, minimising):
        assert c.decide(frame(d_n_t=200.0, heading_deg=4.0)).phase == "horizontal_alignment"
    assert faithful.decide(frame(d_n_t=200.0, heading_deg=2.0)).phase != "horizontal_alignment"
    assert minimising.decide(frame(d_n_t=200.0, heading_deg=2.0)).phase == "horizontal_alignment"


def test_the_session_default_is_the_paper_with_the_oracle_and_all_parts_on_images():
    s = Session(scenario_for(1), "paper")
    assert s.parts == NONE and s.controller.names == ("watchdog", "guard", "policy")
    assert Session(scenario_for(1), "paper", parts="all").controller.parts == ALL


class _Plain:
    """A controller of one's own with no hooks: it inserts, whatever it sees."""

    name = "plain"

    def reset(self) -> None:
        pass

    def decide(self, f) -> Decision:
        return Decision("insertion", "d", NeedleCommand(0.1, 0.0, 0.0), {}, "Inserting.")


def test_a_controller_without_the_hooks_runs_through_a_session():
    s = Session(scenario_for(1), _Plain(), max_steps=40)
    assert isinstance(s.controller, ControlStack) and isinstance(s.controller.policy, _Plain)
    assert s.controller.safety_model(None) is None and s.controller.names == ("policy",)
    s.run()
    assert len(s.history) > 0 and s.outcome is not None


def test_the_hooks_have_no_op_defaults():
    h = ControllerHooks()
    assert h.safety_model(None) is None and h.notify_sent(NeedleCommand()) is None
    assert h.sent_instead(NeedleCommand()) is None


def test_all_parts_give_the_records_of_the_default_image_stack_on_the_oracle():
    # --parts all on the oracle is the stack as it was before the parts (eyels+ is unaffected).
    rec_all = run_episode(7, "paper", parts="all").record
    rec_list = run_episode(7, "paper", parts=",".join(PARTS)).record
    assert rec_all == rec_list
    assert run_episode(7, "eyels+", parts="none").record == run_episode(7, "eyels+", parts="all").record


def test_resume_refuses_a_run_made_with_other_parts(tmp_path):
    settings = {"command": "bench", "parts": "none"}
    RunDir.create(tmp_path, settings, ())
    with pytest.raises(UserError, match="--parts is 'all' here, but the run .* was made with 'none'"):
        RunDir.resume(str(tmp_path), {**settings, "parts": "all"}, (), SETTING_FLAGS)
    # A run from before the parts were recorded ran with all of them.
    old = tmp_path / "old"
    old.mkdir()
    (old / "run.json").write_text(json.dumps({"command": "bench"}))
    assert RunDir.resume(str(old), {"command": "bench", "parts": "all"}, (), SETTING_FLAGS).settings["parts"] == "all"


def test_the_bench_says_which_parts_ran(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["bench", "--n", "2", "--controller", "paper", "--workers", "1", "--no-progress", "--out", str(out)]) == 0
    assert json.loads((out / "summary.json").read_text())["meta"]["parts"] == "none"
    assert json.loads((out / "run.json").read_text())["parts"] == "none"
    assert "Parts of \"paper\"" in (out / "report.md").read_text() and "Algorithm 1 as the paper writes it" in (
        out / "report.md").read_text()
    # A resume with other parts is refused, naming the option.
    assert main(["bench", "--n", "2", "--controller", "paper", "--workers", "1", "--no-progress", "--parts", "all",
                 "--resume", str(out)]) == 2
    assert "--parts is 'all' here, but the run" in capsys.readouterr().err
