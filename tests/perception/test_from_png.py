"""Perception from a saved image and the operator's marks alone: no simulator in the process."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[2]

# Run in a fresh interpreter, so that the check on sys.modules sees only what perception imports.
SCRIPT = """
import json, sys
import cv2
from app.perception import Marks, Perceiver
meta = json.load(open(sys.argv[1]))
image = cv2.cvtColor(cv2.imread(sys.argv[2]), cv2.COLOR_BGR2RGB)
m = meta["marks_px"]
marks = Marks.at(m["target"], m["light_tip"], meta["target_type"], m.get("target_shadow"))
f = Perceiver("classical").perceive(image, marks)
sim = sorted(k for k in sys.modules if k == "app.sim" or k.startswith(("app.sim.", "app.eval")))
print(json.dumps({"features": f.to_json(), "sim_modules": sim}))
"""


def test_classical_perception_reads_a_png_with_marks_and_no_simulator():
    meta = json.loads((DATA / "frame.json").read_text())
    out = subprocess.run([sys.executable, "-c", SCRIPT, str(DATA / "frame.json"), str(DATA / "frame.png")],
                         capture_output=True, text=True, cwd=ROOT, timeout=300, check=True)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["sim_modules"] == []
    f, truth = got["features"], meta["truth"]
    assert f["target_px"] == meta["marks_px"]["target"]  # the marks pass through as given
    assert f["target_shadow_px"] == meta["marks_px"]["target_shadow"]
    assert np.hypot(*np.subtract(f["needle_tip_px"], truth["needle_tip_px"])) < 3.0
    assert np.hypot(*np.subtract(f["needle_shadow_tip_px"], truth["needle_shadow_tip_px"])) < 15.0
