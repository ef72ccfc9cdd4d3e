"""Issue 7 regression: under heavy image noise and robot step error the needle never touches the retina.

Landings may drop under such faults; contacts may not. Both controllers go through the retina guard.
"""

from __future__ import annotations

import pytest

from app.eval.bench import episode_seeds, episode_tasks, run_episodes
from app.eval.cluster import Cluster
from app.eval.faults import parse_faults
from app.eval.run_dir import RunDir


@pytest.mark.parametrize(("controller", "n"), [("eyels+", 50), ("paper", 20)])
def test_no_retina_contact_under_jitter_and_step_error(controller, n):
    tasks = episode_tasks(episode_seeds(0, n), [controller], [parse_faults("jitter_px=4,step_error=0.2")],
                          "oracle", 3000, False)
    with Cluster(workers=1) as cluster:  # in this process
        records = run_episodes(tasks, cluster, RunDir.memory({}), progress=False)
    assert len(records) == n
    assert not [r["seed"] for r in records if r["contact"]]
    assert min(r["min_clearance_mm"] for r in records) > 0.0
    assert any(r["outcome"] == "landed" for r in records)  # not safe by never moving
