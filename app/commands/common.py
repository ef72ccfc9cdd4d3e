"""Arguments and helpers several subcommands share."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from app.config import ScenarioConfig, load_scenario
from app.errors import UserError
from app.eval.run_dir import EPISODES_FILE, RunDir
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


def add_parts_arg(p: argparse.ArgumentParser) -> None:
    """``--parts``: the rules added to the paper's Algorithm 1 that "paper" runs with (app.control.parts)."""
    from app.control.parts import IMAGE_OFF, PARTS, ordered

    p.add_argument("--parts", default="default", metavar="all|none|default|P,P,...",
                   help="the rules added to the paper's Algorithm 1 that 'paper' runs with (eyels+ always has "
                        "all): default = none with oracle perception, "
                        + ("all but " + ", ".join(ordered(IMAGE_OFF)) if IMAGE_OFF else "all")
                        + " with image perception; parts: " + ", ".join(PARTS) + " (docs/api.md)")


def chosen_parts(args: argparse.Namespace, perception: str) -> frozenset[str]:
    """``--parts`` resolved for ``perception`` (UserError naming the allowed names)."""
    from app.control.parts import resolve_parts

    return resolve_parts(args.parts, perception)


def add_run_dir_args(p: argparse.ArgumentParser, required: bool = True) -> None:
    """``--out DIR`` (a new run) or ``--resume DIR`` (finish a run that stopped), one of them."""
    g = p.add_mutually_exclusive_group(required=required)
    g.add_argument("--out", metavar="DIR", help="output folder (refused if it holds a run's files already)")
    g.add_argument("--resume", metavar="DIR", help="finish the run in DIR that stopped (Ctrl-C, a crash): its "
                   "episodes are kept, the rest are run; give the same settings as the run there")


def open_run(args: argparse.Namespace, settings: dict, outputs: tuple[str, ...], flags: dict[str, str]) -> RunDir:
    """The run's folder from ``--out`` / ``--resume`` (in memory when neither is given)."""
    if getattr(args, "resume", None):
        return RunDir.resume(args.resume, settings, outputs, flags)
    if getattr(args, "out", None):
        return RunDir.create(make_out_dir(args.out), settings, outputs)
    return RunDir.memory(settings)


def stopped(run: RunDir, total: int) -> int:
    """Ctrl-C: say what is kept and how to finish; exit status 130 (as a shell's for SIGINT)."""
    kept = f"{len(run.records)} of {total} episodes are kept"
    where = f" in {run.path / EPISODES_FILE}; to finish, run the same command with --resume {run.path} in place " \
        "of --out" if run.path is not None else " only in memory (give --out to keep them)"
    print(f"\nstopped: {kept}{where}", file=sys.stderr, flush=True)
    return 130
