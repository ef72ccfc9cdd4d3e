"""A 50-episode benchmark in the suite: both controllers on the same seeds, report and figures."""

from __future__ import annotations

import json

import pytest

from app.cli import main
from app.eval.bench import episode_seeds
from app.eval.rate_bound import rate_upper_bound


@pytest.fixture(scope="module")
def bench_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench")
    assert main(["bench", "--n", "50", "--seed", "7", "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    return out


def test_landings_and_no_contact(bench_dir):
    rows = [json.loads(line) for line in (bench_dir / "episodes.jsonl").read_text().splitlines()]
    by = {c: [r for r in rows if r["controller"] == c] for c in ("paper", "eyels+")}
    assert len(by["paper"]) == len(by["eyels+"]) == 50
    assert [r["seed"] for r in by["paper"]] == [r["seed"] for r in by["eyels+"]] == episode_seeds(7, 50)
    assert not any(r["contact"] for r in rows) and min(r["min_clearance_mm"] for r in rows) > 0
    # The retina shield never believed more clearance than there was, at any frame.
    assert all(r["shield_over_truth_mm"] <= 0.0 and r["shield_over_frames"] == 0 for r in rows)
    assert sum(r["outcome"] == "landed" for r in by["paper"]) >= 48
    assert all(r["outcome"] == "landed" for r in by["eyels+"])
    floating = [abs(r["depth_error_mm"]) for r in by["eyels+"] if r["target_type"] == "floating"]
    assert floating and sum(floating) / len(floating) <= 0.05
    retinal = [r["final_clearance_mm"] for r in by["eyels+"] if r["target_type"] == "retinal"]
    assert retinal and min(retinal) > 0.0 and max(retinal) <= 0.35
    for r in rows:  # every step's decision phase is counted, and an episode ends in its outcome's
        assert sum(r["phases"].values()) == r["steps"]
        assert (r["outcome"] == "landed") == ("landed" in r["phases"]) and r["phases"].get("landed", 1) == 1


def test_summary_report_and_figures(bench_dir):
    s = json.loads((bench_dir / "summary.json").read_text())
    assert set(s["controllers"]) == {"paper", "eyels+"}
    assert s["controllers"]["eyels+"]["steps"]["median"] < s["controllers"]["paper"]["steps"]["median"]
    report = (bench_dir / "report.md").read_text()
    for text in ("Information of target types", "0.0127", "2.6161", "0.3473", "0.3628",
                 "| paper (n = 1926) | 1922 | 1 | 3 | 0 | 0.16 % |"):
        assert text in report
    assert all(c["shield_fooled"] == 0 and c["shield_over_truth_max_mm"] <= 0.0 for c in s["controllers"].values())
    assert "| shield above the truth (episodes, most mm) |" in report
    for c in s["controllers"].values():  # the contact rate's bound follows from the episodes' count
        assert c["contact_rate_upper_95"] == rate_upper_bound(c["contacts"], c["n"])
        assert f"| {100 * c['contact_rate_upper_95']:.2f} % |" in report
    for png in ("depth_error.png", "xy_error.png", "z_trajectory.png"):
        assert (bench_dir / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bench_refuses_bad_input(tmp_path, capsys):
    assert main(["bench", "--n", "0", "--out", str(tmp_path)]) == 2
    assert "--n: 0 must be a positive" in capsys.readouterr().err
    assert main(["bench", "--n", "2", "--controller", "pid", "--out", str(tmp_path)]) == 2
    assert "--controller: unknown 'pid'" in capsys.readouterr().err
