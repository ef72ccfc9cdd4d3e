"""Bench runs pooled into one study, and a study held against a baseline on the same seeds.

On this machine a YOLO closed loop runs ~1 episode a minute per core, so a study of several hundred
episodes is run as batches (``eyels bench --seed 3``, ``--seed 4``, …) and pooled afterwards. Pooling
only runs that were run alike (perception, controller, step limit, light, faults) keeps the pool one
experiment; a seed met twice would count one target twice, so it is refused.

The baseline is the oracle on the same seeds: perception on images is judged by how much of what
the oracle lands it lands, and by its errors as a multiple of the oracle's (issue 5's targets).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.errors import UserError

# What the pool reads of each episode record.
RECORD_KEYS = ("controller", "seed", "outcome", "target_type", "contact", "depth_error_mm", "xy_error_mm")
# What must agree for runs to pool (meta keys of summary.json).
ALIKE = ("perception", "max_steps", "auto_light", "faults")
# Issue 5's closed-loop targets against the oracle on the same seeds.
MIN_LANDED_SHARE = 0.99
MAX_ERROR_RATIO = 1.5


@dataclass(frozen=True)
class Run:
    path: Path
    meta: dict
    records: list[dict]
    wall_s: dict[str, float]  # per controller


def load_run(path: str | Path) -> Run:
    """One ``eyels bench`` output folder: its ``summary.json`` meta and ``episodes.jsonl`` records."""
    p = Path(path)
    try:
        summary = json.loads((p / "summary.json").read_text())
        meta = summary["meta"]
        wall = {c: float(v["wall_s"]) for c, v in summary["controllers"].items()}
        lines = (p / "episodes.jsonl").read_text().splitlines()
        records = [json.loads(line) for line in lines if line.strip()]
    except FileNotFoundError as e:
        raise UserError(f"{p}: no {Path(e.filename).name} (give a folder written by `eyels bench`)") from None
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise UserError(f"{p}: not a bench output ({type(e).__name__}: {e})") from None
    if not records:
        raise UserError(f"{p}: episodes.jsonl holds no episodes")
    for i, rec in enumerate(records, 1):
        missing = [k for k in RECORD_KEYS if not isinstance(rec, dict) or k not in rec]
        if missing:
            raise UserError(f"{p}/episodes.jsonl, episode {i}: no {', '.join(missing)} (not a bench episode)")
    return Run(p, meta, records, wall)


def _check_alike(first: Run, others: list[Run]) -> None:
    for r in others:
        for key in ALIKE:
            if r.meta.get(key) != first.meta.get(key):
                raise UserError(f"{r.path}: {key} is {r.meta.get(key)!r}, {first.path} has {first.meta.get(key)!r} "
                                "(only runs made alike pool)")


def _codes(runs: Sequence[Run]) -> str:
    return ", ".join(sorted({str(r.meta.get("code") or "not recorded") for r in runs}))


def pool(runs: list[Run], reruns: Sequence[Sequence[Run]] = ()) -> tuple[dict, list[dict], dict[str, float]]:
    """The pooled meta, records and wall time per controller of runs made alike; refuses mixed
    settings and repeated seeds. ``reruns``: layers of ``eyels bench --episodes`` runs, made alike;
    each episode of a layer replaces the one of its controller and seed that the pooled runs and the
    layers before left (a later fix, rerun where it acts), which must be there."""
    if not runs:
        raise UserError("give at least one bench folder")
    first = runs[0]
    rerun_runs = [r for layer in reruns for r in layer]
    _check_alike(first, [*runs[1:], *rerun_runs])
    seen: dict[tuple[str, int], Path] = {}
    records: list[dict] = []
    for r in runs:
        for rec in r.records:
            key = (rec["controller"], int(rec["seed"]))
            if key in seen:
                raise UserError(f"{r.path}: episode seed {key[1]} ({key[0]}) is also in {seen[key]} "
                                "(a target counted twice)")
            seen[key] = r.path
            records.append(rec)
    for layer in reruns:
        records = _replaced(records, seen, layer)
    meta = {k: first.meta.get(k) for k in ALIKE}
    meta.update(n=len({s for _, s in seen}), seed=", ".join(str(r.meta.get("seed")) for r in runs),
                workers=", ".join(sorted({str(r.meta.get("workers")) for r in runs})), load_start="–", load_end="–",
                code=_codes([*runs, *rerun_runs]), pooled_from=[str(r.path) for r in runs])
    if rerun_runs:
        replaced = {(rec["controller"], int(rec["seed"])) for r in rerun_runs for rec in r.records}
        meta.update(rerun_from=[str(r.path) for r in rerun_runs], rerun_n=len(replaced),
                    pooled_code=_codes(runs), rerun_code=_codes(rerun_runs))
        if len(reruns) > 1:
            meta["rerun_layers"] = [[str(r.path) for r in layer] for layer in reruns]
    wall: dict[str, float] = {}
    for r in runs:
        for c, w in r.wall_s.items():
            wall[c] = wall.get(c, 0.0) + w
    return meta, records, wall


def _replaced(records: list[dict], pooled: dict[tuple[str, int], Path], reruns: Sequence[Run]) -> list[dict]:
    """``records`` with the episodes of ``reruns`` put in place of the pooled ones."""
    new: dict[tuple[str, int], dict] = {}
    for r in reruns:
        for rec in r.records:
            key = (rec["controller"], int(rec["seed"]))
            if key not in pooled:
                raise UserError(f"--rerun {r.path}: episode seed {key[1]} ({key[0]}) is in none of the pooled runs "
                                "(a rerun replaces an episode, it adds none)")
            if key in new:
                raise UserError(f"--rerun {r.path}: episode seed {key[1]} ({key[0]}) is rerun twice "
                                "(give a later rerun after another --rerun)")
            new[key] = rec
    return [new.get((rec["controller"], int(rec["seed"])), rec) for rec in records]


def _mean(records: list[dict], kind: str | None, key: str, absolute: bool = False) -> float | None:
    v = [r[key] for r in records if r["outcome"] == "landed" and (kind is None or r["target_type"] == kind)]
    return float(np.mean(np.abs(v) if absolute else v)) if v else None


# (name, target type, record key, absolute): the errors compared, means over each side's landed episodes
ERRORS = (("retinal depth to target", "retinal", "depth_error_mm", False),
          ("floating depth to target, abs", "floating", "depth_error_mm", True),
          ("xy to target", None, "xy_error_mm", False))


def against_baseline(records: list[dict], baseline: list[dict]) -> dict:
    """``records`` (one controller) against ``baseline`` on the seeds both ran: landed counts and
    share, and each error's mean as a multiple of the baseline's, with issue 5's targets."""
    base = {int(r["seed"]): r for r in baseline}
    ours = [r for r in records if int(r["seed"]) in base]
    if not ours:
        raise UserError("--baseline: no episode seed in common with the runs")
    theirs = [base[int(r["seed"])] for r in ours]
    landed = sum(r["outcome"] == "landed" for r in ours)
    base_landed = sum(r["outcome"] == "landed" for r in theirs)
    share = landed / base_landed if base_landed else None
    errors = {}
    for name, kind, key, absolute in ERRORS:
        a, b = _mean(ours, kind, key, absolute), _mean(theirs, kind, key, absolute)
        ratio = a / b if a is not None and b else None
        errors[name] = {"ours_mm": a, "baseline_mm": b, "ratio": ratio,
                        "met": ratio is not None and ratio <= MAX_ERROR_RATIO}
    contacts = sum(bool(r["contact"]) for r in ours)
    return {"n": len(ours), "landed": landed, "baseline_landed": base_landed, "landed_share": share,
            "landed_met": share is not None and share >= MIN_LANDED_SHARE, "contacts": contacts,
            "contacts_met": contacts == 0, "errors": errors}


