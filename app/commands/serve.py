"""``eyels serve``: the viser dashboard (the same as ``python launch_app.py``)."""

from __future__ import annotations

import argparse


def add_parser(sub) -> argparse.ArgumentParser:
    from app.ui.args import add_serve_args

    p = sub.add_parser("serve", help="the web dashboard for supervising and steering a session")
    add_serve_args(p)
    return p


def run(args: argparse.Namespace) -> int:
    from app.ui.server import serve

    return serve(args)
