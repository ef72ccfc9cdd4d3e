"""The dashboard's command-line options, shared by ``launch_app.py`` and ``eyels serve``.

Kept apart from the server so that building the ``eyels`` parser does not import viser.
"""

from __future__ import annotations

import argparse

from app.commands.common import add_parts_arg
from app.control.base import CONTROLLERS
from app.eval.perceive import PERCEPTIONS

DEFAULT_HOST, DEFAULT_PORT = "127.0.0.1", 8080


def add_serve_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--host", default=DEFAULT_HOST, help=f"address to listen on (default {DEFAULT_HOST})")
    p.add_argument("--port", type=int, default=DEFAULT_PORT,
                   help=f"port (default {DEFAULT_PORT}; the next free one if taken; 0 = any)")
    p.add_argument("--scenario", metavar="FILE", help="scenario JSON/YAML (default: the default scenario)")
    p.add_argument("--seed", type=int, help="a scenario sampled from this seed instead of the default")
    p.add_argument("--perception", default="oracle", help=f"one of: {', '.join(PERCEPTIONS)}")
    p.add_argument("--controller", default="paper", help=f"one of: {', '.join(CONTROLLERS)}")
    add_parts_arg(p)
    p.add_argument("--speed", type=float, default=60.0, help="autorun steps per second (default 60)")
    p.add_argument("--headless", action="store_true", help="no browser: run the session loop here")
    p.add_argument("--autorun", action="store_true", help="start the approach at once")
