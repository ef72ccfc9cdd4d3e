"""Shared by the perception tests: a segmenter run in a fresh process with the network blocked."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from app.perception.segmentation import DEFAULT_WEIGHTS


def _segment_offline(weights=DEFAULT_WEIGHTS, runtime: str | None = None) -> dict:
    """Load ``weights`` (with ``runtime``) and segment a random frame in a new Python process whose
    sockets refuse to connect, set before ultralytics is imported; every attempt is recorded.
    Returns ``{"attempts": [...], "runtime": ..., "classes": [...]}``."""
    code = textwrap.dedent(f"""
        import json, socket
        attempts = []
        def refuse(*a, **k):
            attempts.append(repr(a[1:] if a else k)[:120])
            raise OSError("network blocked by the offline test")
        socket.socket.connect = refuse
        socket.socket.connect_ex = refuse
        socket.create_connection = refuse
        socket.getaddrinfo = refuse
        import numpy as np
        from app.perception.yolo_seg import YoloSegmenter
        seg = YoloSegmenter({str(weights)!r}, runtime={runtime!r})
        img = (np.random.default_rng(0).random((1024, 1024, 3)) * 255).astype(np.uint8)
        out = seg.segment(img)
        print(json.dumps({{"attempts": attempts, "runtime": seg.runtime, "classes": sorted(out.masks)}}))
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=180,
                       cwd=str(DEFAULT_WEIGHTS.parents[1]))
    assert r.returncode == 0, r.stderr[-2000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.fixture()
def segment_offline():
    return _segment_offline
