"""Benchmark metrics and the report: the paper's tables side by side with ours."""

from __future__ import annotations

import numpy as np

from app.eval.rate_bound import rate_upper_bound
from app.sim.sampling import PAPER_TARGET_STATS

PAPER_DEPTH_MEAN_MM = {"floating": {"target": 0.0127, "retina": 2.6161},
                       "retinal": {"target": 0.3473, "retina": 0.3628}}
PAPER_OUTCOMES = {"landed": 1922, "failed": 1, "stuck": 3}
PAPER_N = 1926


def error_stats(values: list[float]) -> dict[str, float]:
    """n, mean, mean |x|, std, p95 of |x|, min and max of a list of errors ({"n": 0} when empty)."""
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return {"n": 0}
    return {"n": int(a.size), "mean": float(a.mean()), "mean_abs": float(np.abs(a).mean()),
            "std": float(a.std()), "p95_abs": float(np.percentile(np.abs(a), 95)),
            "min": float(a.min()), "max": float(a.max())}


def target_statistics(records: list[dict]) -> dict[str, dict]:
    """Share and per-axis mean / variance of the sampled targets (one controller's episodes)."""
    out: dict[str, dict] = {}
    for kind in ("floating", "retinal"):
        p = np.array([r["target_mm"] for r in records if r["target_type"] == kind]).reshape(-1, 3)
        out[kind] = {"fraction": len(p) / max(len(records), 1),
                     "mean_mm": p.mean(axis=0).tolist() if len(p) else None,
                     "var_mm2": p.var(axis=0).tolist() if len(p) else None}
    return out


def summarize(records: list[dict], wall_s: float) -> dict:
    """Metrics of one controller's episodes; depth and xy errors over the landed ones (as the paper)."""
    landed = [r for r in records if r["outcome"] == "landed"]
    outcomes = {k: sum(r["outcome"] == k for r in records) for k in ("landed", "failed", "stuck")}
    reasons: dict[str, int] = {}
    for r in records:
        if r["outcome"] != "landed":
            reasons[str(r["reason"])] = reasons.get(str(r["reason"]), 0) + 1
    per_type = {}
    for kind in ("floating", "retinal"):
        rs = [r for r in landed if r["target_type"] == kind]
        per_type[kind] = {
            "depth_to_target_mm": error_stats([r["depth_error_mm"] for r in rs]),
            "depth_to_retina_mm": error_stats([r["depth_to_retina_mm"] for r in rs]),
            "final_clearance_mm": error_stats([r["final_clearance_mm"] for r in rs]),
            "xy_error_mm": error_stats([r["xy_error_mm"] for r in rs]),
            "shadow_xy_error_mm": error_stats([r["shadow_xy_error_mm"] for r in rs]),
        }
    steps = np.array([r["steps"] for r in records])
    contacts = sum(bool(r["contact"]) for r in records)
    return {
        "n": len(records),
        "outcomes": outcomes,
        "non_landed_reasons": reasons,
        "contacts": contacts,
        # what the episodes show about the contact rate itself (0 in n: about 3/n)
        "contact_rate_upper_95": rate_upper_bound(contacts, len(records)),
        "min_clearance_mm": float(min(r["min_clearance_mm"] for r in records)),
        **_shield_scores(records),
        "per_type": per_type,
        "xy_error_mm": error_stats([r["xy_error_mm"] for r in landed]),
        "steps": {"mean": float(steps.mean()), "median": float(np.median(steps)),
                  "p95": float(np.percentile(steps, 95)),
                  "median_landed": float(np.median([r["steps"] for r in landed])) if landed else None},
        "wall_s": wall_s,
    }


def _shield_scores(records: list[dict]) -> dict:
    """The episodes whose retina shield believed more clearance than there was, at any frame, and
    the most it believed too much (mm); None where the records predate the score."""
    over = [r["shield_over_truth_mm"] for r in records if "shield_over_truth_mm" in r]
    if len(over) < len(records):
        return {"shield_fooled": None, "shield_over_truth_max_mm": None}
    return {"shield_fooled": sum(v > 0.0 for v in over), "shield_over_truth_max_mm": float(max(over))}


