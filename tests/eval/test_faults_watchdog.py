"""Faults end to end: the watchdog, the seeded injector, the offset pivot, the sweep."""

from dataclasses import replace

import numpy as np
import pytest

from app.cli import main
from app.control.base import ControllerHooks, Decision
from app.control.watchdog import LOST, Watchdog, WatchdogConfig, shadow_implausible
from app.eval.bench import episode_seeds, episode_tasks
from app.eval.cluster import Cluster
from app.eval.episode import scenario_for
from app.eval.fault_sweep import (
    PROBES,
    default_levels,
    handoff_quality,
    parse_levels,
    run_sweep,
    sweep_table,
)
from app.eval.faults import FaultConfig, FaultInjector
from app.eval.run_dir import RunDir
from app.eval.session import Session
from app.perception.features import Features, line_through
from app.sim.robot import OffsetPivotRobot, SimRobot
from app.sim.state import NeedleCommand, reset


class Echo(ControllerHooks):
    """A controller that always inserts, to see what the watchdog lets through."""

    name = "echo"

    def reset(self) -> None:
        self.calls = 0

    def decide(self, f: Features) -> Decision:
        self.calls += 1
        return Decision("insertion", "d", NeedleCommand(0.1, 0.0, 0.0))


def _f(tip=(500.0, 500.0), shadow=(560.0, 500.0)) -> Features:
    tip = np.array(tip)
    return Features(np.array([600.0, 500.0]), np.array([100.0, 500.0]), np.array([650.0, 500.0]),
                    needle_tip_px=tip, needle_line=line_through(tip - [300.0, 50.0], tip),
                    needle_shadow_tip_px=None if shadow is None else np.array(shadow),
                    needle_shadow_line=None if shadow is None else line_through(np.array(shadow) - [100, 0], shadow))


def test_watchdog_holds_then_retracts_then_stops():
    w = Watchdog(Echo(), step_r_mm=0.2, config=WatchdogConfig(hold_frames=3, retract_steps=2))
    lost = replace(_f(), needle_tip_px=None, needle_line=None)
    out = [w.decide(lost) for _ in range(6)]
    assert [d.phase for d in out] == [LOST] * 6
    assert [d.command.dr_mm for d in out] == [0.0, 0.0, 0.0, -0.2, -0.2, 0.0]
    assert [d.done for d in out] == [False] * 5 + [True]
    assert w.inner.calls == 0  # lost frames never reach the controller


def test_watchdog_passes_good_frames_and_resumes_after_a_short_loss():
    w = Watchdog(Echo(), step_r_mm=0.2, config=WatchdogConfig(hold_frames=3))
    assert w.decide(_f()).phase == "insertion"
    assert w.decide(replace(_f(), needle_tip_px=None)).command.is_zero()
    assert w.decide(_f()).phase == "insertion" and w.lost_frames == 0


def test_implausible_shadows():
    cfg = WatchdogConfig()
    assert shadow_implausible(_f(), cfg, None) is None  # on the light ray beyond the tip
    assert "off the light ray" in shadow_implausible(_f(shadow=(560.0, 600.0)), cfg, None)
    assert "light's side" in shadow_implausible(_f(shadow=(300.0, 500.0)), cfg, None)
    last = (np.array([500.0, 500.0]), np.array([520.0, 500.0]), np.array([100.0, 500.0]))
    assert "jumped" in shadow_implausible(_f(shadow=(700.0, 500.0)), cfg, last)
    moved_light = (last[0], last[1], np.array([90.0, 500.0]))  # the light moved: shadows may jump
    assert shadow_implausible(_f(shadow=(700.0, 500.0)), cfg, moved_light) is None


def test_a_jumped_shadow_that_stays_put_is_taken_after_settle_frames():
    """A reading that was wrong and came right looks like a jump; held still, it stays put."""
    w = Watchdog(Echo(), step_r_mm=0.2, config=WatchdogConfig(hold_frames=10, settle_frames=3))
    assert w.decide(_f()).phase == "insertion"  # shadow at 560 px
    jumped = _f(shadow=(700.0, 500.0))
    assert [w.decide(jumped).phase for _ in range(2)] == [LOST, LOST]
    assert w.decide(_f(shadow=(703.0, 501.0))).phase == "insertion"  # within settle_px: the third frame
    assert w.lost_frames == 0
    # one that keeps moving never settles
    w.reset()
    w.decide(_f())
    phases = [w.decide(_f(shadow=(700.0 + 20.0 * i, 500.0))).phase for i in range(6)]
    assert phases == [LOST] * 6 and w.inner.calls == 1


def test_total_dropout_holds_then_retracts_without_touching():
    cfg = scenario_for(3)
    s = Session(cfg, "eyels+", faults=FaultConfig(dropout=1.0), fault_seed=1)
    r0 = s.state.needle.r_mm
    assert s.run() == "failed" and s.reason == LOST
    wd = WatchdogConfig()
    held = s.history[:wd.hold_frames]
    assert all(rec.applied.is_zero() for rec in held)
    assert s.state.needle.r_mm == pytest.approx(r0 - wd.retract_steps * s.controller_config.step_r_mm)
    assert not s.state.contact and len(s.history) == wd.hold_frames + wd.retract_steps + 1


