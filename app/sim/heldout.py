"""Held-out renders for evaluation, drawn the way ``eyels dataset`` draws training images, with
scenario seeds that never occur in a training manifest."""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from itertools import count, islice
from pathlib import Path

import numpy as np

from app.config import LightConfig, ScenarioConfig
from app.errors import UserError
from app.sim.approach import PHASES, sample_approach_state
from app.sim.dataset import scenario_seed
from app.sim.render import MicroscopeFrame, cached_renderer
from app.sim.sampling import sample_scenario
from app.sim.state import SimState, reset


@dataclass(frozen=True)
class HeldOut:
    seed: int
    phase: str
    state: SimState
    frame: MicroscopeFrame


def manifest_seeds(paths: list[Path]) -> set[int]:
    """Scenario seeds used by the given datasets (their ``manifest.jsonl``)."""
    seeds: set[int] = set()
    for p in paths:
        m = Path(p) / "manifest.jsonl"
        if m.is_file():
            seeds.update(int(json.loads(line)["scenario_seed"]) for line in m.read_text().splitlines() if line)
    return seeds


def default_training_sets() -> list[Path]:
    root = Path(__file__).resolve().parents[2] / "datasets"
    return sorted(p for p in root.glob("*") if (p / "manifest.jsonl").is_file()) if root.is_dir() else []


@dataclass(frozen=True)
class HeldOutTask:
    """One held-out render, as a worker makes it (:func:`render_heldout`)."""

    seed: int  # the scenario seed
    fundus_path: str | None
    randomize: bool
    phase: str | None


def heldout_tasks(n: int, seed: int, fundus_path: str | None = None,
                  exclude_seeds: set[int] | None = None, randomize: bool = True,
                  phase: str | None = None) -> list[HeldOutTask]:
    """The ``n`` renders of a held-out set, skipping any scenario seed in ``exclude_seeds``; every
    needle placed for ``phase`` (one of :data:`~app.sim.approach.PHASES`) when given."""
    if n < 1:
        raise UserError(f"--n: {n} (allowed: at least 1)")
    if phase is not None and phase not in PHASES:
        raise UserError(f"--phase: {phase!r} (allowed: {', '.join(PHASES)})")
    if fundus_path is not None and not Path(fundus_path).is_file():
        raise UserError(f"--fundus: {fundus_path} is not a file (give a PNG/JPEG fundus photograph)")
    exclude = exclude_seeds or set()
    seeds = (scenario_seed(seed, i) for i in count())
    return [HeldOutTask(s, fundus_path, randomize, phase) for s in islice((s for s in seeds if s not in exclude), n)]


def render_heldout(task: HeldOutTask) -> HeldOut:
    """One randomised render at full resolution (the renderer is this process's, made once)."""
    rng = np.random.default_rng([task.seed, 1])
    base = ScenarioConfig(light=LightConfig(cone_half_angle_deg=float(rng.uniform(30.0, 50.0))))
    state, drawn = sample_approach_state(reset(sample_scenario(task.seed, base)), rng, task.phase)
    frame = cached_renderer(task.randomize).render(state, rng, fundus_path=task.fundus_path)
    return HeldOut(task.seed, drawn, state, frame)


def heldout_frames(n: int, seed: int, fundus_path: str | None = None,
                   exclude_seeds: set[int] | None = None, randomize: bool = True,
                   phase: str | None = None) -> Iterator[HeldOut]:
    """The renders of :func:`heldout_tasks`, made here one by one as they are asked for (the batch
    commands map :func:`render_heldout` on their cluster instead)."""
    return map(render_heldout, heldout_tasks(n, seed, fundus_path, exclude_seeds, randomize, phase))
