"""Starting the dashboard (``launch_app.py``, ``eyels serve``) or its headless twin.

Both build the same :class:`Session` and :class:`SessionLoop`; headless simply steps the loop in
this thread instead of serving it to browsers.
"""

from __future__ import annotations

import argparse
import sys
import threading
import time

import viser

from app.commands.common import chosen_parts
from app.config import ScenarioConfig, load_scenario
from app.errors import USER_ERRORS, UserError
from app.eval.session import Session
from app.sim.sampling import sample_scenario
from app.ui.args import add_serve_args
from app.ui.dashboard import Dashboard
from app.ui.loop import SessionLoop
from app.ui.ports import check_port, exposure_warning, free_port

SOFTWARE_WEBGL_QUERY = "?fixedDpr=0.5"  # docs/teleop.md: both views 201 -> 132 ms a jog, load 1


def scenario_of(args: argparse.Namespace) -> ScenarioConfig:
    if args.scenario and args.seed is not None:
        raise UserError("--scenario and --seed: give one of them, not both")
    if args.scenario:
        return load_scenario(args.scenario)
    if args.seed is not None:
        return sample_scenario(args.seed)
    return ScenarioConfig()


def make_loop(args: argparse.Namespace, headless: bool) -> SessionLoop:
    # With a surgeon watching, "move the light" is a pause for them, not the end of the episode.
    session = Session(scenario_of(args), controller=args.controller, perception=args.perception,
                      stop_on_light_correction=headless, parts=chosen_parts(args, args.perception))
    return SessionLoop(session, steps_per_s=args.speed)


def run_headless(args: argparse.Namespace) -> int:
    loop = make_loop(args, headless=True)
    s = loop.session
    print(f"scenario {s.scenario.name}: {s.state.target_type} target, controller {args.controller}, "
          f"perception {args.perception}")
    if not args.autorun:
        print("headless without --autorun: nothing to do (add --autorun to run the approach)")
        return 0
    t0 = time.perf_counter()
    outcome = loop.run_until_done()
    wall_s = time.perf_counter() - t0
    detail = f" ({s.reason})" if s.reason else ""
    print(f"outcome: {outcome}{detail} after {len(s.history)} steps, "
          f"min clearance {s.min_clearance_mm:.3f} mm, {wall_s:.2f} s "
          f"({len(s.history) / max(wall_s, 1e-9):.0f} steps/s)")
    return 0 if outcome == "landed" else 1


def start_dashboard(args: argparse.Namespace) -> tuple[viser.ViserServer, Dashboard]:
    """Validate everything, then bind and serve; returns at once (the server runs in threads)."""
    loop = make_loop(args, headless=False)
    warning = exposure_warning(args.host)
    port = free_port(args.host, args.port)
    if warning:
        print(warning, file=sys.stderr)
    server = viser.ViserServer(host=args.host, port=port, verbose=False)
    bound = server.get_port()
    if args.port != 0 and bound != args.port:
        print(f"port {args.port} is in use; using {bound} instead")
    dashboard = Dashboard(server, loop)
    shown_host = "127.0.0.1" if args.host in ("0.0.0.0", "::") else args.host
    print(f"EyeLS dashboard on http://{shown_host}:{bound}  (Ctrl-C to quit)", flush=True)
    # viser's own setting, read from the page's address: a browser that draws WebGL on its CPU
    # (viser says "Software WebGL rendering detected") shows each jog sooner at half resolution.
    print(f"  without a GPU in the browser: http://{shown_host}:{bound}/{SOFTWARE_WEBGL_QUERY}  "
          "(the 3D view at half resolution, each jog shown sooner)", flush=True)
    if args.autorun:
        loop.run()
    return server, dashboard


def serve(args: argparse.Namespace) -> int:
    check_port(args.port)  # a bad flag is refused in every mode
    if args.headless:
        return run_headless(args)
    server, dashboard = start_dashboard(args)
    try:
        threading.Event().wait()
    except KeyboardInterrupt:
        pass
    finally:
        dashboard.close()
        server.stop()
    return 0


def main(argv: list[str] | None = None, prog: str = "launch_app.py") -> int:
    parser = argparse.ArgumentParser(prog=prog, description="EyeLS dashboard (viser).")
    add_serve_args(parser)
    args = parser.parse_args(argv)
    try:
        return serve(args)
    except USER_ERRORS as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
