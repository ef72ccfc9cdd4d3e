"""Arguments and helpers several subcommands share."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.config import ScenarioConfig, load_scenario
from app.errors import UserError
from app.sim.sampling import sample_scenario


def add_scenario_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seed", type=int, default=0, help="scenario seed (default 0)")
    p.add_argument("--scenario", metavar="FILE", help="scenario JSON/YAML instead of a sampled one")


def scenario_from_args(args: argparse.Namespace) -> ScenarioConfig:
    """The scenario file if given, else the one sampled from ``--seed``."""
    if getattr(args, "scenario", None):
        return load_scenario(args.scenario)
    return sample_scenario(args.seed)


def make_out_dir(path: str | Path, what: str = "") -> Path:
    """``--out`` made (with its parents), or a refusal naming it; ``what``: a word for the message."""
    out = Path(path)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise UserError(f"--out: cannot create {what}{' ' if what else ''}{out} ({e.strerror})") from None
    return out
