"""The viser dashboard: supervision and teleoperation of one EyeLS session from the browser.

Names are imported on first use, so that ``app.ui.args`` (the CLI options) stays light.
"""

from app.lazy import lazy_getattr

_EXPORTS = {
    "Dashboard": "app.ui.dashboard",
    "SessionLoop": "app.ui.loop",
    "add_serve_args": "app.ui.args",
    "main": "app.ui.server",
    "serve": "app.ui.server",
    "start_dashboard": "app.ui.server",
}
__all__ = sorted(_EXPORTS)
__getattr__ = lazy_getattr("app.ui", _EXPORTS)
