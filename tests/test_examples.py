"""The examples run, quickly, and say what they did."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("script,args,expect", [
    ("env_episode.py", ["--seed", "3", "--random-steps", "10"], ["random: stuck", "eyels+: landed"]),
    ("custom_segmenter.py", ["--seed", "3", "--max-steps", "15"], ["eyels+ on my-segmenter", "15 frames segmented"]),
    ("bench_run.py", ["--n", "3"], ["paper: landed 3/3", "eyels+: landed 3/3"]),
])
def test_example_runs(script, args, expect):
    out = subprocess.run([sys.executable, str(ROOT / "examples" / script), *args], capture_output=True, text=True,
                         cwd=ROOT, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    for text in expect:
        assert text in out.stdout, out.stdout
