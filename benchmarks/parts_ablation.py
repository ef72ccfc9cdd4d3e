"""Do the parts of "paper" earn their place? All parts, none, and all but one, on the same episodes.
With ``--stages``: do image perception's corrective stages (app.perception.stages)? Each one off.

    PYTHONPATH=. .venv/bin/python benchmarks/parts_ablation.py --perception yolo --split test \
        --seed 35 --n 30 --out results/parts/yolo-test
    PYTHONPATH=. .venv/bin/python benchmarks/parts_ablation.py --stages --perception yolo --split test \
        --seed 3301 --n 24 --baseline results/test200/yolo-hover-add9e4b --out results/stages/yolo-test

Runs ``eyels bench`` (resumable: a folder already there is resumed, a finished one is read) with
``--parts all`` and ``--parts none`` on the episodes, then with each part left out, only on the
episodes whose records differ between all and none: where switching every part off changes no
record, no part acted, and leaving one out is taken to change nothing either (not rerun). Prints
one row per configuration over all the episodes, and how many records differ from all parts'.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

from app.control.parts import PARTS
from app.eval.bench import episode_seeds
from app.eval.report import summarize
from app.perception.stages import STAGES, STAGES_ENV, stages_off


def records(out: Path) -> dict[int, str]:
    """A run's records: seed → its JSON line."""
    lines = (out / "episodes.jsonl").read_text().splitlines()
    return {json.loads(line)["seed"]: line for line in lines if line.strip()}


def bench(out: Path, spec: str, select: list[str], a: argparse.Namespace, stages_off: str = "") -> dict[int, str]:
    """The records of one ``eyels bench`` run with ``--parts spec`` and the perception stages
    ``stages_off`` switched off."""
    if not (out / "summary.json").exists():
        where = ["--resume", str(out)] if out.exists() else ["--out", str(out)]
        cmd = [sys.executable, "-m", "app.cli", "bench", *select, "--controller", "paper",
               "--perception", a.perception, "--auto-light", "--max-steps", str(a.max_steps),
               "--parts", spec, "--workers", str(a.workers), "--no-progress", *where]
        subprocess.run(cmd, check=True, env={**os.environ, STAGES_ENV: stages_off})
    return records(out)


def row(name: str, records: list[dict], differ: int) -> str:
    s = summarize(records, 0.0)
    o, pt = s["outcomes"], s["per_type"]

    def stat(d: dict, key: str) -> str:
        return "–" if key not in d else f"{d[key]:.3f}"

    return (f"| {name} | {o['landed']} / {o['failed']} / {o['stuck']} | {s['contacts']} | "
            f"{s['min_clearance_mm']:.3f} | {stat(pt['retinal']['depth_to_retina_mm'], 'mean')} | "
            f"{stat(pt['floating']['depth_to_target_mm'], 'mean_abs')} | {stat(s['xy_error_mm'], 'p95_abs')} | "
            f"{s['steps']['median']:.0f} | {differ} |")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--perception", default="yolo")
    p.add_argument("--split", default="test", choices=("dev", "test"))
    p.add_argument("--seed", type=int, default=35)
    p.add_argument("--n", type=int, default=30)
    p.add_argument("--max-steps", type=int, default=1500)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--stages", action="store_true", help="each perception stage off, not each controller part")
    p.add_argument("--baseline", type=Path, help="--stages: an earlier all-on run holding these episodes")
    p.add_argument("--only", help="--stages: these stages (comma-separated), in this order; default all")
    a = p.parse_args()
    select = ["--split", a.split, "--n", str(a.n), "--seed", str(a.seed)]
    if a.stages:
        stages(a, select)
        return
    every, none = bench(a.out / "all", "all", select, a), bench(a.out / "none", "none", select, a)
    acted = [s for s in every if every[s] != none.get(s)]
    print(f"{len(acted)} of {len(every)} episodes differ between all parts and none: {acted}")
    table = [("all parts", every), ("no part", none)]
    for part in PARTS:
        rest = ",".join(q for q in PARTS if q != part)
        rerun = bench(a.out / f"without-{part}", rest, ["--episodes", ",".join(map(str, acted))], a) if acted else {}
        table.append((f"without `{part}`", {**every, **rerun}))
    print_table("parts", every, table)


def stages(a: argparse.Namespace, select: list[str]) -> None:
    """Each perception stage off in turn, the default parts, on every episode of ``select``."""
    if a.baseline is None:
        every = bench(a.out / "all", "default", select, a)
    else:
        kept = records(a.baseline)
        every = {s: kept[s] for s in episode_seeds(a.seed, a.n, a.split)}  # KeyError: not that run's episodes
    table = [("every stage", every)]
    chosen = [s.strip() for s in a.only.split(",") if s.strip()] if a.only else list(STAGES)
    stages_off(chosen)  # a name not listed is refused before any run
    for stage in chosen:
        table.append((f"without `{stage}`", bench(a.out / f"without-{stage}", "default", select, a, stage)))
        print_table("stages", every, table)  # as each run ends: a long ablation shows what it has


def print_table(what: str, every: dict[int, str], table: list[tuple[str, dict[int, str]]]) -> None:
    print(f"| {what} | landed / failed / stuck | contacts | nearest mm | retinal depth mean mm | "
          "floating mean abs dz mm | xy p95 mm | median steps | records ≠ all |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, recs in table:
        differ = sum(recs[s] != every[s] for s in every)
        print(row(name, [json.loads(recs[s]) for s in every], differ), flush=True)


if __name__ == "__main__":
    main()
