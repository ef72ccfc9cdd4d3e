"""eyels+ on seeds of the 1926-episode benchmark (bench seed 0) that once went wrong, clean oracle.

220808120: shadow enabling alongside the heading turn, allowed far from the target, took the tip
blind through an unlit part of the fundus onto the retina. 1671748609 and 170835675: a light
almost over the tip (small gap per mm) left them stuck over the target, 2–3 mm up. 909662760: a
steep needle's image line is not its horizontal direction (perspective), the hand-off came at
0.34 mm.
"""

from __future__ import annotations

import pytest

from app.eval.episode import run_episode

SEEDS = (220808120, 1671748609, 170835675, 1373500221, 909662760)


@pytest.mark.parametrize("seed", SEEDS)
def test_once_failing_seed_lands_clear_of_the_retina(seed):
    rec = run_episode(seed, "eyels+").record
    assert not rec["contact"] and rec["min_clearance_mm"] > 0.05
    assert rec["outcome"] == "landed", rec["reason"]
    if rec["target_type"] == "retinal":
        assert 0.05 <= rec["final_clearance_mm"] <= 0.30
    else:
        assert abs(rec["depth_error_mm"]) <= 0.05
