"""``eyels faults-sweep``: landing rate and minimum clearance at a few levels of each fault type."""

from __future__ import annotations

import argparse
import json

from app.commands.common import add_parts_arg, add_run_dir_args, chosen_parts, open_run, stopped
from app.errors import UserError
from app.eval.bench import SETTING_FLAGS, check_args, episode_seeds, episode_tasks, run_settings
from app.eval.cluster import Cluster, add_cluster_args
from app.eval.code_version import code_version
from app.eval.fault_sweep import TABLE_HEADER, parse_levels, run_sweep, sweep_table, table_line
from app.eval.faults import FaultConfig
from app.eval.run_dir import RunDir

OUTPUTS = ("sweep.json", "sweep.md")  # what a finished run writes (never overwritten)


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("faults-sweep", help="the benchmark under seeded faults: one table row per fault level")
    p.add_argument("--n", type=int, default=300, help="episodes per level (default 300)")
    p.add_argument("--seed", type=int, default=0, help="bench seed; episode and fault seeds derive from it")
    p.add_argument("--split", default="dev", choices=("dev", "test"), help="episode seed stream (as eyels bench)")
    p.add_argument("--controller", default="eyels+", help="controller (default eyels+)")
    add_parts_arg(p)
    p.add_argument("--levels", metavar="SPEC;SPEC", help="fault levels, ';' between them, e.g. "
                   "'dropout=0.1;jitter_px=2' (default: clean, then 3 levels of each fault type)")
    p.add_argument("--auto-light", action="store_true", help="automatic light correction on")
    add_cluster_args(p)
    p.add_argument("--max-steps", type=int, default=3000, help="steps before an episode counts as stuck")
    add_run_dir_args(p, required=False)
    p.set_defaults(no_progress=True)
    return p


def sweep_levels(args: argparse.Namespace, controllers: list[str], levels: list[FaultConfig], settings: dict,
                 flags: dict[str, str], parts: frozenset[str]) -> tuple[RunDir, dict[str, list[dict]] | None]:
    """Run the levels for each controller, printing the table row by row as the levels finish (shared
    with ``eyels bench --faults A;B``): the run's folder, and its rows per controller (None when
    stopped by Ctrl-C; what finished is kept in the folder)."""
    split = getattr(args, "split", "dev")
    seeds = episode_seeds(args.seed, args.n, split)
    tasks = episode_tasks(seeds, controllers, levels, "oracle", args.max_steps, args.auto_light, parts)
    seen: set[str] = set()

    def on_row(controller: str, row: dict) -> None:
        if controller not in seen:
            seen.add(controller)
            print(f"{controller}, {args.n} episodes per level, seed {args.seed} ({split} split)"
                  + (", auto light" if args.auto_light else ""))
            print(TABLE_HEADER, flush=True)
        print(table_line(row), flush=True)

    code = code_version()
    with Cluster(args.workers, args.scheduler) as cluster:  # reached before anything is written
        run = open_run(args, settings, OUTPUTS, flags)
        try:
            records, rows = run_sweep(tasks, cluster, run, on_row, progress=not args.no_progress, code=code)
        except KeyboardInterrupt:
            run.close()
            stopped(run, len(tasks))
            return run, None
    run.finish(records)
    return run, rows


def check_levels(args: argparse.Namespace, controllers: list[str], spec: str | None) -> list[FaultConfig]:
    check_args(args.n, controllers, "oracle", args.workers)
    if args.max_steps <= 0:
        raise UserError(f"--max-steps: {args.max_steps} must be positive")
    levels = parse_levels(spec)
    if not levels:
        raise UserError("--levels: give at least one level")
    return levels


def run(args: argparse.Namespace) -> int:
    levels = check_levels(args, [args.controller], args.levels)
    parts = chosen_parts(args, "oracle")
    settings = run_settings("faults-sweep", args.n, args.seed, args.split, None, [args.controller], "oracle",
                            args.max_steps, args.auto_light, levels, parts)
    run_dir, rows = sweep_levels(args, [args.controller], levels, settings, {**SETTING_FLAGS, "faults": "--levels"},
                                 parts)
    if rows is None:
        return 130
    if run_dir.path is not None:
        (run_dir.path / "sweep.json").write_text(json.dumps(rows[args.controller], indent=2) + "\n")
        (run_dir.path / "sweep.md").write_text(sweep_table(rows[args.controller]))
    return 0
