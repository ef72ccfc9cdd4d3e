"""Which code made a benchmark run: the commit of the checkout that holds ``app/``, and whether the
code (``app/``, ``models/``) differed from it. Batches pooled later can then be told apart."""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CODE_PATHS = ("app", "models")


def _git(*args: str) -> str | None:
    try:
        done = subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True, timeout=10,
                              check=True)
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip()


def code_version() -> str | None:
    """``<short commit>`` or ``<short commit>+changes``; None outside a git checkout."""
    commit = _git("rev-parse", "--short=10", "HEAD")
    if not commit:
        return None
    changes = _git("status", "--porcelain", "--", *CODE_PATHS)
    return commit + ("+changes" if changes else "")
