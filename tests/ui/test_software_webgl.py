"""The address printed for a browser without a GPU draws the 3D view at half resolution."""

from app.ui.server import SOFTWARE_WEBGL_QUERY

CANVAS_SCALE_JS = """() => {
  const drawn = [...document.querySelectorAll('canvas')].filter(c => c.width > 0 && c.clientWidth > 0);
  if (!drawn.length) return 0;
  const c = drawn.sort((a, b) => b.clientWidth - a.clientWidth)[0];  // the 3D view, not the plots
  return c.width / c.clientWidth;
}"""


def _scale(browser, dashboard, wait_for, query: str) -> float:
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    try:
        page.goto(f"http://127.0.0.1:{dashboard.server.get_port()}/{query}")
        page.get_by_role("button", name="Step").wait_for(timeout=90_000)
        wait_for(lambda: page.evaluate(CANVAS_SCALE_JS) > 0, what="the 3D canvas drawn")
        return float(page.evaluate(CANVAS_SCALE_JS))
    finally:
        page.close()


def test_the_software_webgl_address_halves_the_3d_canvas(browser, dashboard, wait_for):
    assert abs(_scale(browser, dashboard, wait_for, "") - 1.0) < 0.02
    assert abs(_scale(browser, dashboard, wait_for, SOFTWARE_WEBGL_QUERY) - 0.5) < 0.02
