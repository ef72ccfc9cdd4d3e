"""``eyels autorun``: one headless episode, phase by phase, with an optional JSONL trace."""

from __future__ import annotations

import argparse
import json

from app.commands.common import add_parts_arg, add_scenario_args, chosen_parts
from app.config import load_scenario
from app.control.base import CONTROLLERS
from app.errors import UserError
from app.eval.episode import parse_target, reach_problem, scenario_for
from app.eval.faults import parse_faults
from app.eval.light_assist import apply_due_moves, parse_light_moves
from app.eval.perceive import PERCEPTIONS
from app.eval.session import Session


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("autorun", help="run one episode headless and print each phase change")
    add_scenario_args(p)
    p.add_argument("--target", metavar="X,Y,Z", help="target position in mm (replaces the sampled one)")
    p.add_argument("--type", choices=("floating", "retinal"), default="floating",
                   help="target type for --target (retinal: z snaps onto the retina below x, y)")
    p.add_argument("--controller", default="paper", help=f"one of {', '.join(CONTROLLERS)} (default paper)")
    p.add_argument("--perception", default="oracle", help=f"one of {', '.join(PERCEPTIONS)} (default oracle)")
    add_parts_arg(p)
    p.add_argument("--trace", metavar="FILE", help="write every step (state, features, decision) as JSONL")
    p.add_argument("--max-steps", type=int, default=3000, help="steps before the episode counts as stuck")
    p.add_argument("--auto-light", action="store_true", help="rotate the light automatically when the "
                   "needle and its shadow overlap (the paper's Fig. diffcase)")
    p.add_argument("--light-move", metavar="SPEC", help="operator light moves: 'step=K,dh_deg=…,dv_deg=…,dr_mm=…' "
                   "(';' between moves); made at step K or when the controller asks for the light")
    p.add_argument("--light-script", metavar="FILE", help="light moves, one SPEC per line ('#' comments)")
    p.add_argument("--faults", metavar="K=V,...", help="seeded fault injection, e.g. 'dropout=0.1,jitter_px=2' "
                   "(keys: dropout, jitter_px, false_positive, angle_deg, step_error, trocar_offset_mm, latency_frames)")
    return p


def run(args: argparse.Namespace) -> int:
    if args.controller not in CONTROLLERS:
        raise UserError(f"--controller: unknown {args.controller!r} (allowed: {', '.join(CONTROLLERS)})")
    if args.perception not in PERCEPTIONS:
        raise UserError(f"--perception: unknown {args.perception!r} (allowed: {', '.join(PERCEPTIONS)})")
    if args.max_steps <= 0:
        raise UserError(f"--max-steps: {args.max_steps} must be positive")
    faults = parse_faults(args.faults)
    parts = chosen_parts(args, args.perception)
    moves = parse_light_moves(args.light_move, args.light_script)
    if args.scenario:
        cfg = load_scenario(args.scenario)
        if args.target:
            target = parse_target(args.target, args.type, cfg.eye.radius_mm)
            cfg = scenario_for(args.seed, target, cfg)
    else:
        target = parse_target(args.target, args.type) if args.target else None
        cfg = scenario_for(args.seed, target)
    why = reach_problem(cfg)
    if why:
        raise UserError(why)
    trace = None
    if args.trace:
        try:
            trace = open(args.trace, "w")  # noqa: SIM115 (kept open for the whole episode)
        except OSError as e:
            raise UserError(f"--trace: cannot write {args.trace} ({e.strerror})") from None
    s = Session(cfg, args.controller, args.perception, max_steps=args.max_steps, faults=faults,
                fault_seed=args.seed, auto_light=args.auto_light, parts=parts)
    t = cfg.target
    print(f"scenario {cfg.name}: {t.type} target at ({', '.join(f'{v:.3f}' for v in t.position_mm)}) mm, "
          f"controller {args.controller}, perception {args.perception}"
          + (f", faults {faults.label()}" if not faults.clean else "") + (", auto light" if args.auto_light else ""))
    phase = None
    try:
        while apply_due_moves(s, moves) or not s.done:
            if s.done:
                continue
            rec = s.step()
            if trace is not None:
                trace.write(json.dumps(rec.to_json()) + "\n")
            d = rec.decision
            if d.phase != phase:
                phase = d.phase
                print(f"step {rec.step_index:5d}  {phase:<24} {d.situation or '':<7} {d.explanation}")
    finally:
        if trace is not None:
            trace.close()
    tip, tgt = s.state.needle_tip_mm, s.state.target_mm
    print(f"outcome {s.outcome}{f' ({s.reason})' if s.reason else ''} after {len(s.history)} steps: "
          f"depth error {tip[2] - tgt[2]:+.3f} mm, xy error {((tip[:2] - tgt[:2]) ** 2).sum() ** 0.5:.3f} mm, "
          f"min clearance {s.min_clearance_mm:.3f} mm")
    return 0 if s.outcome == "landed" else 1
