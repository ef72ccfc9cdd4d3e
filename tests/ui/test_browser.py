"""The dashboard in a real browser (chromium through playwright) against a real viser server."""

from __future__ import annotations

import re

import cv2
import numpy as np

STEPS = re.compile(r"^Steps: (\d+)$")


def steps_shown(page) -> int:
    return int(STEPS.match(page.get_by_text(STEPS).inner_text().strip()).group(1))


def number_input(page, label: str):
    """The typed-number box next to a viser slider."""
    row = page.locator(f"label:text-is('{label}')").locator(
        "xpath=ancestor::div[.//input[@inputmode='decimal']][1]")
    return row.locator("input[inputmode='decimal']").first


def set_number(page, label: str, value: float) -> None:
    box = number_input(page, label)
    box.fill(f"{value:g}")
    box.press("Enter")


def canvas_png(page) -> np.ndarray:
    shot = page.locator("canvas").first.screenshot()
    return cv2.imdecode(np.frombuffer(shot, np.uint8), cv2.IMREAD_COLOR)


def test_page_shows_the_microscope_image(page, dashboard, wait_for):
    imgs = page.locator("img")

    def microscope():
        for i in range(imgs.count()):
            if imgs.nth(i).evaluate("e => e.complete && e.naturalWidth") == 640:
                return imgs.nth(i)
        return None

    img = wait_for(microscope, what="the 640 px microscope image")
    pixels = cv2.imdecode(np.frombuffer(img.screenshot(), np.uint8), cv2.IMREAD_COLOR)
    # A rendered fundus, not a blank placeholder: bright, coloured, with structure.
    assert pixels.mean() > 40 and pixels.std() > 15
    assert dashboard.published >= 1 and dashboard.microscope.last_full.shape == (1024, 1024, 3)


def test_step_advances_the_step_counter(page, dashboard, wait_for):
    assert steps_shown(page) == 0
    page.get_by_role("button", name="Step").click()
    wait_for(lambda: steps_shown(page) == 1, what="Steps: 1")
    page.get_by_role("button", name="Step").click()
    wait_for(lambda: steps_shown(page) == 2, what="Steps: 2")
    assert len(dashboard.loop.session.history) == 2


def test_run_lands_the_needle_on_the_default_scenario(page, dashboard, wait_for):
    set_number(page, "Speed (steps per s)", 500)
    wait_for(lambda: dashboard.loop.steps_per_s == 500, what="speed 500 steps/s")
    page.get_by_role("button", name="Run").click()
    page.get_by_text("LANDED").first.wait_for(timeout=90_000)
    assert dashboard.loop.session.outcome == "landed"
    assert steps_shown(page) == len(dashboard.loop.session.history) > 0
    # For the screenshot: the microscope image and the status under it.
    page.get_by_text("Microscope", exact=True).first.evaluate("e => e.scrollIntoView({block: 'start'})")
    page.wait_for_timeout(500)


def test_click_on_the_retina_places_a_target(page, dashboard, wait_for):
    session = dashboard.loop.session
    before = session.state.target_mm.copy()
    page.get_by_text("View", exact=True).click()  # open the folder
    page.get_by_role("button", name="Microscope view (top)").click()
    page.wait_for_timeout(1500)  # the camera move reaches the browser
    box = page.locator("canvas").first.bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)  # left of the panel
    wait_for(lambda: not np.allclose(session.state.target_mm, before), what="a new target")
    p = session.state.target_mm
    assert session.state.target_type == "retinal"
    assert abs(np.linalg.norm(p) - 12.0) < 1e-6 and p[2] < -11.0  # on the retina, at the bottom
    wait_for(lambda: np.allclose(dashboard.scene3d.target_position, p), what="the 3D target to move")
    page.get_by_text(re.compile(r"retinal target at")).first.wait_for()


def test_light_slider_moves_the_light_in_the_scene(page, dashboard, wait_for):
    session = dashboard.loop.session
    r0 = session.state.light.r_mm
    tip0 = dashboard.scene3d.light_tip_position.copy()
    page.wait_for_timeout(500)
    canvas0 = canvas_png(page)
    set_number(page, "Light r (mm)", r0 - 2.0)
    wait_for(lambda: abs(session.state.light.r_mm - (r0 - 2.0)) < 1e-6, what="the light to retract")
    wait_for(lambda: np.linalg.norm(dashboard.scene3d.light_tip_position - tip0) > 1.9, what="the 3D light tip")
    page.wait_for_timeout(800)
    changed = np.abs(canvas_png(page).astype(int) - canvas0.astype(int)).max(axis=-1) > 40
    assert changed.sum() > 50  # the browser's 3D view redrew the probe elsewhere


