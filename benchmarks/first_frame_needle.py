"""How often the YOLO model misses the needle on an episode's first frame, and how often the
``needle_fallback`` stage's thresholds find it there (issue 33: a stage earns its place).

    PYTHONPATH=. python benchmarks/first_frame_needle.py --n 1000 --seed 3301 --split test

An episode whose first frame shows no needle to the perception is lost before it starts; the
closed-loop ablations see such episodes too rarely to judge the stage. A printout, not a test.
"""

from __future__ import annotations

import argparse

from app.eval.bench import episode_seeds
from app.eval.episode import scenario_for
from app.eval.feat_eval import mask_iou
from app.perception.segmentation import make_segmenter
from app.sim import reset
from app.sim.render import Renderer


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=1000, help="episodes (their first frames)")
    p.add_argument("--seed", type=int, default=3301, help="bench seed")
    p.add_argument("--split", choices=("dev", "test"), default="test")
    args = p.parse_args(argv)
    seg, renderer = make_segmenter("yolo"), Renderer()
    fallbacks = seg.needle_fallbacks
    in_view = missed = 0
    found: list[tuple[int, float]] = []
    for seed in episode_seeds(args.seed, args.n, split=args.split):
        frame = renderer.render(reset(scenario_for(seed)))
        if not frame.masks["needle"].any():
            continue
        in_view += 1
        seg.needle_fallbacks = ()
        alone = seg.segment(frame.image)
        seg.needle_fallbacks = fallbacks
        if alone.masks["needle"].any():
            continue
        missed += 1
        found.append((seed, round(mask_iou(seg.segment(frame.image).masks["needle"], frame.masks["needle"]), 3)))
    print(f"{args.split} first frames with the needle in view: {in_view} of {args.n}; the model finds no needle "
          f"in {missed}; the thresholds find it (IoU > 0.5) in {sum(iou > 0.5 for _, iou in found)}: {found}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
