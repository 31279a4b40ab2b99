# SPDX-License-Identifier: MIT
"""The viewer's benchmark (not a test): 100 chairs at a 50 ms cycle in iwsimd at real time, drawn
by tools/viewer in headless Chromium, and the world server's cycle measured without viewers, with
one page, and with 10 pages plus a stalled WebSocket client that never reads, in the same run.

    .venv/bin/python tools/viewer_bench.py [--chairs 100] [--seconds 8] [--pages 10]

Prints, per phase: iwsimd's CPU per cycle and how late its real-time cycles started (its own
p50/p99), the cycle period as a plain viewer process sees it, each page's frames per second
(requestAnimationFrame) and the frames it received from the viewer server per second."""
import argparse
import json
import os
import re
import socket
import subprocess
import sys
import signal
import tempfile
import threading
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import project_env  # noqa: F401,E402  (first: the project's venv, whatever python3 started this)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.path.join(ROOT, "build", "bin")
NICE = []  # e.g. ["nice", "-n", "-10"]: iwsimd ahead of the browsers for the CPU
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"]


def free_port(kind=socket.SOCK_DGRAM):
    s = socket.socket(socket.AF_INET, kind)
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def world(dirname, chairs):
    """An empty 60 m lab and a scenario of `chairs` joystick chairs driving in circles."""
    side = int(chairs ** 0.5 + 0.999)
    size = side * 5 + 5
    lab = os.path.join(dirname, "lab.xml")
    with open(lab, "w") as f:
        f.write('<Lab Name="bench" Width="%d" Height="%d"><Wall Height="1"><Corner X="1" Y="1"/><Corner X="2" Y="1"/>'
                '<Corner X="2" Y="2"/><Corner X="1" Y="2"/></Wall></Lab>\n' % (size, size))
    robots, sticks = [], []
    for k in range(chairs):
        x, y = 5 + 5 * (k % side), 5 + 5 * (k // side)
        robots.append('<Robot Name="c%d" Id="%d" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" '
                      'AccelerationCurve="0.2" X="%d" Y="%d" DIR="%d" Firmware="joystick">'
                      '<IRSensor Id="0" X="0.72" Y="0" Angle="0" Cone="60" Model="srf08"/>'
                      '<IRSensor Id="1" X="0" Y="0.28" Angle="90" Cone="60" Model="srf08"/>'
                      '<IRSensor Id="2" X="0" Y="-0.28" Angle="-90" Cone="60" Model="srf08"/>'
                      '<IRSensor Id="3" X="-0.2" Y="0" Angle="180" Cone="60" Model="srf08"/></Robot>' % (k, k + 1, x, y, (37 * k) % 360))
        sticks.append('<Joystick Robot="%d" Time="0" X="0.5" Y="0.6"/>' % (k + 1))
    sc = os.path.join(dirname, "bench.xml")
    with open(sc, "w") as f:
        f.write('<Scenario Name="viewer_bench" Map="lab.xml" Seed="1" Noise="On" TimeLimit="100000" CycleTime="50">\n%s\n%s\n</Scenario>\n'
                % ("\n".join(robots), "\n".join(sticks)))
    return sc


def iwsimd(scenario, port):
    p = subprocess.Popen(NICE + [os.path.join(BUILD, "iwsimd"), "--scenario", scenario, "--port", str(port), "--realtime",
                          "--autostart", "--json"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    time.sleep(0.3)
    return p, port


def summary(p):
    """iwsimd's own figures over its whole run (SIGTERM ends it with its summary)."""
    p.send_signal(signal.SIGTERM)
    out, _ = p.communicate(timeout=120)
    s = json.loads(out)
    return {"cpu_ms_per_cycle": s["cpu_us"] / 1000 / max(1, s["cycles"]), "viewers_gone": s["viewers_gone"],
            "p50_ms": s["period_error_p50_us"] / 1000, "p99_ms": s["period_error_p99_us"] / 1000}


class CycleWatch(threading.Thread):
    """A plain <View/> on the server, timing when each cycle's first status arrives: the world's
    cycle period as the outside sees it, measured only inside a window."""

    def __init__(self, port):
        super().__init__(daemon=True)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.settimeout(0.5)
        self.sock.sendto(b"<View/>", ("127.0.0.1", port))
        self.last_time, self.last_at, self.intervals, self.window, self.done = None, None, [], False, False
        self.start()

    def run(self):
        while not self.done:
            try:
                data = self.sock.recv(65536)
            except socket.timeout:
                continue
            m = re.search(rb' Time="(\d+)"', data)
            if not m or m.group(1) == self.last_time:
                continue
            now = time.monotonic()
            if self.window and self.last_at is not None:
                self.intervals.append(now - self.last_at)
            self.last_time, self.last_at = m.group(1), now

    def measure(self, seconds, during=None):
        self.intervals, self.window = [], True
        out = during() if during else time.sleep(seconds)
        self.window = False
        iv = sorted(self.intervals)
        pick = lambda q: iv[min(len(iv) - 1, int(q * len(iv)))] * 1000 if iv else float("nan")
        return out, {"cycles": len(iv), "p50_ms": pick(0.5), "p99_ms": pick(0.99), "max_ms": iv[-1] * 1000 if iv else float("nan")}


def start_viewer(port):
    p = subprocess.Popen([sys.executable, os.path.join(HERE, "viewer.py"), "--server", "127.0.0.1:%d" % port,
                          "--http", "127.0.0.1:0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url = re.match(r"tools/viewer: (\S+)", p.stdout.readline()).group(1)
    return p, url


def stalled_client(url):
    """A WebSocket client that upgrades and then never reads: the server's sends to it back up.
    Returns the socket (close it to end)."""
    host = url.split("//")[1].rstrip("/")
    h, port = host.split(":")
    s = socket.create_connection((h, int(port)))
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.sendall(("GET /ws HTTP/1.1\r\nHost: %s\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\nOrigin: http://%s\r\n\r\n"
               % (host, host)).encode())
    return s


def sample_pages(ps, seconds):
    starts = [(pg.evaluate("iwsimViewer.world.version"), time.monotonic()) for pg in ps]
    time.sleep(seconds)
    out = []
    for pg, (v0, t0) in zip(ps, starts):
        v1, t1 = pg.evaluate("iwsimViewer.world.version"), time.monotonic()
        cam = pg.evaluate("iwsimViewer.camera3d()")
        out.append({"fps": round(pg.evaluate("iwsimViewer.fps"), 1), "frames_in_per_s": round((v1 - v0) / (t1 - t0), 1),
                    "pixel_ratio": round(cam["pixelRatio"], 2) if cam else None})
    return out


def phase(browser, sc, seconds, pages=0, view="2d", stalled=False, control=False):
    """The viewer and its pages come first (the viewer registers once the server is up), so that
    the server's own figures cover the measurement, not the pages' loading."""
    port = free_port()
    v = url = stall = None
    ps = []
    if pages:
        v, url = start_viewer(port)
        if stalled:
            stall = stalled_client(url)
        ps = [browser.new_page(viewport={"width": 1280, "height": 720}) for _ in range(pages)]
        for pg in ps:
            pg.goto(url + "?view=%s&camera=free" % view)
            pg.wait_for_function("window.iwsimViewer !== undefined", timeout=60000)
    p, _ = iwsimd(sc, port)
    watch = CycleWatch(port)
    for pg in ps:
        pg.wait_for_function("iwsimViewer.world.robots.size > 0", timeout=60000)
    # control: a second world with no viewer at all, at the same time (what the load alone does)
    other = iwsimd(sc, free_port())[0] if control else None
    time.sleep(1.0)
    sampled, cycle = watch.measure(seconds, (lambda: sample_pages(ps, seconds)) if ps else None)
    status = json.loads(urllib.request.urlopen(url + "status").read()) if url else None
    server = summary(p)
    alone = summary(other) if other else None
    for pg in ps:
        pg.close()
    if stall:
        stall.close()
    if v:
        v.terminate()
        v.wait()
    watch.done = True
    return {"server": server, "cycle": cycle, "pages": sampled or [], "status": status, "control": alone}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--chairs", type=int, default=100)
    ap.add_argument("--seconds", type=float, default=8.0)
    ap.add_argument("--pages", type=int, default=10)
    a = ap.parse_args()
    from playwright.sync_api import sync_playwright
    with tempfile.TemporaryDirectory() as d, sync_playwright() as pw:
        sc = world(d, a.chairs)
        browser = pw.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS)
        results = {
            "no viewer": phase(browser, sc, a.seconds),
            "1 page, 2d": phase(browser, sc, a.seconds, 1, "2d"),
            "1 page, 3d": phase(browser, sc, a.seconds, 1, "3d"),
            "%d pages (2d)" % a.pages: phase(browser, sc, a.seconds, a.pages, "2d", control=True),
            "%d pages (2d) + a stalled client" % a.pages: phase(browser, sc, a.seconds, a.pages, "2d", stalled=True,
                                                               control=True),
        }
        browser.close()
    print("viewer benchmark: %d chairs, 50 ms cycle, %.0f s measured per phase, headless Chromium (SwiftShader)"
          % (a.chairs, a.seconds))
    print("| phase | iwsimd CPU ms/cycle | iwsimd's lateness p50 / p99 ms | period seen by a viewer p50 / p99 / max ms | pages: fps (frames received/s) |")
    print("| --- | --- | --- | --- | --- |")
    for name, r in results.items():
        pg = ", ".join("%g (%g)%s" % (x["fps"], x["frames_in_per_s"], ", at %g resolution" % x["pixel_ratio"]
                                      if x["pixel_ratio"] not in (None, 1) else "") for x in r["pages"]) or "-"
        c = r["cycle"]
        print("| %s | %.2f | %.2f / %.2f | %.1f / %.1f / %.1f | %s |" % (
            name, r["server"]["cpu_ms_per_cycle"], r["server"]["p50_ms"], r["server"]["p99_ms"], c["p50_ms"],
            c["p99_ms"], c["max_ms"], pg))
    for name, r in results.items():
        if r["control"]:
            print("%s: a second world with no viewer, at the same time: lateness p50 / p99 %.2f / %.2f ms"
                  % (name, r["control"]["p50_ms"], r["control"]["p99_ms"]))
    for name, r in results.items():
        if r["status"]:
            print("%s: the viewer server made %d frames; %d were replaced before a slow page took them"
                  % (name, r["status"]["frames_made"], r["status"]["frames_dropped"]))


if __name__ == "__main__":
    main()
