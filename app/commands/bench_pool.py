"""``eyels bench-pool``: bench runs made alike pooled into one report, optionally against a baseline
(the oracle on the same seeds) with issue 5's closed-loop targets."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from app.commands.common import make_out_dir
from app.errors import UserError
from app.eval.bench import write_episodes
from app.eval.plots import depth_error_figure, xy_error_figure
from app.eval.pool import against_baseline, comparison_markdown, load_run, pool
from app.eval.report import report_markdown, summarize, summary_line, target_statistics
from app.eval.run_dir import held_files


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("bench-pool", help="pool `eyels bench` runs into one report, against a baseline")
    p.add_argument("runs", nargs="+", metavar="DIR", help="`eyels bench` output folders, run alike on distinct seeds")
    p.add_argument("--baseline", nargs="+", metavar="DIR", help="bench folders of the baseline (the oracle) "
                   "on the same seeds: the report holds the runs against it")
    p.add_argument("--rerun", nargs="+", action="append", metavar="DIR", help="`eyels bench --episodes` folders, "
                   "run alike: each of their episodes replaces the pooled one of the same seed (a fix rerun where "
                   "it acts); given again, the later folders replace what the ones before left (a later fix)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (one that holds a pool is refused)")
    return p


POOL_FILES = ("episodes.jsonl", "summary.json", "report.md")


def _check_new(out: Path) -> None:
    """A pool's files are never overwritten: ``out`` holding any of them is refused."""
    held = held_files(out, POOL_FILES)
    if held:
        raise UserError(f"--out: {out} already holds {held[0]} (a pool's files are never overwritten: "
                        "give another folder, or remove that one first)")


def run(args: argparse.Namespace) -> int:
    _check_new(Path(args.out))
    meta, records, wall = pool([load_run(d) for d in args.runs],
                               [[load_run(d) for d in layer] for layer in args.rerun or ()])
    base = None
    if args.baseline:
        _, base, _ = pool([load_run(d) for d in args.baseline])
    by_controller: dict[str, list[dict]] = {}
    for r in records:
        by_controller.setdefault(r["controller"], []).append(r)
    summaries = {c: summarize(rs, wall.get(c, 0.0)) for c, rs in by_controller.items()}
    targets = target_statistics(next(iter(by_controller.values())))
    comparisons = {}  # all refusals come before anything is written
    lines = [report_markdown(summaries, targets, meta, z_trajectory=False)]
    if base is not None:
        label = f"{base[0].get('perception', 'the baseline')} ({', '.join(args.baseline)})"
        for c, ours in by_controller.items():
            theirs = [r for r in base if r["controller"] == c]
            if not theirs:
                raise UserError(f"--baseline: no {c} episodes in {', '.join(args.baseline)}")
            comparisons[c] = against_baseline(ours, theirs)
            lines += comparison_markdown(c, comparisons[c], label)
    out = make_out_dir(args.out)
    write_episodes(records, out / "episodes.jsonl")
    (out / "summary.json").write_text(json.dumps({"meta": meta, "targets": targets, "controllers": summaries,
                                                  "against_baseline": comparisons}, indent=2) + "\n")
    (out / "report.md").write_text("\n".join(lines))
    depth_error_figure(records, out / "depth_error.png")
    xy_error_figure(records, out / "xy_error.png")
    print(f"pooled {len(args.runs)} runs: {meta['n']} episodes, {meta['perception']} perception, bench seeds {meta['seed']}, "
          f"code {meta['code']}")
    if args.rerun:
        print(f"{meta['rerun_n']} episodes replaced by their reruns (code {meta['rerun_code']}; "
              f"the pooled runs: {meta['pooled_code']})")
    if ", " in meta["code"]:  # settings are checked; which code ran is only told
        print("note: the runs were made from different code (or some did not record it)")
    for c, s in summaries.items():
        print(summary_line(c, s))
        if c in comparisons:
            k = comparisons[c]
            ratios = ", ".join(f"{name} " + ("–" if e["ratio"] is None else f"{e['ratio']:.2f}×")
                               for name, e in k["errors"].items())
            share = "–" if k["landed_share"] is None else f"{100 * k['landed_share']:.1f} %"
            print(f"{'':>7}  against the baseline on {k['n']} seeds: landed {k['landed']} vs {k['baseline_landed']} "
                  f"({share}), {ratios}")
    print(f"report: {out / 'report.md'}")
    return 0
