"""The test split of episode seeds: its own stream, disjoint from the dev pool and training scenes."""

import json
from pathlib import Path

import pytest

from app.errors import UserError
from app.eval.bench import TEST_SEED_BASE, episode_seeds
from app.sim.dataset import scenario_seed


def test_dev_split_is_the_historic_stream():
    assert episode_seeds(0, 5) == episode_seeds(0, 5, "dev")
    # the README's pool (results/oracle/seed0) was drawn from this stream
    pool = Path(__file__).parents[2] / "results" / "oracle" / "seed0" / "episodes.jsonl"
    seeds = [json.loads(line)["seed"] for line in pool.read_text().splitlines() if line]
    assert sorted(set(seeds)) == sorted(set(episode_seeds(0, 30)))


def test_test_split_is_disjoint_and_deterministic():
    test = episode_seeds(0, 2000, "test")
    assert test == episode_seeds(0, 2000, "test")
    assert len(set(test)) == len(test)
    dev = {s for b in range(10) for s in episode_seeds(b, 2000)}
    assert not dev & set(test)
    assert min(test) >= TEST_SEED_BASE
    # training scenes are 32-bit hashes (app.sim.dataset.scenario_seed): below the test base
    assert all(scenario_seed(d, i) < TEST_SEED_BASE for d in (1, 2, 3) for i in range(0, 3000, 7))
    assert episode_seeds(1, 10, "test") != episode_seeds(0, 10, "test")


def test_unknown_split_is_refused():
    with pytest.raises(UserError, match="--split"):
        episode_seeds(0, 3, "train")
