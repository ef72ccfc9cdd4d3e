"""The light panel's automatic-correction toggle drives the session (no browser needed)."""

from pathlib import Path

import viser

from app.config import load_scenario
from app.eval.session import Session
from app.ui.control_lock import ControlLock, Guard
from app.ui.light_panel import LightPanel
from app.ui.loop import SessionLoop

DIFFCASE = Path(__file__).parents[2] / "static" / "scenarios" / "diffcase.json"


def test_toggle_switches_the_automatic_light_correction():
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        loop = SessionLoop(Session(load_scenario(DIFFCASE), "eyels+", stop_on_light_correction=True))
        panel = LightPanel(server, loop, Guard(ControlLock()))
        assert panel.auto.value is False
        assert loop.run_until_done() == "failed" and loop.session.reason == "light_correction_needed"
        panel.auto.value = True  # what a browser click sets, then its callback runs
        panel._auto(None)
        assert loop.session.light_corrector is not None and not loop.session.done
        assert loop.run_until_done() == "landed"
        panel.sync()
        assert panel.auto.value is True
    finally:
        server.stop()