def test_stop_halts_autorun(page, dashboard, wait_for):
    set_number(page, "Speed (steps per s)", 10)
    wait_for(lambda: dashboard.loop.steps_per_s == 10, what="speed 10 steps/s")
    page.get_by_role("button", name="Run").click()
    wait_for(lambda: len(dashboard.loop.session.history) >= 3, what="autorun to take steps")
    page.get_by_role("button", name="STOP").click()
    wait_for(lambda: not dashboard.loop.running, timeout_s=5.0, what="STOP to halt autorun")
    n = len(dashboard.loop.session.history)
    page.wait_for_timeout(1500)  # 15 steps' worth at 10 steps/s
    assert len(dashboard.loop.session.history) == n
    page.get_by_text("Status: STOPPED").wait_for()


def test_a_watcher_sees_but_cannot_steer_and_can_stop(open_page, page, dashboard, wait_for):
    watcher = open_page()
    holder = dashboard.lock.holder
    watcher.get_by_role("button", name="Step").click()
    watcher.get_by_text("holds control").first.wait_for()
    assert len(dashboard.loop.session.history) == 0 and dashboard.lock.holder == holder
    page.get_by_role("button", name="Run").click()
    wait_for(lambda: dashboard.loop.running, what="autorun by the holder")
    watcher.get_by_role("button", name="STOP").click()
    wait_for(lambda: not dashboard.loop.running, timeout_s=5.0, what="the watcher's STOP")
    watcher.get_by_text("Status: STOPPED").wait_for(timeout=30_000)
    # The watcher takes over: now it steers and the first browser is the one refused.
    watcher.get_by_role("button", name="Take control").click()
    wait_for(lambda: dashboard.lock.holder not in (None, holder), what="the watcher to hold control")
    page.get_by_text("took control").first.wait_for()
    n = len(dashboard.loop.session.history)
    watcher.get_by_role("button", name="Step").click()
    wait_for(lambda: len(dashboard.loop.session.history) == n + 1, what="the watcher's step")


def test_record_replay_and_export_a_video(page, dashboard, tmp_path, wait_for):
    dashboard.episode.out_dir = tmp_path
    page.get_by_text("Episode", exact=True).click()  # open the folder
    page.get_by_text("Record", exact=True).click()
    wait_for(lambda: dashboard.episode.recorder.recording, what="recording to start")
    for n in (1, 2, 3):
        page.get_by_role("button", name="Step").click()
        wait_for(lambda n=n: steps_shown(page) == n, what=f"Steps: {n}")
    page.get_by_role("button", name="Export microscope video").click()
    page.get_by_text(re.compile(r"^Video: .*\(3 frames\)$")).wait_for(timeout=60_000)
    videos = list((tmp_path / "videos").iterdir())
    cap = cv2.VideoCapture(str(videos[0]))
    frames = 0
    while cap.read()[0]:
        frames += 1
    assert len(videos) == 1 and frames == 3
    set_number(page, "Speed (steps per s)", 1)
    page.get_by_role("button", name="Replay last recording").click()
    page.get_by_text("Status: REPLAY").wait_for()
    page.get_by_role("button", name="Stop replay").click()
    page.get_by_text("Status: paused").wait_for()
    assert len(dashboard.loop.session.history) == 3  # replay never moved the live session


def test_switching_controller_and_perception(page, dashboard, wait_for):
    session = dashboard.loop.session
    page.get_by_label("Controller", exact=True).click()
    page.get_by_role("option", name="eyels+").click()
    wait_for(lambda: session.controller.name == "eyels+", what="the eyels+ controller")
    page.get_by_label("Perception", exact=True).click()
    page.get_by_role("option", name="classical").click()
    wait_for(lambda: session.perceiver.kind == "classical", what="classical perception")
    page.get_by_role("button", name="Step").click()
    wait_for(lambda: steps_shown(page) == 1, what="Steps: 1")
    page.get_by_text("Controller: eyels+ · perception: classical").wait_for()
    assert len(session.history) == 1 and session.history[0].features is not None
