"""What the controller is doing and why: phase, situation, decision numbers, and live uPlot plots."""

from __future__ import annotations

import numpy as np
import viser
import viser.uplot as uplot

from app.control.base import LIGHT_NEEDED, STUCK
from app.eval.manual import HANDED_OFF_BY_HAND
from app.eval.session import Session, StepRecord

SITUATIONS = {  # the paper's Fig. case_analysis, as app.control.paper uses the letters
    "a": "(a) no needle shadow yet: bring it out",
    "b": "(b) insertion path below the target (d(lp→ts) > d(lp→esp)): rotate up",
    "c": "(c) insertion path above the target (d(lp→ts) < d(lp→esp)): rotate down",
    "d": "(d) shadow-aligned: insert or retract",
    "e": "(e) floating target reached: both overlaps hold",
    "f": "(f) retinal target reached: both overlaps hold",
    "safety": "safety: tip too close to its shadow, backing off",
}
DISTANCES = (  # decision number → plot label
    ("d_n_t_px", "d(n→t) px"),
    ("d_ns_ts_px", "d(ns→ts) px"),
    ("d_lp_esp_px", "d(lp→esp) px"),
    ("d_lp_ts_px", "d(lp→ts) px"),
    ("d_n_ns_px", "needle–shadow gap px"),
)
STEP_AXIS = {"x": uplot.Scale(time=False)}  # steps, not UNIX timestamps (uPlot's default)
# Fixed, never changed after creation (viser rebuilds a chart on a scale change and then loses
# its x range): log, so σ_app-sized gaps (15 px) and image-sized ones (1000 px) both read; a value
# not measured in a frame is NaN (uPlot cannot auto-range those) and is simply not drawn.
DISTANCE_AXES = {**STEP_AXIS, "y": uplot.Scale(distr=3, range=(1.0, 2000.0))}
PLOT_COLORS = ("#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4")


def status_markdown(session: Session, rec: StepRecord | None, n_steps: int, running: bool,
                    stopped: bool, replaying: bool = False, extra: list[str] | None = None) -> str:
    """The status block as Markdown (also what the browser tests read); ``rec`` is the step shown;
    ``extra`` lines (the mode, the rate and latency) follow the controller's line."""
    state_now = rec.state if rec is not None else session.state
    sc = state_now.scene
    if session.outcome == "landed" and session.reason == HANDED_OFF_BY_HAND:
        state = "**LANDED BY HAND** — handed off to iOCT by the operator"
    elif session.outcome == "landed":
        state = "**LANDED** — handed off to iOCT"
    elif session.outcome == "stuck" and session.reason == STUCK:  # the controller's own stop
        state = "**STOPPED FOR THE SURGEON** — move the light probe, then Run (or hand off to iOCT by hand)"
    elif session.outcome is not None:
        state = f"**{session.outcome.upper()}** ({session.reason})"
    elif stopped:
        state = "**STOPPED**"
    elif rec is not None and rec.decision.phase == LIGHT_NEEDED and not running:
        state = "**WAITING** — move the light probe (needle and shadow overlap), then Run"
    else:
        state = "running" if running else "paused"
    if replaying:
        state = "**REPLAY**"
    clear = rec.clearance_mm if rec else session.min_clearance_mm
    lines = [
        f"Status: {state}",
        f"Steps: {n_steps}",
        f"Clearance to retina: {clear:.3f} mm",
        f"Controller: {session.controller.name} · perception: {session.perceiver.kind}",
        *(extra or []),
        f"Target: {state_now.target_type} at "
        f"({', '.join(f'{v:.2f}' for v in state_now.target_mm)}) mm, eye R {sc.eye_radius_mm:g} mm",
    ]
    if rec is not None:
        d = rec.decision
        lines += [f"Phase: {d.phase}",
                  f"Situation: {SITUATIONS.get(d.situation or '', d.situation or '—')}",
                  f"Decision: ΔR {d.command.dr_mm:+.3f} mm, ΔH {d.command.dh_deg:+.2f}°, "
                  f"ΔV {d.command.dv_deg:+.2f}° — {d.explanation}"]
        lines += [f"- {k} = {v:.2f}" for k, v in d.numbers.items()]
    head = 8 + len(extra or [])  # the decision's numbers after these, as a tight list
    return "\n\n".join(lines[:head]) + ("\n" + "\n".join(lines[head:]) if len(lines) > head else "")


def _series(label: str, color: str) -> uplot.Series:
    return uplot.Series(label=label, stroke=color, width=2)


class StatusPanel:
    def __init__(self, gui: viser.GuiApi) -> None:
        with gui.add_folder("Status"):
            self.text = gui.add_markdown("Status: starting")

    def show(self, session: Session, rec: StepRecord | None, n_steps: int, running: bool, stopped: bool,
             replaying: bool = False, extra: list[str] | None = None) -> None:
        self.text.content = status_markdown(session, rec, n_steps, running, stopped, replaying, extra)


class PlotsPanel:
    def __init__(self, gui: viser.GuiApi) -> None:
        with gui.add_folder("Plots"):
            empty = np.zeros(1)
            self.depth = gui.add_uplot(
                (empty, empty, empty),
                (uplot.Series(label="step"), _series("tip z mm", PLOT_COLORS[0]),
                 _series("target z mm", PLOT_COLORS[1])),
                title="Tip depth vs target depth", aspect=1.6, scales=STEP_AXIS)
            self.dist = gui.add_uplot(
                (empty, *(np.full(1, np.nan) for _ in DISTANCES)),
                (uplot.Series(label="step"),
                 *(_series(lbl, c) for (_, lbl), c in zip(DISTANCES, PLOT_COLORS, strict=True))),
                title="Distances (px, log)", aspect=1.6, scales=DISTANCE_AXES)

    def show(self, session: Session, records: list[StepRecord]) -> None:
        """Plot ``records`` (the live history, or a replay up to the step shown)."""
        recs = records
        if not recs:
            z = np.array([float(session.state.needle_tip_mm[2])])
            self.depth.data = (np.zeros(1), z, np.array([float(session.state.target_mm[2])]))
            self.dist.data = (np.zeros(1), *(np.full(1, np.nan) for _ in DISTANCES))
            return
        steps = np.array([r.step_index for r in recs], dtype=float)
        self.depth.data = (steps, np.array([float(r.state.needle_tip_mm[2]) for r in recs]),
                           np.array([float(r.state.target_mm[2]) for r in recs]))
        series = [np.array([r.decision.numbers.get(k, np.nan) for r in recs], dtype=float) for k, _ in DISTANCES]
        self.dist.data = (steps, *series)
