"""The viser dashboard: supervision and teleoperation of one EyeLS session from the browser.

Names are imported on first use, so that ``app.ui.args`` (the CLI options) stays light.
"""

from importlib import import_module

_EXPORTS = {
    "Dashboard": "app.ui.dashboard",
    "SessionLoop": "app.ui.loop",
    "add_serve_args": "app.ui.args",
    "main": "app.ui.server",
    "serve": "app.ui.server",
    "start_dashboard": "app.ui.server",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'app.ui' has no attribute {name!r}")
