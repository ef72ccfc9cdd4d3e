"""``eyels bench``: the paper's simulation study for one or more controllers, with report and figures.

Every episode is a task on a Dask cluster (``--workers`` local processes or ``--scheduler``); each
record is in ``DIR/episodes.jsonl`` as soon as it finishes, and ``--resume DIR`` finishes a run
that stopped. The summary, report and figures are made from the records once all are in.
"""

from __future__ import annotations

import argparse
import json

from app.commands.common import add_parts_arg, add_run_dir_args, chosen_parts, open_run, stopped
from app.control.parts import label
from app.errors import UserError
from app.eval.bench import (
    SETTING_FLAGS,
    check_args,
    episode_seeds,
    episode_tasks,
    load_average,
    parse_episode_seeds,
    run_episodes,
    run_settings,
)
from app.eval.cluster import Cluster, add_cluster_args
from app.eval.code_version import code_version
from app.eval.episode import run_episode
from app.eval.faults import FaultConfig, parse_faults
from app.eval.plots import depth_error_figure, xy_error_figure, z_trajectory_figure
from app.eval.report import report_markdown, summarize, summary_line, target_statistics
from app.eval.robustness import robustness_levels, robustness_markdown, robustness_rows
from app.eval.run_dir import RunDir

# What a finished run writes besides run.json, episodes.jsonl and times.jsonl (none is overwritten).
OUTPUTS = ("summary.json", "report.md", "sweep.json", "depth_error.png", "xy_error.png", "z_trajectory.png")


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("bench", help="run the paper's simulation benchmark and write a report")
    p.add_argument("--n", type=int, default=1926, help="episodes per controller (default 1926, as the paper)")
    p.add_argument("--seed", type=int, default=0, help="bench seed; episode seeds derive from it")
    p.add_argument("--split", default="dev", choices=("dev", "test"), help="episode seed stream: dev (traced "
                   "on, the README's pool) or test (never traced on; rules are judged there)")
    p.add_argument("--episodes", metavar="S,S,...", help="run these episode seeds instead (a rerun of some "
                   "episodes of earlier benches, e.g. after a fix; see bench-pool --rerun)")
    p.add_argument("--controller", default="paper,eyels+", help="comma-separated controllers (default both)")
    p.add_argument("--perception", default="oracle", help="perception kind (default oracle)")
    add_parts_arg(p)
    add_run_dir_args(p)
    add_cluster_args(p)
    p.add_argument("--max-steps", type=int, default=3000, help="steps before an episode counts as stuck")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--auto-light", action="store_true", help="automatic light correction when the needle and "
                   "its shadow overlap (the paper's Fig. diffcase)")
    p.add_argument("--faults", metavar="K=V,...[;K=V,...]", help="seeded fault injection; several levels "
                   "separated by ';' print one table row per level (see eyels faults-sweep)")
    p.add_argument("--robustness", action="store_true", help="also run the same seeds at the standard fault "
                   "levels (faults-sweep's defaults and jitter_px=2,step_error=0.1,dropout=0.1): a table in "
                   "report.md; the figures and paper tables stay the clean run's")
    return p


def _z_traces(records: list[dict], controllers: list[str], perception: str, max_steps: int,
              parts: frozenset[str]) -> dict:
    first = [r for r in records if r["controller"] == controllers[0] and r["outcome"] == "landed"]
    traces: dict[str, dict] = {c: {} for c in controllers}
    for kind in ("floating", "retinal"):
        pick = next((r for r in first if r["target_type"] == kind), None)
        if pick is None:
            continue
        for c in controllers:
            res = run_episode(pick["seed"], c, perception, max_steps=max_steps, keep_z=True, parts=parts)
            traces[c][kind] = {"z": res.z_trace, "target_z": pick["target_mm"][2], "seed": pick["seed"]}
    return traces


def _sessions(run: RunDir, key: str) -> str:
    """The distinct values of ``key`` over the run's sessions (code, workers), in order."""
    return ", ".join(dict.fromkeys(str(t.get(key) or "not recorded") for t in run.times)) or "–"


