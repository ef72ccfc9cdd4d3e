"""``eyels render``: the microscope image of a scenario, optionally with its ground truth drawn."""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np

from app.commands.common import add_scenario_args, scenario_from_args
from app.errors import UserError
from app.sim import reset
from app.sim.approach import PHASES, sample_approach_state
from app.sim.render import Renderer
from app.sim.render.overlay import overlay


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("render", help="write the 1024² microscope image of a scenario")
    add_scenario_args(p)
    p.add_argument("--fundus", metavar="PATH", help="fundus photograph to map on the retina")
    p.add_argument("--out", required=True, metavar="FILE", help="output image (.png or .jpg)")
    p.add_argument("--overlay", action="store_true", help="also write FILE_overlay (same format) with masks and key points")
    p.add_argument("--phase", choices=PHASES, help="move the needle to a pose of this approach phase (seeded by --seed)")
    return p


def _write(path: Path, rgb) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise UserError(f"--out: cannot write {path} (allowed: a writable .png or .jpg path)")


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    if out.suffix.lower() not in (".png", ".jpg", ".jpeg"):
        raise UserError(f"--out: {out} must end in .png or .jpg")
    state = reset(scenario_from_args(args))
    if args.phase:
        state, _ = sample_approach_state(state, np.random.default_rng(args.seed), args.phase)
    frame = Renderer(fundus_path=args.fundus).render(state)
    _write(out, frame.image)
    print(f"wrote {out}")
    if args.overlay:
        ov = out.with_name(f"{out.stem}_overlay{out.suffix}")
        _write(ov, overlay(frame))
        print(f"wrote {ov}")
    return 0
