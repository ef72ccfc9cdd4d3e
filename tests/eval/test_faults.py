import numpy as np
import pytest

from app.errors import UserError
from app.eval.faults import FaultConfig, PerceptionFaults, parse_faults, perturb_command
from app.perception import Features, line_through
from app.sim import NeedleCommand


def _features(i: float = 0.0) -> Features:
    tip, shadow = np.array([500.0 + i, 400.0]), np.array([520.0 + i, 450.0])
    return Features(
        target_px=np.array([512.0, 512.0]), light_tip_px=np.array([160.0, 330.0]),
        target_shadow_px=np.array([530.0, 540.0]), needle_tip_px=tip,
        needle_line=line_through(tip + [100, -60], tip), needle_shadow_tip_px=shadow,
        needle_shadow_line=line_through(shadow + [90, -40], shadow),
    )


def test_parse_faults_and_errors():
    cfg = parse_faults("dropout=0.2,jitter_px=3,latency_frames=2")
    assert cfg.dropout == 0.2 and cfg.jitter_px == 3 and cfg.latency_frames == 2
    assert parse_faults(None).clean and parse_faults("none").clean
    assert cfg.label() == "dropout=0.2,jitter_px=3,latency_frames=2"
    with pytest.raises(UserError, match="unknown fault 'wobble'"):
        parse_faults("wobble=1")
    with pytest.raises(UserError, match="dropout"):
        parse_faults("dropout=2")
    with pytest.raises(UserError, match="KEY=VALUE"):
        parse_faults("dropout")


def test_clean_faults_change_nothing():
    f = _features()
    assert PerceptionFaults(FaultConfig(), np.random.default_rng(0)).apply(f) is f


def test_dropout_jitter_and_angle_noise_statistics():
    faults = PerceptionFaults(FaultConfig(dropout=0.3, jitter_px=2.0, angle_deg=1.0), np.random.default_rng(1))
    out = [faults.apply(_features()) for _ in range(2000)]
    lost = [o.needle_tip_px is None for o in out]
    assert 0.25 < np.mean(lost) < 0.35
    kept = np.array([o.needle_tip_px for o in out if o.needle_tip_px is not None])
    assert 1.8 < kept[:, 0].std() < 2.2 and abs(kept[:, 0].mean() - 500.0) < 0.3
    base = _features().needle_line.direction
    angles = [np.degrees(np.arcsin(base[0] * o.needle_line.direction[1] - base[1] * o.needle_line.direction[0])) for o in out if o.needle_line]
    assert 0.9 < np.std(angles) < 1.1


def test_latency_delays_frames():
    faults = PerceptionFaults(FaultConfig(latency_frames=2), np.random.default_rng(0))
    seen = [faults.apply(_features(i)).needle_tip_px[0] for i in range(6)]
    assert seen == [500.0, 500.0, 500.0, 501.0, 502.0, 503.0]


def test_false_positive_replaces_shadow():
    faults = PerceptionFaults(FaultConfig(false_positive=1.0), np.random.default_rng(0))
    out = faults.apply(_features())
    assert not np.allclose(out.needle_shadow_tip_px, [520.0, 450.0])


def test_a_standing_shadow_end_is_read_no_nearer_the_tip_than_its_length():
    faults = PerceptionFaults(FaultConfig(standing_shadow_px=80.0), np.random.default_rng(0))
    f = _features()  # the gap is 53.9 px: read 80 px along the light ray beyond the tip
    out = faults.apply(f)
    tip, light = f.needle_tip_px, f.light_tip_px
    ray = (tip - light) / np.linalg.norm(tip - light)
    assert np.allclose(out.needle_shadow_tip_px, tip + 80.0 * ray)
    longer = PerceptionFaults(FaultConfig(standing_shadow_px=40.0), np.random.default_rng(0)).apply(f)
    assert np.allclose(longer.needle_shadow_tip_px, f.needle_shadow_tip_px)  # a longer gap is left
    assert parse_faults("standing_shadow_px=24").standing_shadow_px == 24.0
    with pytest.raises(UserError, match="standing_shadow_px"):
        parse_faults("standing_shadow_px=-1")


def test_step_error_perturbs_nonzero_commands_only():
    rng = np.random.default_rng(0)
    cfg = FaultConfig(step_error=0.1)
    assert perturb_command(NeedleCommand(), cfg, rng).is_zero()
    out = [perturb_command(NeedleCommand(0.1, 0.2, -0.2), cfg, rng).dr_mm for _ in range(500)]
    assert 0.008 < np.std(out) < 0.012