def comparison_markdown(name: str, c: dict, baseline_label: str) -> list[str]:
    """Report lines for one controller's :func:`against_baseline`."""
    yes = lambda ok: "met" if ok else "**not met**"  # noqa: E731
    share = "–" if c["landed_share"] is None else f"{100 * c['landed_share']:.1f} %"
    L = [f"## {name} against {baseline_label} on the same {c['n']} seeds", "",
         "| measure | ours | baseline | ours / baseline | target | |", "|---|---|---|---|---|---|",
         f"| landed | {c['landed']} | {c['baseline_landed']} | {share} | ≥ {100 * MIN_LANDED_SHARE:.0f} % | "
         f"{yes(c['landed_met'])} |",
         f"| retina contacts | {c['contacts']} | – | – | 0 | {yes(c['contacts_met'])} |"]
    for err, e in c["errors"].items():
        f = lambda v: "–" if v is None else f"{v:.3f} mm"  # noqa: E731
        ratio = "–" if e["ratio"] is None else f"{e['ratio']:.2f}×"
        L.append(f"| {err} (mean, landed) | {f(e['ours_mm'])} | {f(e['baseline_mm'])} | {ratio} | "
                 f"≤ {MAX_ERROR_RATIO}× | {yes(e['met'])} |")
    return L + [""]
