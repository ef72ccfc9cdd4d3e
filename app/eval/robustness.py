"""The bench's fault-robustness table: every controller at the standard fault levels beside its
clean run, from the run's own records (the same seeds at every level)."""

from __future__ import annotations

from app.eval.fault_sweep import default_levels, sweep_row
from app.eval.faults import FaultConfig

# The combined level the shield's targets name, after the single-fault levels.
COMBINED = FaultConfig(jitter_px=2.0, step_error=0.1, dropout=0.1)


def robustness_levels() -> list[FaultConfig]:
    """The fault levels ``eyels bench --robustness`` runs beside the clean one: each fault type at
    the faults-sweep's default levels, then jitter, step error and dropout together."""
    return [*default_levels()[1:], COMBINED]


def robustness_rows(records: list[dict], controllers: list[str], labels: list[str]) -> dict[str, list[dict]]:
    """Per controller, one :func:`~app.eval.fault_sweep.sweep_row` per fault level, in ``labels``' order."""
    return {c: [sweep_row(label, [r for r in records if r["controller"] == c and r["faults"] == label])
                for label in labels] for c in controllers}


def robustness_markdown(rows: dict[str, list[dict]]) -> str:
    """The table: a row per level, per controller landed (rate), contacts and the nearest approach."""
    names = list(rows)
    head = "| faults | " + " | ".join(f"{c}: landed | {c}: contacts | {c}: nearest (mm)" for c in names) + " |"
    rule = "|---|" + "---|---|---|" * len(names)
    lines = ["## Fault robustness", "",
             "The same episode seeds at each level (faults seeded per episode); oracle perception.", "",
             head, rule]
    for i, first in enumerate(rows[names[0]]):
        cells = []
        for c in names:
            r = rows[c][i]
            cells += [f"{r['landed']}/{r['n']} ({100 * r['landing_rate']:.1f} %)", str(r["contacts"]),
                      f"{r['min_clearance_mm']:.3f}"]
        lines.append(f"| {first['faults']} | " + " | ".join(cells) + " |")
    lines += ["", "Where the landed episodes handed off (mm): xy error p95, a floating target's mean |depth "
              "error|, a retinal target's median clearance at the hand-off.", "",
              "| faults | " + " | ".join(f"{c}: xy p95 | {c}: floating abs dz | {c}: retinal clearance" for c in names)
              + " |", rule]
    for i, first in enumerate(rows[names[0]]):
        cells = [f"{rows[c][i][k]:.3f}" for c in names
                 for k in ("xy_p95_mm", "floating_dz_mean_mm", "retinal_clearance_p50_mm")]
        lines.append(f"| {first['faults']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
