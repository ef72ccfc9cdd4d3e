"""The dashboard's autorun rate against its set speed, with a real browser watching (chromium).

Starts a dashboard on a free loopback port, opens it in headless chromium, waits for the microscope
image, then runs the approach (autorun) for ``--seconds``, starting the episode again whenever it
ends. The rate is steps done per second of autorun, over the steps after ``--warmup-s``; the
dashboard keeps up where it reaches the set speed (``--speed``, default 60 steps/s, the dashboard's
own default). Prints it with the redraws sent to the browser per second, the loop's median
latencies and the load average.

    PYTHONPATH=. .venv/bin/python benchmarks/autorun_rate.py [--perception yolo] [--speed 60] [--seconds 30] \
        [--main-view] [--query '?fixedDpr=0.5']

Not a test: timings depend on the machine and what else runs on it.
"""

from __future__ import annotations

import argparse
import os
import time

from app.ui.server import add_serve_args, start_dashboard
from benchmarks.dashboard_page import open_dashboard


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=30.0, help="autorun time measured (default 30)")
    p.add_argument("--warmup-s", type=float, default=5.0, help="autorun time left out first (default 5)")
    p.add_argument("--main-view", action="store_true", help="with the microscope image as the main view (the 3D "
                   "scene hidden)")
    p.add_argument("--query", default="", help="appended to the page's address, e.g. '?fixedDpr=0.5' (viser's "
                   "half-resolution 3D view for a browser without a GPU; default none)")
    add_serve_args(p)
    p.set_defaults(perception="yolo")  # the dashboard's default image perception
    args = p.parse_args()
    if not args.seconds > 0 or not args.warmup_s >= 0:
        p.error(f"--seconds {args.seconds:g} / --warmup-s {args.warmup_s:g}: a time > 0 s and a warm-up ≥ 0 s")
    args.port, args.autorun = 0, False  # a free port; autorun starts once the browser shows the page
    from playwright.sync_api import sync_playwright

    server, dash = start_dashboard(args)
    loop = dash.loop
    stepped: list[float] = []  # perf_counter at each autorun step, over the measured time
    episodes = 1
    loop.subscribe(lambda what: stepped.append(time.perf_counter()) if what == "step" and loop.running else None)
    try:
        with sync_playwright() as pw:
            browser, _ = open_dashboard(pw, server, dash, args.query, args.main_view)
            t_start = time.perf_counter()
            loop.run()
            time.sleep(args.warmup_s)
            stepped.clear()
            published, t0 = dash.published, time.perf_counter()
            while time.perf_counter() - t0 < args.seconds:
                if loop.session.done:  # the next episode: its first frame's work counts like any other
                    loop.reset()
                    loop.run()
                    episodes += 1
                time.sleep(0.05)
            wall_s = time.perf_counter() - t0
            redraws = dash.published - published
            loop.pause()
            browser.close()
    finally:
        dash.close()
        server.stop()
    if len(stepped) < 2:
        raise SystemExit("autorun_rate: fewer than 2 steps in the measured time")
    rate = (len(stepped) - 1) / (stepped[-1] - stepped[0])
    print(f"autorun at a set speed of {args.speed:g} steps/s, perception {args.perception}, controller "
          f"{args.controller}: {rate:.1f} steps/s over {len(stepped)} steps in {wall_s:.0f} s "
          f"({100 * rate / args.speed:.0f} % of the set speed; {episodes} episode(s), "
          f"{time.perf_counter() - t_start:.0f} s of autorun in all); {redraws / wall_s:.1f} redraws/s sent "
          f"to the browser; load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} CPUs")
    print(loop.times.summary())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
