"""Needle teleoperation in a real browser: jogs, shared-control modes, hand-off, the surgeon's view."""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np

from app.eval.manual import HANDED_OFF_BY_HAND, scripted_approach
from app.sim.state import NeedleCommand
from app.ui.overlays import C_NEEDLE

STEP_MM, STEP_DEG = "Jog Δr step (mm)", "Jog angle step (°)"


def set_value(page, label: str, value: float) -> None:
    box = page.get_by_label(label, exact=True)
    box.fill(f"{value:g}")
    box.press("Enter")


def choose_mode(page, dashboard, mode: str, wait_for) -> None:
    page.get_by_label("Mode", exact=True).click()
    page.get_by_role("option", name=mode, exact=True).click()
    wait_for(lambda: dashboard.loop.shared.mode == mode, what=f"mode {mode}")


class ClickingOperator:
    """Sends a single-joint jog as a person would: types the step size, clicks the button."""

    def __init__(self, page, dashboard, wait_for) -> None:
        self.page, self.dashboard, self.wait_for = page, dashboard, wait_for
        self.steps = {STEP_MM: 0.2, STEP_DEG: 1.0}  # the panel's defaults

    def __call__(self, cmd: NeedleCommand):
        if cmd.dr_mm:
            label, size, button = STEP_MM, round(abs(cmd.dr_mm), 3), "Insert +Δr" if cmd.dr_mm > 0 else "Retract −Δr"
        else:
            value = cmd.dh_deg or cmd.dv_deg
            axis = "θh" if cmd.dh_deg else "θv"
            label, size, button = STEP_DEG, round(abs(value), 2), f"{axis} {'+' if value > 0 else '−'}"
        loop = self.dashboard.loop
        if self.steps[label] != size:
            set_value(self.page, label, size)
            self.steps[label] = size
            self.wait_for(lambda: abs(float(self.dashboard.teleop.step_mm.value if label == STEP_MM
                                            else self.dashboard.teleop.step_deg.value) - size) < 1e-9,
                          what=f"{label} = {size}")
        n = len(loop.session.history)
        self.page.get_by_role("button", name=button, exact=True).click()
        try:
            self.wait_for(lambda: len(loop.session.history) > n, timeout_s=10.0, what=f"the jog {button}")
        except AssertionError:  # a click lost on a loaded machine (rare): click again, once
            self.page.get_by_role("button", name=button, exact=True).click()
            self.wait_for(lambda: len(loop.session.history) > n, what=f"the jog {button}, clicked again")
        return loop.session.history[n]


def test_a_whole_approach_by_hand_lands_within_0_3_mm(page, dashboard, wait_for):
    session = dashboard.loop.session
    assert session.state.target_type == "retinal"
    choose_mode(page, dashboard, "manual", wait_for)
    page.get_by_text("Controller suggests").first.wait_for()
    n = scripted_approach(session, ClickingOperator(page, dashboard, wait_for))
    assert n == len(session.history) and all(r.decision.phase == "manual" for r in session.history)
    page.get_by_role("button", name="Hand off to iOCT (by hand)").click()
    page.get_by_text("LANDED BY HAND").first.wait_for()
    record = dashboard.loop.shared.hand_off_record
    assert session.outcome == "landed" and session.reason == HANDED_OFF_BY_HAND
    assert record["xy_error_mm"] < 0.3 and session.min_clearance_mm > 0.0
    page.get_by_text("Landed by hand at step").first.wait_for()


def test_a_jog_toward_the_retina_from_0_1_mm_is_refused(page, dashboard, wait_for):
    loop = dashboard.loop
    with loop.lock:  # the setup: the needle 0.1 mm from the retina
        s = loop.session
        pose = s.state.needle
        while s._clearance() > 0.1:
            pose = pose.moved(NeedleCommand(0.01, 0.0, 0.0))
            s.state = replace(s.state, needle=pose)
        s.robot.state = s.state
    choose_mode(page, dashboard, "manual", wait_for)
    n = len(s.history)
    page.get_by_role("button", name="Insert +Δr", exact=True).click()
    page.get_by_text("Jog refused").first.wait_for()
    page.get_by_text("Manual jog refused, nothing moved: Retina shield").first.wait_for()
    assert len(s.history) == n + 1 and s.history[-1].applied.is_zero()
    assert s.state.needle == pose and not s.state.contact
    label = f"clearance {s.history[-1].clearance_mm:.3f} mm"  # beside the tip in 3D
    wait_for(lambda: dashboard.scene3d.clearance_label == label, what="the 3D clearance label")


