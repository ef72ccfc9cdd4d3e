import argparse
import socket
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from app.cli import main as eyels_main
from app.ui.server import add_serve_args, start_dashboard

ROOT = Path(__file__).resolve().parents[2]


def launch(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "launch_app.py", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


def test_headless_autorun_lands_the_default_scenario_and_exits_0():
    r = launch("--headless", "--autorun")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "outcome: landed" in r.stdout


@pytest.mark.parametrize(
    ("args", "field"),
    [(["--perception", "psychic"], "perception"),
     (["--controller", "autopilot"], "controller"),
     (["--scenario", "no/such/file.yaml"], "no/such/file.yaml"),
     (["--speed", "0"], "steps_per_s"),
     (["--port", "70000"], "--port")],
)
def test_bad_flags_are_one_line_errors_with_status_2(args, field):
    r = launch("--headless", *args)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0] and "Traceback" not in r.stderr


def test_bad_scenario_value_names_the_field(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("eye:\n  radius_mm: -3\n")
    assert eyels_main(["serve", "--headless", "--scenario", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert "eye.radius_mm" in err and len(err.splitlines()) == 1


def test_a_port_in_use_moves_to_the_next_free_one_and_says_so(capsys):
    with socket.socket() as held:
        held.bind(("127.0.0.1", 0))
        held.listen()
        taken = held.getsockname()[1]
        p = argparse.ArgumentParser()
        add_serve_args(p)
        server, dash = start_dashboard(p.parse_args(["--port", str(taken)]))
        try:
            assert server.get_port() != taken
            out = capsys.readouterr().out
            assert f"port {taken} is in use; using {server.get_port()}" in out
            assert f"http://127.0.0.1:{server.get_port()}" in out
        finally:
            dash.close()
            server.stop()


def test_closing_the_dashboard_waits_for_its_redraw_thread():
    # A redraw still running while the interpreter ends aborts the process (seen with yolo: exit 134).
    p = argparse.ArgumentParser()
    add_serve_args(p)
    server, dash = start_dashboard(p.parse_args(["--port", "0"]))
    try:
        dash.loop.step_once()
        dash.mark_dirty()
    finally:
        dash.close()
        server.stop()
    assert not any(t.name == "eyels-ui" and t.is_alive() for t in threading.enumerate())