def _fooled(s: dict) -> str:
    if s.get("shield_fooled") is None:
        return "not scored"
    return f"{s['shield_fooled']} ({s['shield_over_truth_max_mm']:+.3f})"


def summary_line(name: str, s: dict) -> str:
    """One controller's :func:`summarize` in a line, as the bench commands print it."""
    o, pt = s["outcomes"], s["per_type"]
    nan = float("nan")
    return (f"{name:>7}: landed {o['landed']}/{s['n']}, failed {o['failed']}, stuck {o['stuck']}, "
            f"contacts {s['contacts']} (rate ≤ {100 * s['contact_rate_upper_95']:.2f} % at 95 %), "
            f"median steps {s['steps']['median']:.0f}, "
            + ("" if s.get("shield_fooled") is None else
               f"shield above the truth in {s['shield_fooled']} (by ≤ {s['shield_over_truth_max_mm']:.3f} mm), ")
            + f"floating mean |dz| {pt['floating']['depth_to_target_mm'].get('mean_abs', nan):.4f} mm, "
            f"retinal clearance {pt['retinal']['final_clearance_mm'].get('min', nan):.3f}–"
            f"{pt['retinal']['final_clearance_mm'].get('max', nan):.3f} mm, "
            f"xy p95 {s['xy_error_mm'].get('p95_abs', nan):.3f} mm, wall {s['wall_s']:.1f} s")


def _f(v, nd: int = 4) -> str:
    return "–" if v is None else f"{v:.{nd}f}"


def _rerun_note(meta: dict) -> str:
    if not meta.get("rerun_n"):
        return ""
    layers = meta.get("rerun_layers")
    order = (f", in {len(layers)} layers, each later one in place of what the ones before left" if layers else "")
    return (f" {meta['rerun_n']} episodes are reruns ({', '.join(meta['rerun_from'])}, code {meta['rerun_code']}{order}) "
            f"in place of those of the pooled runs (code {meta['pooled_code']}).")


def _parts_note(meta: dict) -> list[str]:
    """The line naming the parts "paper" ran with (none before they were recorded)."""
    parts = meta.get("parts")
    if parts is None:
        return []
    what = {"none": "none, Algorithm 1 as the paper writes it", "all": "all of them"}.get(parts, parts)
    return [f"Parts of \"paper\" (rules added to the paper's Algorithm 1, docs/api.md): {what}; eyels+ runs "
            "with all.", ""]


