"""Issue 7 regression: under heavy image noise and robot step error the needle never touches the retina.

Landings may drop under such faults; contacts may not. Both controllers go through the retina guard.
"""

from __future__ import annotations

import pytest

from app.eval.bench import run_bench
from app.eval.faults import parse_faults


@pytest.mark.parametrize(("controller", "n"), [("eyels+", 50), ("paper", 20)])
def test_no_retina_contact_under_jitter_and_step_error(controller, n):
    records, _ = run_bench(n, 0, [controller], "oracle", workers=1, progress=False,
                           faults=parse_faults("jitter_px=4,step_error=0.2"))
    assert len(records) == n
    assert not [r["seed"] for r in records if r["contact"]]
    assert min(r["min_clearance_mm"] for r in records) > 0.0
    assert any(r["outcome"] == "landed" for r in records)  # not safe by never moving
