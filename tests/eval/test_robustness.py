"""``eyels bench --robustness``: the standard fault levels beside the clean run, from one run's records."""

import json

from app.cli import main
from app.eval.robustness import robustness_levels


def test_robustness_table_has_every_level_and_the_clean_figures_stay_clean(tmp_path):
    out = tmp_path / "rb"
    assert main(["bench", "--n", "2", "--seed", "3", "--controller", "eyels+", "--robustness", "--workers", "1",
                 "--no-progress", "--out", str(out)]) == 0
    report = (out / "report.md").read_text()
    labels = ["none", *[level.label() for level in robustness_levels()]]
    table = report.split("## Fault robustness", 1)[1]
    for label in labels:
        assert f"| {label} |" in table
    rows = json.loads((out / "sweep.json").read_text())["eyels+"]
    assert [r["faults"] for r in rows] == labels and all(r["n"] == 2 for r in rows)
    records = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert len(records) == 2 * len(labels)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["controllers"]["eyels+"]["n"] == 2  # the summary is the clean run's


def test_robustness_refuses_a_faulted_or_image_bench(tmp_path, capsys):
    assert main(["bench", "--n", "2", "--robustness", "--faults", "jitter_px=1", "--out", str(tmp_path / "a")]) == 2
    assert "--robustness" in capsys.readouterr().err
    assert not (tmp_path / "a").exists()
