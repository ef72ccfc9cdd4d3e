"""Headless chromium on a running dashboard, opened as the dashboard benchmarks need it."""

from __future__ import annotations

from app.ui.dashboard import MICROSCOPE_VIEW

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def open_dashboard(pw, server, dash, query: str = "", main_view: bool = False, init_script: str | None = None):
    """(browser, page): chromium on ``server``'s dashboard ``dash`` (``query`` appended to its
    address, ``init_script`` run before the page's own), once the page shows the Step button and
    the 640-px microscope image; ``main_view``: the microscope image as the main view."""
    browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    if init_script is not None:
        page.add_init_script(init_script)
    page.goto(f"http://127.0.0.1:{server.get_port()}/{query}")
    page.get_by_role("button", name="Step").wait_for(timeout=90_000)
    page.wait_for_function("[...document.querySelectorAll('img')].some(e => e.naturalWidth === 640)",
                           timeout=60_000)
    if main_view:
        dash.main_view.value = MICROSCOPE_VIEW
        dash._show_main_view()
    return browser, page
