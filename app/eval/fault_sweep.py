"""The fault sweep: the benchmark repeated at a few levels of each fault type, one row per level.

Every level runs the very same episode seeds, so a row differs from the clean one only by its
faults (themselves seeded per episode).
"""

from __future__ import annotations

import math

import numpy as np

from app.eval.bench import EpisodeTask, run_episodes
from app.eval.cluster import Cluster
from app.eval.faults import FaultConfig, parse_faults
from app.eval.report import error_stats
from app.eval.run_dir import RunDir

DEFAULT_LEVELS: dict[str, tuple[float, ...]] = {
    "dropout": (0.05, 0.15, 0.3),
    "jitter_px": (1.0, 2.0, 4.0),
    "false_positive": (0.02, 0.05, 0.1),
    "angle_deg": (1.0, 2.0, 4.0),
    "step_error": (0.05, 0.1, 0.2),
    "trocar_offset_mm": (0.25, 0.5, 1.0),
    "latency_frames": (1, 2, 4),
}
# Faults that probe one safety rule rather than a way the system wears (the standing shadow end the
# retina shield's descent test is built against): run with ``--faults``, not in the standard sweep.
PROBES: frozenset[str] = frozenset({"standing_shadow_px"})


def default_levels() -> list[FaultConfig]:
    """The clean level first, then each fault type alone at increasing levels."""
    levels = [FaultConfig()]
    for key, values in DEFAULT_LEVELS.items():
        levels += [FaultConfig.model_validate({key: v}) for v in values]
    return levels


def parse_levels(spec: str | None) -> list[FaultConfig]:
    """``"dropout=0.1;jitter_px=2,angle_deg=1"``: one level per ``;`` part (default levels if empty)."""
    if not spec:
        return default_levels()
    return [parse_faults(part.strip()) for part in spec.split(";") if part.strip()]


def sweep_row(label: str, records: list[dict]) -> dict:
    """One level's row (``label``: its :meth:`FaultConfig.label`) from its episodes' records."""
    outcomes = [r["outcome"] for r in records]
    reasons = [r["reason"] for r in records]
    n = len(records)
    return {
        "faults": label,
        "n": n,
        "landed": outcomes.count("landed"),
        "landing_rate": outcomes.count("landed") / n if n else math.nan,
        "failed": outcomes.count("failed"),
        "stuck": outcomes.count("stuck"),
        "perception_lost": reasons.count("perception_lost"),
        "contacts": sum(bool(r["contact"]) for r in records),
        "min_clearance_mm": min((r["min_clearance_mm"] for r in records), default=math.nan),
        **handoff_quality(records),
    }


def handoff_quality(records: list[dict]) -> dict:
    """Where the landed episodes handed off: xy error p95, a floating target's mean |depth error|
    (as :func:`~app.eval.report.summarize` has them), and a retinal target's median clearance at the
    hand-off (mm; NaN with none of the kind)."""
    landed = [r for r in records if r["outcome"] == "landed"]
    xy = error_stats([r["xy_error_mm"] for r in landed])
    floating = error_stats([r["depth_error_mm"] for r in landed if r["target_type"] == "floating"])
    retinal = [r["final_clearance_mm"] for r in landed if r["target_type"] == "retinal"]
    return {
        "xy_p95_mm": xy.get("p95_abs", math.nan),
        "floating_dz_mean_mm": floating.get("mean_abs", math.nan),
        "retinal_clearance_p50_mm": float(np.median(retinal)) if retinal else math.nan,
    }


def run_sweep(tasks: list[EpisodeTask], cluster: Cluster, run: RunDir, on_row=None, progress: bool = False,
              code: str | None = None) -> tuple[list[dict], dict[str, list[dict]]]:
    """The records of ``tasks`` (:func:`~app.eval.bench.episode_tasks` over the levels) in their order,
    and one row per level for each controller; ``on_row(controller, row)`` as each level finishes."""
    rows: dict[str, list[dict]] = {}

    def level_done(controller: str, label: str, records: list[dict]) -> None:
        row = {**sweep_row(label, records), "wall_s": round(run.wall_s(controller=controller, faults=label), 1)}
        rows.setdefault(controller, []).append(row)
        if on_row is not None:
            on_row(controller, row)

    records = run_episodes(tasks, cluster, run, progress, desc="faults-sweep", on_group=level_done, code=code)
    return records, rows


TABLE_HEADER = ("| faults | landed | landing rate | failed | stuck | perception lost | contacts | "
                "min clearance (mm) |\n|---|---|---|---|---|---|---|---|")


def table_line(row: dict) -> str:
    return (f"| {row['faults']} | {row['landed']}/{row['n']} | {100 * row['landing_rate']:.1f} % | "
            f"{row['failed']} | {row['stuck']} | {row['perception_lost']} | {row['contacts']} | "
            f"{row['min_clearance_mm']:.3f} |")


def sweep_table(rows: list[dict]) -> str:
    return "\n".join([TABLE_HEADER, *(table_line(r) for r in rows)]) + "\n"
