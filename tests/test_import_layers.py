"""The import layers: perception never reads the simulator, the simulator imports nothing above it."""

from __future__ import annotations

import ast
from pathlib import Path

APP = Path(__file__).resolve().parents[1] / "app"
# What each package may import from the project (besides itself): the layers below it.
ALLOWED = {
    "sim": {"sim", "geometry", "config", "errors"},
    "perception": {"perception", "geometry", "config", "errors"},
}


def project_imports(path: Path) -> set[str]:
    """The app.* modules a file imports (anywhere in it: lazy imports count)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        found |= {n for n in names if n == "app" or n.startswith("app.")}
    return found


def violations(package: str) -> list[str]:
    allowed = ALLOWED[package]
    bad = []
    for path in sorted((APP / package).rglob("*.py")):
        for module in project_imports(path):
            layer = module.split(".")[1] if "." in module else "app"
            if layer not in allowed:
                bad.append(f"{path.relative_to(APP.parent)} imports {module}")
    return bad


def test_perception_imports_neither_the_simulator_nor_anything_above():
    assert violations("perception") == []


def test_the_simulator_imports_nothing_above_it():
    assert violations("sim") == []


def test_the_check_sees_a_violation(tmp_path):
    bad = tmp_path / "x.py"
    bad.write_text("def f():\n    from app.sim.render import render\n")
    assert project_imports(bad) == {"app.sim.render"}