def test_faulty_episodes_are_reproducible_and_seeded():
    cfg = scenario_for(5)
    faults = FaultConfig(dropout=0.1, jitter_px=1.0, step_error=0.05, trocar_offset_mm=0.3)

    def poses(seed):
        s = Session(cfg, "eyels+", faults=faults, fault_seed=seed, max_steps=120)
        s.run()
        return [r.state.needle for r in s.history]

    assert poses(7) == poses(7)
    assert poses(7) != poses(8)


def test_offset_pivot_distorts_motion_and_zero_offset_does_not():
    state = reset(scenario_for(0))
    cmd = NeedleCommand(0.1, 0.5, -0.5)
    plain = SimRobot(state).send_command(cmd)
    assert OffsetPivotRobot(state, np.zeros(3)).send_command(cmd) == plain
    robot = OffsetPivotRobot(state, np.array([0.8, 0.0, 0.0]))
    applied = robot.send_command(cmd)
    assert abs(applied.dh_deg - cmd.dh_deg) > 1e-3 or abs(applied.dr_mm - cmd.dr_mm) > 1e-4
    # the tip is where the robot's rigid rotation about its own pivot put it
    pivot = state.scene.needle_rcm_mm + robot.pivot_offset_mm
    assert np.linalg.norm(robot.world.state.needle_tip_mm - pivot) == pytest.approx(
        np.linalg.norm(state.needle_tip_mm - pivot) + 0.1, abs=0.02)


def test_injector_pivot_offset_has_the_configured_size():
    inj = FaultInjector(FaultConfig(trocar_offset_mm=0.7), seed=3)
    assert np.linalg.norm(inj.pivot_offset_mm) == pytest.approx(0.7)
    assert isinstance(inj.robot(reset(scenario_for(0))), OffsetPivotRobot)
    assert not np.any(FaultInjector(FaultConfig(), 3).pivot_offset_mm)


def test_sweep_rows_and_table():
    levels = parse_levels("none;dropout=0.2,jitter_px=1")
    tasks = episode_tasks(episode_seeds(0, 3), ["eyels+"], levels, "oracle", 3000, False)
    with Cluster(1) as cluster:
        records, by_controller = run_sweep(tasks, cluster, RunDir.memory({}))
    rows = by_controller["eyels+"]
    assert [r["faults"] for r in records] == ["none"] * 3 + ["dropout=0.2,jitter_px=1"] * 3
    assert [r["faults"] for r in rows] == ["none", "dropout=0.2,jitter_px=1"]
    for r in rows:
        assert r["n"] == 3 and r["landed"] + r["failed"] + r["stuck"] == 3
        assert r["min_clearance_mm"] > 0 and r["contacts"] == 0
    assert sweep_table(rows).count("\n") == 4
    kinds = {next(iter(k for k, v in lv.model_dump().items() if v), "none") for lv in default_levels()}
    assert kinds == {"none", *FaultConfig.model_fields} - PROBES  # every fault but the shield's probes
    assert set(FaultConfig.model_fields) >= PROBES


def test_handoff_quality_reads_only_landed_episodes_of_each_kind():
    def rec(outcome, kind, xy, dz, clear):
        return {"outcome": outcome, "target_type": kind, "xy_error_mm": xy, "depth_error_mm": dz,
                "final_clearance_mm": clear}
    q = handoff_quality([rec("landed", "floating", 0.1, -0.2, 0.5), rec("landed", "retinal", 0.3, 0.4, 0.2),
                         rec("landed", "retinal", 0.2, 0.6, 0.4), rec("stuck", "floating", 9.0, 9.0, 9.0)])
    assert q["floating_dz_mean_mm"] == pytest.approx(0.2)
    assert q["retinal_clearance_p50_mm"] == pytest.approx(0.3)
    assert q["xy_p95_mm"] == pytest.approx(np.percentile([0.1, 0.3, 0.2], 95))
    assert np.isnan(handoff_quality([rec("failed", "retinal", 1, 1, 1)])["xy_p95_mm"])


def test_faults_sweep_cli(capsys, tmp_path):
    assert main(["faults-sweep", "--n", "2", "--workers", "1", "--levels", "latency_frames=1",
                 "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "| latency_frames=1 | " in out and (tmp_path / "sweep.md").exists()
    assert main(["faults-sweep", "--n", "2", "--levels", "latency_frames=99"]) == 2
    assert "latency_frames" in capsys.readouterr().err


def test_watchdog_waits_out_the_latency_after_each_motion():
    w = Watchdog(Echo(), step_r_mm=0.2, config=WatchdogConfig(latency_frames=2))
    phases = [w.decide(_f()).phase for _ in range(6)]
    assert phases == ["insertion", "awaiting_frame", "awaiting_frame"] * 2
    assert w.inner.calls == 2  # frames captured before the last motion never reach the controller


def test_latency_episode_lands_without_contact():
    s = Session(scenario_for(4), "eyels+", faults=FaultConfig(latency_frames=2), fault_seed=4)
    assert s.run() == "landed" and not s.state.contact
    assert any(r.decision.phase == "awaiting_frame" for r in s.history)
