"""Real-browser fixtures: a real viser dashboard on a free port, driven by Debian's chromium.

(The presence of this file makes ``.ci/run`` apt-get install chromium.)
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import pytest

from app.ui.server import add_serve_args, start_dashboard

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
SCREENSHOTS = Path(__file__).resolve().parents[2] / "out" / "screenshots"
VIEWPORT = {"width": 1400, "height": 900}


def wait_for(predicate, timeout_s: float = 20.0, what: str = "condition"):
    """Poll until ``predicate()`` is truthy; returns its value or fails naming ``what``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout_s:g} s waiting for {what}")


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def dashboard():
    """A dashboard on the default scenario, on a free loopback port."""
    p = argparse.ArgumentParser()
    add_serve_args(p)
    server, dash = start_dashboard(p.parse_args(["--port", "0"]))
    yield dash
    dash.close()
    server.stop()


def _open_page(browser, dashboard):
    page = browser.new_page(viewport=VIEWPORT)
    page.goto(f"http://127.0.0.1:{dashboard.server.get_port()}")
    page.get_by_role("button", name="Step").wait_for(timeout=90_000)
    return page


@pytest.fixture(name="wait_for")
def wait_for_fixture():
    """:func:`wait_for` for test modules (they cannot import conftest under importlib mode)."""
    return wait_for


@pytest.fixture
def open_page(browser, dashboard):
    """Opens further tabs on the dashboard (closed at the end)."""
    pages = []

    def opener():
        pages.append(_open_page(browser, dashboard))
        return pages[-1]

    yield opener
    for pg in pages:
        pg.close()


@pytest.fixture
def page(browser, dashboard, request):
    """A browser tab on the dashboard (the first one: it is given control); screenshot at the end."""
    pg = _open_page(browser, dashboard)
    wait_for(lambda: dashboard.lock.holder is not None, what="the first browser to get control")
    yield pg
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    pg.screenshot(path=str(SCREENSHOTS / f"{request.node.name}.png"))
    pg.close()
