"""Click-to-new-frame latency of a needle jog in the dashboard, in a real browser (chromium).

Starts a dashboard on a free loopback port, opens it in headless chromium, switches to manual
mode and clicks the θh + / θh − jog buttons in turn. Each jog is timed from the button's
``pointerdown`` to the moment the microscope image in the page shows a new, decoded frame, and to
the moment the browser's GPU process has drawn the first 3D frame begun once the scene's updates
were in the page (they are flushed right after the image), all on the page's clock; the later of the two is when
the jog has reached both views.
Prints the median (the issue's target: ≤ 150 ms at load 1) with the load average beside it.

    PYTHONPATH=. .venv/bin/python benchmarks/jog_latency.py [--jogs 30] [--perception oracle] [--query '?fixedDpr=0.5']

Not a test: timings depend on the machine and what else runs on it.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from app.ui.server import add_serve_args, start_dashboard
from benchmarks.dashboard_page import open_dashboard

# Before the page loads: the page-clock times of every message from viser's websocket worker
# (``msgs``) and, for every WebGL frame, when it began and when the GPU process had finished it
# (``frames``: a fence inserted once the task that drew it ends, polled, so nothing here waits on it).
FRAME_JS = """(() => {
  const F = window.__frame = {msgs: [], frames: []};
  const W = window.Worker;
  window.Worker = function (...a) {
    const w = new W(...a);
    w.addEventListener('message', () => F.msgs.push(performance.now()));
    return w;
  };
  window.Worker.prototype = W.prototype;
  let drawing = null;
  const clear = WebGL2RenderingContext.prototype.clear;
  WebGL2RenderingContext.prototype.clear = function (...a) {
    if (drawing === null) {
      const gl = this, frame = drawing = {begun: performance.now(), done: null};
      F.frames.push(frame);
      setTimeout(() => {
        drawing = null;
        const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
        gl.flush();
        const poll = () => {
          if (gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED) {
            frame.done = performance.now(); gl.deleteSync(sync);
          } else { setTimeout(poll, 1); }
        };
        poll();
      }, 0);
    }
    return clear.apply(this, a);
  };
})()"""
# The 3D frame that shows a jog: the first begun after the first worker message that arrived after
# the server's flush that sent the scene's updates (epoch ms), i.e. once they were in the page.
SCENE_JS = """(flushedEpochMs) => {
  const F = window.__frame, at = flushedEpochMs - performance.timeOrigin;
  const msg = F.msgs.find(t => t >= at);
  if (msg === undefined) return null;
  const frame = F.frames.find(f => f.begun >= msg);
  return frame && frame.done !== null ? frame.done : null;
}"""
# Arms a one-shot measurement: t0 at the next pointerdown, t1 once the 640-px microscope <img>
# has a new src and has decoded it.
ARM_JS = """() => {
  const img = [...document.querySelectorAll('img')].find(e => e.naturalWidth === 640);
  window.__jog = {t0: null, t1: null};
  document.addEventListener('pointerdown', () => { window.__jog.t0 = performance.now(); },
                            {once: true, capture: true});
  const obs = new MutationObserver(() => {
    obs.disconnect();
    const im = [...document.querySelectorAll('img')].find(e => e.src === img.src) || img;
    im.decode().catch(() => {}).then(() => { window.__jog.t1 = performance.now(); });
  });
  obs.observe(img, {attributes: true, attributeFilter: ['src']});
  return !!img;
}"""


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--jogs", type=int, default=30, help="jogs to time (default 30)")
    p.add_argument("--pause-s", type=float, default=0.4, help="idle time between jogs (default 0.4)")
    p.add_argument("--main-view", action="store_true", help="with the microscope image as the main view")
    p.add_argument("--query", default="", help="appended to the page's address, e.g. '?fixedDpr=0.5' "
                   "(viser's half-resolution 3D view for a browser without a GPU; default none)")
    add_serve_args(p)
    args = p.parse_args()
    if args.jogs < 2 or not args.pause_s >= 0:
        p.error(f"--jogs {args.jogs} / --pause-s {args.pause_s:g}: at least 2 jogs and a pause ≥ 0 s")
    args.port = 0  # a free one: the benchmark never takes a dashboard's port
    from playwright.sync_api import sync_playwright

    server, dash = start_dashboard(args)
    lat_ms: list[float] = []
    scene_ms: list[float] = []  # pointerdown to the 3D frame that shows the jog, drawn by the GPU process
    server_ms: list[float] = []  # the jog's end to the end of the redraw that shows it (this process)
    jogged_at: list[float] = []
    jogged_epoch: list[float] = []
    input_ms: list[float] = []  # pointerdown to the jog done in the server (page and server clocks: one machine)

    def heard(what: str) -> None:
        if what == "jog":
            jogged_at.append(time.perf_counter())
            jogged_epoch.append(time.time())

    dash.loop.subscribe(heard)
    flushed: list[float] = []  # epoch s at each flush of the dashboard's server
    server_flush = dash.server.flush

    def flush() -> None:
        flushed.append(time.time())
        server_flush()

    dash.server.flush = flush
    shown: list[float] = []  # epoch s at the end of each 3D scene update (its messages queued, not yet sent)
    scene_show = dash.scene3d.show

    def show(*a, **k) -> None:
        scene_show(*a, **k)
        shown.append(time.time())

    dash.scene3d.show = show
    try:
        with sync_playwright() as pw:
            browser, page = open_dashboard(pw, server, dash, args.query, args.main_view, FRAME_JS)
            dash.loop.set_mode("manual")
            buttons = [page.get_by_role("button", name=n) for n in ("θh +", "θh −")]
            for i in range(args.jogs + 2):  # the first two warm up
                time.sleep(args.pause_s)
                if not page.evaluate(ARM_JS):
                    raise SystemExit("jog_latency: no microscope image in the page")
                box = buttons[i % 2].bounding_box()
                published, jogs = dash.published, len(jogged_at)
                page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
                while len(jogged_at) == jogs or dash.published == published:
                    time.sleep(0.001)
                redrawn = time.perf_counter()
                page.wait_for_function("window.__jog.t1 !== null && window.__jog.t0 !== null", timeout=10_000)
                sent = 1e3 * min(t for t in flushed if t >= shown[-1])  # the flush that sent the scene's updates
                page.wait_for_function(SCENE_JS, arg=sent, timeout=10_000)
                t, t0_epoch_ms = page.evaluate("[window.__jog.t1 - window.__jog.t0, "
                                               "performance.timeOrigin + window.__jog.t0]")
                t3d = page.evaluate(SCENE_JS, sent) - page.evaluate("window.__jog.t0")
                if i >= 2:
                    lat_ms.append(float(t))
                    scene_ms.append(float(t3d))
                    server_ms.append(1e3 * (redrawn - jogged_at[-1]))
                    input_ms.append(1e3 * jogged_epoch[-1] - float(t0_epoch_ms))
            browser.close()
    finally:
        dash.close()
        server.stop()
    load1 = os.getloadavg()[0]
    q = statistics.quantiles(lat_ms, n=10)
    print(f"jog click-to-new-frame latency over {len(lat_ms)} jogs: median {statistics.median(lat_ms):.0f} ms, "
          f"p10 {q[0]:.0f} ms, p90 {q[-1]:.0f} ms (load average {load1:.2f}, "
          f"perception {args.perception}, {os.cpu_count()} CPUs)")
    both = [max(a, b) for a, b in zip(lat_ms, scene_ms, strict=True)]
    q3 = statistics.quantiles(scene_ms, n=10)
    print(f"to the 3D view's frame that shows it, drawn: median {statistics.median(scene_ms):.0f} ms, p10 {q3[0]:.0f} ms, "
          f"p90 {q3[-1]:.0f} ms; to both (the later of the two, per jog): median {statistics.median(both):.0f} ms")
    print(f"of which: pointerdown to the jog done in the server {statistics.median(input_ms):.0f} ms, "
          f"the redraw after it {statistics.median(server_ms):.0f} ms (medians); "
          f"{dash.loop.times.summary()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
