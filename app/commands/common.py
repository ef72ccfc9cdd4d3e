"""Arguments and helpers several subcommands share."""

from __future__ import annotations

import argparse

from app.config import ScenarioConfig, load_scenario
from app.sim.sampling import sample_scenario


def add_scenario_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seed", type=int, default=0, help="scenario seed (default 0)")
    p.add_argument("--scenario", metavar="FILE", help="scenario JSON/YAML instead of a sampled one")


def scenario_from_args(args: argparse.Namespace) -> ScenarioConfig:
    """The scenario file if given, else the one sampled from ``--seed``."""
    if getattr(args, "scenario", None):
        return load_scenario(args.scenario)
    return sample_scenario(args.seed)
