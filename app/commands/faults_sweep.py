"""``eyels faults-sweep``: landing rate and minimum clearance at a few levels of each fault type."""

from __future__ import annotations

import argparse
import json

from app.commands.common import make_out_dir
from app.errors import UserError
from app.eval.bench import check_args
from app.eval.fault_sweep import TABLE_HEADER, parse_levels, run_sweep, sweep_table, table_line


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("faults-sweep", help="the benchmark under seeded faults: one table row per fault level")
    p.add_argument("--n", type=int, default=300, help="episodes per level (default 300)")
    p.add_argument("--seed", type=int, default=0, help="bench seed; episode and fault seeds derive from it")
    p.add_argument("--split", default="dev", choices=("dev", "test"), help="episode seed stream (as eyels bench)")
    p.add_argument("--controller", default="eyels+", help="controller (default eyels+)")
    p.add_argument("--levels", metavar="SPEC;SPEC", help="fault levels, ';' between them, e.g. "
                   "'dropout=0.1;jitter_px=2' (default: clean, then 3 levels of each fault type)")
    p.add_argument("--auto-light", action="store_true", help="automatic light correction on")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--max-steps", type=int, default=3000, help="steps before an episode counts as stuck")
    p.add_argument("--out", metavar="DIR", help="also write DIR/sweep.json and DIR/sweep.md")
    return p


def run_levels(args: argparse.Namespace, spec: str | None) -> list[dict]:
    """Validate, then print the table row by row as the levels finish (shared with ``eyels bench``)."""
    check_args(args.n, [args.controller], "oracle", args.workers)
    if args.max_steps <= 0:
        raise UserError(f"--max-steps: {args.max_steps} must be positive")
    levels = parse_levels(spec)
    if not levels:
        raise UserError("--levels: give at least one level")
    split = getattr(args, "split", "dev")
    print(f"{args.controller}, {args.n} episodes per level, seed {args.seed} ({split} split)"
          + (", auto light" if args.auto_light else ""))
    print(TABLE_HEADER, flush=True)
    return run_sweep(args.n, args.seed, args.controller, levels, args.workers, args.max_steps, args.auto_light,
                     on_row=lambda row: print(table_line(row), flush=True), split=split)


def run(args: argparse.Namespace) -> int:
    out = make_out_dir(args.out) if args.out else None
    rows = run_levels(args, args.levels)
    if out is not None:
        (out / "sweep.json").write_text(json.dumps(rows, indent=2) + "\n")
        (out / "sweep.md").write_text(sweep_table(rows))
    return 0