def test_auto_manual_auto_mid_approach_still_lands(page, dashboard, wait_for):
    loop = dashboard.loop
    session = loop.session
    loop.steps_per_s = 30.0  # the setup: slow enough to switch mid-approach (it lands in ~340 steps)
    page.get_by_role("button", name="Run").click()
    wait_for(lambda: len(session.history) >= 40, what="40 autorun steps")
    choose_mode(page, dashboard, "manual", wait_for)  # pauses autorun
    wait_for(lambda: not loop.running, what="autorun to pause")
    pose, n = session.state.needle, len(session.history)
    assert pose == session.history[-1].state.needle  # no jump
    page.get_by_role("button", name="Run").click()
    page.get_by_text("switch the mode to auto").first.wait_for()  # Run is the controller's, not manual's
    page.evaluate("document.activeElement && document.activeElement.blur()")  # keys go to the page, not a box
    page.keyboard.press("L")  # θh + by key
    wait_for(lambda: len(session.history) == n + 1, what="the key jog")
    page.keyboard.press("J")  # and back
    wait_for(lambda: len(session.history) == n + 2, what="the second key jog")
    assert [r.applied for r in session.history[n:]] == [NeedleCommand(0.0, 1.0, 0.0), NeedleCommand(0.0, -1.0, 0.0)]
    choose_mode(page, dashboard, "auto", wait_for)
    assert session.state.needle == session.history[-1].state.needle
    page.get_by_role("button", name="Run").click()
    page.get_by_text("LANDED").first.wait_for(timeout=90_000)
    assert session.outcome == "landed" and session.reason is None
    assert [e.detail["mode"] for e in loop.shared.events if e.kind == "mode"] == ["manual", "auto"]


def test_bad_jogs_change_nothing_and_say_why(open_page, page, dashboard, wait_for):
    loop = dashboard.loop
    s = loop.session
    choose_mode(page, dashboard, "manual", wait_for)
    with loop.lock:  # the setup: the needle 1 mm past its trocar (the joint limit is 0.5 mm)
        s.state = replace(s.state, needle=replace(s.state.needle, r_mm=1.0))
        s.robot.state = s.state
    pose, n = s.state.needle, len(s.history)
    boxes = page.get_by_text("Typed jog (Δr mm, Δθh °, Δθv °)", exact=True).locator(
        "xpath=ancestor::div[count(.//input)>=3][1]").locator("input")
    for value, why in (("-5", "jog dr_mm: -5.0 is not a number within ±2"),
                       ("-1", "at r_mm 0 outside [0.5, 24] (the joint limits)")):
        boxes.nth(0).fill(value)
        boxes.nth(0).press("Enter")
        wait_for(lambda v=value: dashboard.teleop.typed.value[0] == float(v), what=f"typed Δr {value}")
        page.get_by_role("button", name="Send typed jog").click()
        page.get_by_text(why).first.wait_for()
    watcher = open_page()
    watcher.get_by_role("button", name="θh +", exact=True).click()
    watcher.get_by_text("holds control").first.wait_for()
    assert s.state.needle == pose and len(s.history) == n and loop.shared.mode == "manual"


def test_the_microscope_main_view_fills_the_viewport_with_overlays(page, dashboard, wait_for):
    page.get_by_role("button", name="Step").click()  # a frame perceived: the overlays have features to draw
    wait_for(lambda: dashboard.loop.session.features is not None, what="a step")
    page.get_by_label("Main view", exact=True).click()
    page.get_by_role("option", name="Microscope image").click()
    wait_for(lambda: not dashboard.eye_root.visible, what="the 3D scene to hide")
    page.wait_for_timeout(1500)  # the background reaches the browser
    shot = page.locator("canvas").first.screenshot()
    px = cv2.cvtColor(cv2.imdecode(np.frombuffer(shot, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    h, w = px.shape[:2]
    centre = px[h // 4: 3 * h // 4, w // 4: 3 * w // 4].astype(int)
    assert centre[..., 0].mean() > 60 and centre[..., 0].mean() > centre[..., 2].mean() + 20  # the orange fundus
    needle_line = np.abs(px.astype(int) - np.array(C_NEEDLE)).sum(axis=-1) < 90
    assert needle_line.sum() > 200  # the needle-line overlay, drawn in the image
    page.get_by_label("Main view", exact=True).click()
    page.get_by_role("option", name="3D scene").click()
    wait_for(lambda: dashboard.eye_root.visible, what="the 3D scene back")


def test_a_held_jog_button_repeats_until_a_watchers_stop(open_page, page, dashboard, wait_for):
    loop = dashboard.loop
    s = loop.session
    choose_mode(page, dashboard, "manual", wait_for)
    watcher = open_page()
    n = len(s.history)
    box = page.get_by_role("button", name="θh +", exact=True).bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    try:
        wait_for(lambda: len(s.history) >= n + 3, what="a held button to repeat")
        watcher.get_by_role("button", name="STOP").click()
        wait_for(lambda: loop.stopped, what="the watcher's STOP")
        page.wait_for_timeout(600)  # a repeat already on its way may land
        stopped_at = len(s.history)
        page.wait_for_timeout(1500)  # 6 repeats' worth, all refused
        assert len(s.history) == stopped_at
    finally:
        page.mouse.up()
    assert all(r.applied == NeedleCommand(0.0, 1.0, 0.0) for r in s.history[n:])
    page.wait_for_timeout(600)  # a repeat sent just before the release moves nothing
    assert len(s.history) == stopped_at
    page.get_by_role("button", name="θh +", exact=True).click()  # a new press jogs again
    wait_for(lambda: len(s.history) > stopped_at, what="a new press after STOP")
    page.wait_for_timeout(300)
    assert len(s.history) == stopped_at + 1, [(r.decision.phase, r.applied) for r in s.history[stopped_at:]]
