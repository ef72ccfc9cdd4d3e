import numpy as np

from app.config import ScenarioConfig
from app.eval.oracle import oracle_features
from app.eval.perceive import ScenePerceiver
from app.perception import Line2D, line_through
from app.sim import NeedleCommand, keypoints, reset, step


def test_line_distance_and_intersection():
    a = line_through(np.array([0.0, 0.0]), np.array([10.0, 0.0]))
    b = line_through(np.array([5.0, -5.0]), np.array([5.0, 5.0]))
    assert a.distance_px(np.array([3.0, 4.0])) == 4.0
    p, s = a.intersect(b)
    assert np.allclose(p, [5.0, 0.0]) and abs(s) == 1.0
    assert a.intersect(Line2D(np.array([0.0, 1.0]), a.direction))[0] is None


def test_oracle_features_match_keypoints():
    state = reset(ScenarioConfig())
    f = oracle_features(state)
    kp = keypoints(state)
    assert np.allclose(f.needle_tip_px, kp["needle_tip"].px)
    assert f.needle_shadow_tip_px is None  # the default start has its shadow out of view
    assert f.needle_line.distance_px(kp["needle_trocar"].px) < 1e-6  # the axis passes the trocar
    assert f.needle_trocar_px is None


def test_trocar_estimate_converges_to_projected_trocar():
    state = reset(ScenarioConfig())
    perceiver = ScenePerceiver("oracle")
    true_px = keypoints(state)["needle_trocar"].px
    assert perceiver.perceive(state).needle_trocar_px is None  # one line locates nothing
    errors = []
    for _ in range(10):
        state = step(state, NeedleCommand(dh_deg=0.5)).state
        est = perceiver.perceive(state).needle_trocar_px
        if est is not None:
            errors.append(float(np.linalg.norm(est - true_px)))
    assert errors and errors[-1] < 1e-6