def run(args: argparse.Namespace) -> int:
    controllers = [c.strip() for c in args.controller.split(",") if c.strip()]
    if not controllers:
        raise UserError("--controller: give at least one controller")
    if args.max_steps <= 0:
        raise UserError(f"--max-steps: {args.max_steps} must be positive")
    seeds = None if args.episodes is None else parse_episode_seeds(args.episodes)
    n = args.n if seeds is None else len(seeds)
    check_args(n, controllers, args.perception, args.workers)  # refuse before creating anything
    parts = chosen_parts(args, "oracle" if args.faults and ";" in args.faults else args.perception)
    sweep = bool(args.faults and ";" in args.faults)
    if seeds is not None and sweep:
        raise UserError("--episodes: give one --faults level with it (the sweep runs its own seeds)")
    for level in (args.faults or "").split(";"):
        parse_faults(level.strip() or None)
    if sweep:  # several levels: the fault-sweep table, per controller
        from app.commands.faults_sweep import check_levels, sweep_levels

        levels = check_levels(args, controllers, args.faults)
        settings = run_settings("bench", n, args.seed, args.split, None, controllers, "oracle", args.max_steps,
                                args.auto_light, levels, parts)
        run_dir, rows = sweep_levels(args, controllers, levels, settings, SETTING_FLAGS, parts)
        if rows is None:
            return 130
        (run_dir.path / "sweep.json").write_text(json.dumps(rows, indent=2) + "\n")
        return 0
    faults = parse_faults(args.faults)
    levels = [faults]
    if getattr(args, "robustness", False):
        if not faults.clean or args.perception != "oracle":
            raise UserError("--robustness: the standard fault levels run beside a clean, oracle-perception bench "
                            "(drop --faults and --perception)")
        levels += robustness_levels()
    settings = run_settings("bench", n, args.seed, args.split, seeds, controllers, args.perception,
                            args.max_steps, args.auto_light, levels, parts)
    seeds = episode_seeds(args.seed, n, args.split) if seeds is None else seeds
    tasks = episode_tasks(seeds, controllers, levels, args.perception, args.max_steps, args.auto_light, parts)
    code = code_version()  # now, not when the run ends: the checkout may move on meanwhile
    with Cluster(args.workers, args.scheduler) as cluster:  # reached before anything is written
        run_dir = open_run(args, settings, OUTPUTS, SETTING_FLAGS)
        try:
            records = run_episodes(tasks, cluster, run_dir, progress=not args.no_progress, code=code)
        except KeyboardInterrupt:
            run_dir.close()
            return stopped(run_dir, len(tasks))
    run_dir.finish(records)
    write_report(run_dir, records, controllers, args, faults, parts)
    return 0


def write_report(run_dir: RunDir, records: list[dict], controllers: list[str], args: argparse.Namespace,
                 faults: FaultConfig, parts: frozenset[str]) -> None:
    """Everything a finished run writes besides its records, made from the records (and the sessions'
    times) alone, so that a resumed run's report equals an uninterrupted one's: summary.json,
    report.md, the figures, and the closing lines printed. The one place a bench report is built."""
    out = run_dir.path
    labels = list(dict.fromkeys(r["faults"] for r in records))  # the run's levels, the main one first
    extra = labels[1:]
    records, every = [r for r in records if r["faults"] == faults.label()], records
    n = len(records) // len(controllers)
    match = {"faults": faults.label()} if extra else {}
    summaries = {c: summarize([r for r in records if r["controller"] == c], run_dir.wall_s(controller=c, **match))
                 for c in controllers}
    targets = target_statistics([r for r in records if r["controller"] == controllers[0]])
    load_start = run_dir.times[0]["load_start"] if run_dir.times else load_average()
    load_end = run_dir.times[-1]["load_end"] if run_dir.times else load_average()
    meta = {"n": n, "seed": args.seed if args.episodes is None else "episodes given",
            "split": args.split if args.episodes is None else "episodes given", "perception": args.perception,
            "workers": _sessions(run_dir, "workers"), "max_steps": args.max_steps, "faults": faults.label(),
            "auto_light": args.auto_light, "load_start": load_start, "load_end": load_end,
            "code": _sessions(run_dir, "code"), "parts": label(parts)}
    (out / "summary.json").write_text(json.dumps({"meta": meta, "targets": targets, "controllers": summaries},
                                                 indent=2) + "\n")
    report = report_markdown(summaries, targets, meta)
    if extra:
        rows = robustness_rows(every, controllers, [faults.label(), *extra])
        (out / "sweep.json").write_text(json.dumps(rows, indent=2) + "\n")
        report += "\n" + robustness_markdown(rows)
    (out / "report.md").write_text(report)
    depth_error_figure(records, out / "depth_error.png")
    xy_error_figure(records, out / "xy_error.png")
    z_trajectory_figure(_z_traces(records, controllers, args.perception, args.max_steps, parts),
                        out / "z_trajectory.png")
    for c, s in summaries.items():
        steps = max(sum(r["steps"] for r in records if r["controller"] == c), 1)
        cpu = run_dir.cpu_s(controller=c, **match)
        print(summary_line(c, s) + f", cpu {cpu:.1f} s = {1000 * cpu / steps:.3f} ms/step"
              + (f", faults {faults.label()}" if not faults.clean else "") + (", auto light" if args.auto_light else ""))
    print(f"load average {load_start} (start) → {load_end} (end); report: {out / 'report.md'}")
