"""The paper's benchmark figures as PNGs (matplotlib, Agg backend, bundled fonts only)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

KINDS = ("floating", "retinal")


def _legend(ax, nothing: str) -> None:
    """The panel's legend, or ``nothing`` written across it where no series was drawn (a batch
    with no landed episode of a type): an empty panel says so, and matplotlib has nothing to warn of."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, nothing, ha="center", va="center", transform=ax.transAxes)


def depth_error_figure(records: list[dict], path: Path) -> None:
    """Histograms of tip z − target z and tip height above the retina, per type and controller."""
    controllers = sorted({r["controller"] for r in records})
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for ax, kind in zip(axes, KINDS, strict=True):
        for c in controllers:
            rs = [r for r in records if r["controller"] == c and r["target_type"] == kind and r["outcome"] == "landed"]
            for key, label, style in (("depth_error_mm", "to target", "-"), ("depth_to_retina_mm", "to retina", "--")):
                v = np.array([r[key] for r in rs])
                if v.size:
                    ax.hist(v, bins=40, histtype="step", linestyle=style, label=f"{c}: {label}")
        ax.axvline(0.0, color="k", linewidth=0.8)
        ax.set(title=f"depth error, {kind} targets", xlabel="z error (mm)", ylabel="episodes")
        _legend(ax, "no landed episodes")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def xy_error_figure(records: list[dict], path: Path) -> None:
    """Needle-tip and needle-shadow xy errors (scatter of the error vectors), per type."""
    controllers = sorted({r["controller"] for r in records})
    fig, axes = plt.subplots(1, 4, figsize=(16, 4), constrained_layout=True)
    panels = [(k, what) for k in KINDS for what in ("needle", "shadow")]
    for ax, (kind, what) in zip(axes, panels, strict=True):
        for c in controllers:
            rs = [r for r in records if r["controller"] == c and r["target_type"] == kind and r["outcome"] == "landed"]
            if not rs:  # nothing to draw: no legend entry for it either
                continue
            if what == "needle":
                d = np.array([np.subtract(r["final_tip_mm"][:2], r["target_mm"][:2]) for r in rs])
                ax.scatter(d[:, 0], d[:, 1], s=3, alpha=0.5, label=c)
            else:
                e = np.array([r["shadow_xy_error_mm"] for r in rs])
                ax.hist(e, bins=40, histtype="step", label=c)
        if what == "needle":
            ax.set(title=f"needle error ({kind})", xlabel="x (mm)", ylabel="y (mm)", aspect="equal")
        else:
            ax.set(title=f"shadow error ({kind})", xlabel="|shadow tip − target shadow| xy (mm)", ylabel="episodes")
        _legend(ax, "no landed episodes")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def z_trajectory_figure(traces: dict[str, dict], path: Path) -> None:
    """z of the tip and its shadow per step for one floating and one retinal approach per controller.

    ``traces[controller][kind] = {"z": [(tip_z, shadow_z), ...], "target_z": float, "seed": int}``.
    """
    fig, axes = plt.subplots(2, 1, figsize=(9, 7), constrained_layout=True)
    for ax, kind in zip(axes, KINDS, strict=True):
        for c, per_kind in traces.items():
            t = per_kind.get(kind)
            if not t:
                continue
            z = np.array(t["z"])
            line, = ax.plot(z[:, 0], label=f"{c}: needle tip (seed {t['seed']})")
            ax.plot(z[:, 1], linestyle=":", color=line.get_color(), label=f"{c}: needle shadow")
            ax.axhline(t["target_z"], color=line.get_color(), linewidth=0.6, linestyle="--")
        ax.set(title=f"z trajectory ({kind} target; dashed: target z)", xlabel="step", ylabel="z (mm)")
        _legend(ax, "no approach traced")
    fig.savefig(path, dpi=110)
    plt.close(fig)
