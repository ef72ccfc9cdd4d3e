"""The viser dashboard: supervision and teleoperation of one EyeLS session from the browser."""

from app.ui.dashboard import Dashboard
from app.ui.loop import SessionLoop
from app.ui.server import add_serve_args, main, serve, start_dashboard

__all__ = ["Dashboard", "SessionLoop", "add_serve_args", "main", "serve", "start_dashboard"]