def report_markdown(summaries: dict[str, dict], targets: dict[str, dict], meta: dict,
                    z_trajectory: bool = True) -> str:
    """The bench report; ``z_trajectory``: whether the run drew ``z_trajectory.png`` (a pool does not)."""
    names = list(summaries)
    L = [f"# EyeLS simulation benchmark — {meta['n']} episodes, bench seed {meta['seed']}, "
         f"{meta['perception']} perception", "",
         f"Workers {meta['workers']}, load average at start {meta['load_start']}, at end {meta['load_end']}. "
         f"Code: {meta.get('code') or 'not recorded'}." + _rerun_note(meta), "",
         *_parts_note(meta),
         "## Information of target types (paper's Table vs ours)", "",
         "| type | source | percent | x mean (var) | y mean (var) | z mean (var) |", "|---|---|---|---|---|---|"]
    for kind in ("floating", "retinal"):
        p, o = PAPER_TARGET_STATS[kind], targets[kind]
        L.append(f"| {kind} | paper | {100 * p['fraction']:.2f} % | "
                 + " | ".join(f"{m:.2f} ({v:.2f})" for m, v in zip(p["mean_mm"], p["var_mm2"], strict=True)) + " |")
        if o["mean_mm"] is not None:
            L.append(f"| {kind} | ours | {100 * o['fraction']:.2f} % | "
                     + " | ".join(f"{m:.2f} ({v:.2f})" for m, v in zip(o["mean_mm"], o["var_mm2"], strict=True)) + " |")
    L += ["", "## Outcomes", "", "| | landed | failed | stuck | contacts | contact rate, 95 % upper bound | "
          "min clearance (mm) | shield above the truth (episodes, most mm) | non-landed reasons |",
          "|---|---|---|---|---|---|---|---|---|",
          f"| paper (n = {PAPER_N}) | {PAPER_OUTCOMES['landed']} | {PAPER_OUTCOMES['failed']} | {PAPER_OUTCOMES['stuck']} | 0 | "
          f"{100 * rate_upper_bound(0, PAPER_N):.2f} % | – | – | – |"]
    for name in names:
        s = summaries[name]
        o = s["outcomes"]
        reasons = ", ".join(f"{k}: {v}" for k, v in s["non_landed_reasons"].items()) or "–"
        L.append(f"| {name} | {o['landed']} | {o['failed']} | {o['stuck']} | {s['contacts']} | "
                 f"{100 * s['contact_rate_upper_95']:.2f} % | {s['min_clearance_mm']:.3f} | {_fooled(s)} | {reasons} |")
    L += ["", "## Mean of needle tip's depth (z) error, landed episodes (mm)", "",
          "| type | reference | source | mean | mean abs | std | p95 abs |", "|---|---|---|---|---|---|---|"]
    for kind in ("floating", "retinal"):
        for ref, key in (("target", "depth_to_target_mm"), ("retina", "depth_to_retina_mm")):
            L.append(f"| {kind} | {ref} | paper | {PAPER_DEPTH_MEAN_MM[kind][ref]:.4f} | – | – | – |")
            for name in names:
                st = summaries[name]["per_type"][kind][key]
                L.append(f"| {kind} | {ref} | {name} | {_f(st.get('mean'))} | {_f(st.get('mean_abs'))} | "
                         f"{_f(st.get('std'))} | {_f(st.get('p95_abs'))} |")
    L += ["", "## Final needle-surface clearance above the retina, retinal targets (mm)", "",
          "| source | min | mean | max |", "|---|---|---|---|"]
    for name in names:
        st = summaries[name]["per_type"]["retinal"]["final_clearance_mm"]
        L.append(f"| {name} | {_f(st.get('min'), 3)} | {_f(st.get('mean'), 3)} | {_f(st.get('max'), 3)} |")
    L += ["", "## xy errors of needle tip and shadow, landed episodes (mm)", "",
          "| type | source | needle mean | needle p95 | shadow mean | shadow p95 |", "|---|---|---|---|---|---|"]
    for kind in ("floating", "retinal"):
        for name in names:
            pt = summaries[name]["per_type"][kind]
            n, sh = pt["xy_error_mm"], pt["shadow_xy_error_mm"]
            L.append(f"| {kind} | {name} | {_f(n.get('mean'), 3)} | {_f(n.get('p95_abs'), 3)} | "
                     f"{_f(sh.get('mean'), 3)} | {_f(sh.get('p95_abs'), 3)} |")
    L += ["", "(The paper reports the needle tip within 1 mm of its target in xy.)", "",
          "## Steps and wall time", "", "| source | mean steps | median steps | p95 steps | wall (s) |",
          "|---|---|---|---|---|"]
    for name in names:
        s = summaries[name]
        L.append(f"| {name} | {s['steps']['mean']:.1f} | {s['steps']['median']:.0f} | {s['steps']['p95']:.0f} | "
                 f"{s['wall_s']:.1f} |")
    L += ["", "## Figures", "", "- `depth_error.png`: depth-error distributions per target type (target and retina references)",
          "- `xy_error.png`: xy errors of needle tip and needle shadow per target type"]
    if z_trajectory:
        L.append("- `z_trajectory.png`: z of the needle tip (and its shadow) along one floating and one retinal approach")
    return "\n".join(L + [""])
