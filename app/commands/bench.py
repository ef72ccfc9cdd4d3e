"""``eyels bench``: the paper's simulation study for one or more controllers, with report and figures."""

from __future__ import annotations

import argparse
import json
import os

from app.commands.common import make_out_dir
from app.errors import UserError
from app.eval.bench import check_args, parse_episode_seeds, run_bench, write_episodes
from app.eval.code_version import code_version
from app.eval.episode import run_episode
from app.eval.faults import parse_faults
from app.eval.plots import depth_error_figure, xy_error_figure, z_trajectory_figure
from app.eval.report import report_markdown, summarize, summary_line, target_statistics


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
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--max-steps", type=int, default=3000, help="steps before an episode counts as stuck")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--auto-light", action="store_true", help="automatic light correction when the needle and "
                   "its shadow overlap (the paper's Fig. diffcase)")
    p.add_argument("--faults", metavar="K=V,...[;K=V,...]", help="seeded fault injection; several levels "
                   "separated by ';' print one table row per level (see eyels faults-sweep)")
    return p


def _load() -> str:
    return "/".join(f"{v:.2f}" for v in os.getloadavg())


def _z_traces(records: list[dict], controllers: list[str], perception: str, max_steps: int) -> dict:
    first = [r for r in records if r["controller"] == controllers[0] and r["outcome"] == "landed"]
    traces: dict[str, dict] = {c: {} for c in controllers}
    for kind in ("floating", "retinal"):
        pick = next((r for r in first if r["target_type"] == kind), None)
        if pick is None:
            continue
        for c in controllers:
            res = run_episode(pick["seed"], c, perception, max_steps=max_steps, keep_z=True)
            traces[c][kind] = {"z": res.z_trace, "target_z": pick["target_mm"][2], "seed": pick["seed"]}
    return traces


def run(args: argparse.Namespace) -> int:
    controllers = [c.strip() for c in args.controller.split(",") if c.strip()]
    if not controllers:
        raise UserError("--controller: give at least one controller")
    if args.max_steps <= 0:
        raise UserError(f"--max-steps: {args.max_steps} must be positive")
    seeds = None if args.episodes is None else parse_episode_seeds(args.episodes)
    n = args.n if seeds is None else len(seeds)
    check_args(n, controllers, args.perception, args.workers)  # refuse before creating anything
    if seeds is not None and args.faults and ";" in args.faults:
        raise UserError("--episodes: give one --faults level with it (the sweep runs its own seeds)")
    for level in (args.faults or "").split(";"):
        parse_faults(level.strip() or None)
    out = make_out_dir(args.out)
    if args.faults and ";" in args.faults:  # several levels: the fault-sweep table, per controller
        from app.commands.faults_sweep import run_levels

        rows = [run_levels(argparse.Namespace(**{**vars(args), "controller": c}), args.faults) for c in controllers]
        (out / "sweep.json").write_text(json.dumps(dict(zip(controllers, rows, strict=True)), indent=2) + "\n")
        return 0
    faults = parse_faults(args.faults)
    code = code_version()  # now, not when the run ends: the checkout may move on meanwhile
    load_start = _load()
    cpu_s: dict[str, float] = {}
    records, wall = run_bench(n, args.seed, controllers, args.perception, args.workers, args.max_steps,
                              progress=not args.no_progress, faults=faults, auto_light=args.auto_light, cpu_s=cpu_s,
                              seeds=seeds, split=args.split)
    load_end = _load()
    write_episodes(records, out / "episodes.jsonl")
    summaries = {c: summarize([r for r in records if r["controller"] == c], wall[c]) for c in controllers}
    targets = target_statistics([r for r in records if r["controller"] == controllers[0]])
    meta = {"n": n, "seed": args.seed if seeds is None else "episodes given",
            "split": args.split if seeds is None else "episodes given", "perception": args.perception, "workers": args.workers,
            "max_steps": args.max_steps, "faults": faults.label(), "auto_light": args.auto_light, "load_start": load_start, "load_end": load_end,
            "code": code}
    (out / "summary.json").write_text(json.dumps({"meta": meta, "targets": targets, "controllers": summaries},
                                                 indent=2) + "\n")
    (out / "report.md").write_text(report_markdown(summaries, targets, meta))
    depth_error_figure(records, out / "depth_error.png")
    xy_error_figure(records, out / "xy_error.png")
    z_trajectory_figure(_z_traces(records, controllers, args.perception, args.max_steps), out / "z_trajectory.png")
    for c, s in summaries.items():
        steps = max(sum(r["steps"] for r in records if r["controller"] == c), 1)
        print(summary_line(c, s) + f", cpu {cpu_s[c]:.1f} s = {1000 * cpu_s[c] / steps:.3f} ms/step"
              + (f", faults {faults.label()}" if not faults.clean else "") + (", auto light" if args.auto_light else ""))
    print(f"load average {load_start} (start) → {load_end} (end); report: {out / 'report.md'}")
    return 0
