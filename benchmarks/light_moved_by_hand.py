"""The retina shield when the operator moves the light once during an approach (docs/shield.md,
"Next"): a shadow end standing still at a few lengths, one hand-made light move, and for each
controller and move the landings, retina contacts and the bound above the truth.

    PYTHONPATH=. python benchmarks/light_moved_by_hand.py --split test --n 40 --seed 191 [--when 0.6]

The move is made after the step whose reading the shield first refused (``--when refusal``), or
once the needle first comes within ``--when MM`` of the retina (the simulator's truth picks the
moment). The automatic light correction turns the light a degree a frame, so a placement lasts a
few frames; a move by hand (the dashboard's sliders, a light script) leaves one placement for the
rest of the approach, whose first readings have none below them to be refused by. Oracle
perception with the standing-end fault; a printout, not a test.
"""

from __future__ import annotations

import argparse

from app.eval.adversaries import run_with_one_light_move
from app.eval.bench import episode_seeds
from app.sim.state import LightCommand

MOVES = {  # the operator's one move: name → (dr_mm, dh_deg, dv_deg)
    "turn +10°": LightCommand(0.0, 10.0, 0.0),
    "turn −10°": LightCommand(0.0, -10.0, 0.0),
    "tilt +5°": LightCommand(0.0, 0.0, 5.0),
    "in 1 mm": LightCommand(1.0, 0.0, 0.0),
}


def _within_mm(text: str) -> float | None:
    if text == "refusal":
        return None
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0.0:
        raise argparse.ArgumentTypeError(f"{text!r}: give 'refusal' or a clearance in mm above 0")
    return value


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=40, help="episodes")
    p.add_argument("--seed", type=int, default=191, help="bench seed")
    p.add_argument("--split", choices=("dev", "test"), default="test")
    p.add_argument("--standing-px", default="20,30", help="standing lengths (px), comma-separated")
    p.add_argument("--controller", default="paper,gap-trusting", help="controllers, comma-separated")
    p.add_argument("--max-steps", type=int, default=1500)
    p.add_argument("--when", type=_within_mm, default=None, metavar="refusal|MM",
                   help="move after the first refused reading (default), or once the needle is within MM of the retina")
    args = p.parse_args(argv)
    seeds = episode_seeds(args.seed, args.n, split=args.split)
    print("| controller | standing px | move | landed | contacts | nearest mm | bound above the truth: episodes (most mm) |")
    print("|---|---|---|---|---|---|---|")
    for controller in args.controller.split(","):
        for px in (float(v) for v in args.standing_px.split(",")):
            for name, move in MOVES.items():
                runs = [run_with_one_light_move(seed, controller, px, move, args.when, args.max_steps)[0] for seed in seeds]
                over = [s.shield_over_truth_mm for s in runs if s.shield_over_truth_mm > 0.0]
                print(f"| {controller} | {px:g} | {name} | {sum(s.outcome == 'landed' for s in runs)}/{len(runs)} | "
                      f"{sum(any(r.contact for r in s.history) for s in runs)} | "
                      f"{min(s.min_clearance_mm for s in runs):.3f} | {len(over)} ({max(over, default=0.0):.3f}) |",
                      flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
