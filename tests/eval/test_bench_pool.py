"""``eyels bench-pool``: real bench runs pooled, held against a baseline, and bad pools refused."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from app.cli import main
from app.eval.code_version import code_version
from app.eval.rate_bound import rate_upper_bound


def _bench(out, seed: int, max_steps: int) -> None:
    assert main(["bench", "--n", "6", "--seed", str(seed), "--controller", "paper", "--out", str(out),
                 "--workers", "1", "--max-steps", str(max_steps), "--no-progress"]) == 0


def _episodes(d) -> list[dict]:
    return [json.loads(line) for line in (d / "episodes.jsonl").read_text().splitlines()]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("pool")
    # "Ours": a step limit that leaves some episodes stuck; the baseline: the same seeds, no limit to speak of.
    for seed in (11, 12):
        _bench(root / f"short{seed}", seed, 300)
        _bench(root / f"base{seed}", seed, 3000)
    return root


def test_pool_sums_the_runs_and_holds_them_against_the_baseline(runs, capsys):
    out = runs / "pooled"
    assert main(["bench-pool", str(runs / "short11"), str(runs / "short12"),
                 "--baseline", str(runs / "base11"), str(runs / "base12"), "--out", str(out)]) == 0
    ours = _episodes(runs / "short11") + _episodes(runs / "short12")
    base = _episodes(runs / "base11") + _episodes(runs / "base12")
    assert _episodes(out) == ours
    s = json.loads((out / "summary.json").read_text())
    c = s["controllers"]["paper"]
    landed = sum(r["outcome"] == "landed" for r in ours)
    base_landed = sum(r["outcome"] == "landed" for r in base)
    assert c["n"] == s["meta"]["n"] == 12 and c["outcomes"]["landed"] == landed
    assert c["contact_rate_upper_95"] == rate_upper_bound(0, 12)
    assert 0 < landed < base_landed  # the step limit did cost landings, so the share is not 100 %
    k = s["against_baseline"]["paper"]
    assert (k["n"], k["landed"], k["baseline_landed"]) == (12, landed, base_landed)
    assert k["landed_share"] == pytest.approx(landed / base_landed) and not k["landed_met"]
    xy = lambda rs: np.mean([r["xy_error_mm"] for r in rs if r["outcome"] == "landed"])  # noqa: E731
    assert k["errors"]["xy to target"]["ratio"] == pytest.approx(xy(ours) / xy(base))
    report = (out / "report.md").read_text()
    assert f"| landed | {landed} | {base_landed} | {100 * landed / base_landed:.1f} % | ≥ 99 % | **not met** |" in report
    assert "| retina contacts | 0 | – | – | 0 | met |" in report
    assert "z_trajectory.png" not in report  # a pool draws no z trajectories
    for png in ("depth_error.png", "xy_error.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    printed = capsys.readouterr().out
    assert f"landed {landed}/12" in printed and f"landed {landed} vs {base_landed}" in printed
    code = json.loads((runs / "short11" / "summary.json").read_text())["meta"]["code"]
    assert code == code_version() and s["meta"]["code"] == str(code or "not recorded")
    assert f"code {s['meta']['code']}" in printed and "different code" not in printed


def test_pool_tells_runs_of_different_code(runs, tmp_path, capsys):
    other = tmp_path / "other12"
    shutil.copytree(runs / "short12", other)
    summary = json.loads((other / "summary.json").read_text())
    summary["meta"]["code"] = "0123456789"
    (other / "summary.json").write_text(json.dumps(summary))
    assert main(["bench-pool", str(runs / "short11"), str(other), "--out", str(tmp_path / "pooled")]) == 0
    printed = capsys.readouterr().out
    assert "0123456789, " in printed or ", 0123456789" in printed
    assert "note: the runs were made from different code" in printed


def test_a_rerun_replaces_the_episodes_it_holds(runs, tmp_path, capsys):
    # `bench --episodes`: two episodes of short12 run again. On the same code they come out the
    # same; edited as a fix might change them, they must take the place of the pooled two.
    short = _episodes(runs / "short12")
    picked = [short[0]["seed"], short[3]["seed"]]
    rerun = tmp_path / "rerun"
    assert main(["bench", "--episodes", f"{picked[0]},{picked[1]}", "--controller", "paper", "--out", str(rerun),
                 "--workers", "1", "--max-steps", "300", "--no-progress"]) == 0
    again = _episodes(rerun)
    assert [r["seed"] for r in again] == picked and again == [short[0], short[3]]  # same code: the same episodes
    for r in again:  # as if a fix had changed them
        r["outcome"], r["steps"] = "failed", 7
    (rerun / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in again))
    out = tmp_path / "pooled"
    capsys.readouterr()
    assert main(["bench-pool", str(runs / "short11"), str(runs / "short12"), "--rerun", str(rerun),
                 "--out", str(out)]) == 0
    pooled = _episodes(out)
    expect = _episodes(runs / "short11") + [again[0], *short[1:3], again[1], *short[4:]]
    assert pooled == expect and len(pooled) == 12
    s = json.loads((out / "summary.json").read_text())
    assert s["meta"]["rerun_n"] == 2 and s["controllers"]["paper"]["n"] == 12
    assert "2 episodes replaced by their reruns" in capsys.readouterr().out
    assert "2 episodes are reruns" in (out / "report.md").read_text()
    # A later fix rerun where it acts: given after another --rerun, it replaces what that one left.
    later = tmp_path / "later"
    shutil.copytree(rerun, later)
    again[1]["steps"] = 9
    (later / "episodes.jsonl").write_text(json.dumps(again[1]) + "\n")
    assert main(["bench-pool", str(runs / "short11"), str(runs / "short12"), "--rerun", str(rerun),
                 "--rerun", str(later), "--out", str(tmp_path / "layered")]) == 0
    layered = _episodes(tmp_path / "layered")
    assert layered == expect[:9] + [again[1]] + expect[10:] and layered[9] != pooled[9]
    s = json.loads((tmp_path / "layered" / "summary.json").read_text())
    assert s["meta"]["rerun_n"] == 2 and s["meta"]["rerun_layers"] == [[str(rerun)], [str(later)]]
    assert "in 2 layers" in (tmp_path / "layered" / "report.md").read_text()


@pytest.mark.parametrize("case, message", [
    ("not pooled", "is in none of the pooled runs"),
    ("twice", "is rerun twice"),
    ("unlike", "max_steps is 3000"),
])
def test_bad_reruns_are_refused(runs, tmp_path, capsys, case, message):
    args = {"not pooled": ["--rerun", str(runs / "short11")],  # short11 is not among the pooled runs here
            "twice": ["--rerun", str(runs / "short12"), str(runs / "short12")],
            "unlike": ["--rerun", str(runs / "base12")]}[case]
    out = tmp_path / "out"
    assert main(["bench-pool", str(runs / "short12"), *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("episodes, message", [("12,x", "'x' is not an episode seed"), ("5,5", "5 is given twice"),
                                                 ("", "'' is not an episode seed")])
def test_bad_episode_lists_are_refused(tmp_path, capsys, episodes, message):
    out = tmp_path / "out"
    assert main(["bench", "--episodes", episodes, "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("case, message", [
    ("repeat", "episode seed"),  # the same run twice: every target counted twice
    ("mixed", "max_steps is 3000"),
    ("missing", "no summary.json"),
    ("disjoint", "--baseline: no episode seed in common"),
    ("edited", "episode 2: no outcome"),
])
def test_bad_pools_are_refused_and_write_nothing(runs, tmp_path, capsys, case, message):
    edited = tmp_path / "edited"
    edited.mkdir()
    (edited / "summary.json").write_text((runs / "short12" / "summary.json").read_text())
    rows = _episodes(runs / "short12")
    del rows[1]["outcome"]
    (edited / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    args = {"edited": [str(runs / "short11"), str(edited)],
            "repeat": [str(runs / "short11"), str(runs / "short11")],
            "mixed": [str(runs / "short11"), str(runs / "base12")],
            "missing": [str(runs / "short11"), str(tmp_path)],
            "disjoint": [str(runs / "short11"), "--baseline", str(runs / "base12")]}[case]
    out = tmp_path / "out"
    assert main(["bench-pool", *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not out.exists()


def test_a_pool_is_never_written_over(runs, tmp_path, capsys):
    out = tmp_path / "pooled"
    assert main(["bench-pool", str(runs / "short11"), "--out", str(out)]) == 0
    before = {f: (out / f).read_bytes() for f in ("episodes.jsonl", "summary.json", "report.md")}
    assert main(["bench-pool", str(runs / "short12"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "never overwritten" in err and "Traceback" not in err
    assert {f: (out / f).read_bytes() for f in before} == before
