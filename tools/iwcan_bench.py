#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""iwcan's benchmark (not a test): the power-module gateway's frame-in to motor-command latency
and its sustained frame rate without loss, on python-can's virtual bus and on udp_multicast, each
against python-can's own round trip on the same bus in the same run (the floor).

    tools/iwcan_bench.py [--cycles 400] [--seconds 2] [--rates 1000,4000,8000] [--json]

- latency: lockstep, each joystick frame one control cycle: from the frame's arrival at the
  gateway to the motor command the joystick firmware made from it leaving for iwbridge (median,
  p99). The floor: half a ping-pong between two python-can buses.
- rate: real time, a joystick module sending positions at R frames/s for --seconds; "no loss"
  when the gateway counted every frame (none dropped from its bounded queue).
udp_multicast runs inside a private network namespace (tests/in_netns.sh): the bench runs itself
there for that part.
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import can  # noqa: E402

from iwcan_lib.codec import Codec  # noqa: E402
from iwcan_lib.gateway import Gateway  # noqa: E402
import iwversion  # noqa: E402

ROOT = HERE.parent
WORLD = ROOT / "maps/scenarios/manual_corridor.xml"
BUILD = ROOT / "build/bin"


def tools():
    return {"iwsim": str(BUILD / "iwsim"), "iwbridge": str(BUILD / "iwbridge"),
            "iwfw_serial": str(BUILD / "iwfw-serial")}


def bus(interface, channel):
    return can.Bus(interface=interface, channel=channel)


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def floor(interface, channel, n=2000):
    """python-can's own one-way time on this bus: half a ping-pong, median and p99 (us)."""
    a, b = bus(interface, channel), bus(interface, channel)
    codec = Codec()
    stop = threading.Event()

    def echo():
        while not stop.is_set():
            m = b.recv(timeout=0.1)
            if m is not None and m.arbitration_id == 0x02000000:
                b.send(codec.encode("JsmHeartbeat", Pattern=0x8787878787878787))
    t = threading.Thread(target=echo, daemon=True)
    t.start()
    one_way = []
    for _ in range(n):
        t0 = time.perf_counter()
        a.send(codec.encode("JoystickPosition", X=0, Y=0))
        while True:
            m = a.recv(timeout=1)
            if m is None or m.arbitration_id == 0x03C30F0F:
                break
        one_way.append((time.perf_counter() - t0) / 2 * 1e6)
    stop.set()
    t.join()
    a.shutdown()
    b.shutdown()
    return statistics.median(one_way), pct(one_way, 99)


def latency(interface, channel, cycles):
    codec = Codec()
    gw_bus, jsm = bus(interface, channel), bus(interface, channel)
    with tempfile.TemporaryDirectory() as d:
        g = Gateway(gw_bus, WORLD, lockstep=True, cycles=cycles, workdir=d, tools=tools())

        def run(g):
            for n in range(cycles + 1):
                jsm.send(codec.encode("JoystickPosition", X=(n % 40) - 20, Y=100))
                while not g.stop.is_set():
                    r = jsm.recv(timeout=0.1)
                    if r is not None and r.arbitration_id == 0x1F400100:
                        break
        t0 = time.perf_counter()
        g.run_with(run, join_s=5)
        wall = time.perf_counter() - t0
    gw_bus.shutdown()
    jsm.shutdown()
    lat = [x * 1e6 for x in g.latency_s]
    return {"cycles": cycles, "cycles_per_s": cycles / wall, "latency_p50_us": statistics.median(lat),
            "latency_p99_us": pct(lat, 99)}


def rate(interface, channel, per_s, seconds):
    codec = Codec()
    gw_bus, jsm = bus(interface, channel), bus(interface, channel)
    with tempfile.TemporaryDirectory() as d:
        g = Gateway(gw_bus, WORLD, lockstep=False, workdir=d, tools=tools(), log=open(os.devnull, "w"))
        sent = [0]

        def run(g):
            time.sleep(0.3)
            start = time.perf_counter()
            while time.perf_counter() - start < seconds:
                due = int((time.perf_counter() - start) * per_s)
                while sent[0] < due:
                    jsm.send(codec.encode("JoystickPosition", X=0, Y=50))
                    sent[0] += 1
                time.sleep(0.001)
            time.sleep(0.5)
            g.stop.set()
        s = g.run_with(run)
    gw_bus.shutdown()
    jsm.shutdown()
    return {"rate_per_s": per_s, "sent": sent[0], "counted": s["frames_in"], "dropped": s["queue_dropped"],
            "no_loss": s["frames_in"] == sent[0] and s["queue_dropped"] == 0}


def cases(interface, channel, a):
    out = {"bus": interface}
    out["floor_one_way_p50_us"], out["floor_one_way_p99_us"] = floor(interface, channel)
    out.update(latency(interface, channel, a.cycles))
    out["rates"] = [rate(interface, channel, r, a.seconds) for r in a.rates]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    iwversion.add_version(ap, "iwcan_bench.py")
    ap.add_argument("--cycles", type=int, default=400)
    ap.add_argument("--seconds", type=float, default=2.0)
    ap.add_argument("--rates", default="1000,4000,8000")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--only", choices=("virtual", "udp_multicast"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    a.rates = [int(r) for r in a.rates.split(",")]
    rows = []
    if a.only in (None, "virtual"):
        rows.append(cases("virtual", "bench", a))
    if a.only == "udp_multicast":
        rows.append(cases("udp_multicast", "239.74.163.9", a))
    elif a.only is None:  # the multicast part inside a namespace of its own
        r = subprocess.run(["sh", str(ROOT / "tests/in_netns.sh"), sys.executable, __file__, "--only",
                            "udp_multicast", "--json", "--cycles", str(a.cycles), "--seconds",
                            str(a.seconds), "--rates", ",".join(map(str, a.rates))],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stderr, file=sys.stderr)
            return 1
        rows += [json.loads(line) for line in r.stdout.splitlines() if line.startswith("{")]
    for row in rows:
        if a.json:
            print(json.dumps(row))
            continue
        print("%-14s floor %6.1f us (p99 %6.1f); frame to motor command %7.1f us (p99 %7.1f), %5.0f cycles/s"
              % (row["bus"], row["floor_one_way_p50_us"], row["floor_one_way_p99_us"],
                 row["latency_p50_us"], row["latency_p99_us"], row["cycles_per_s"]))
        for r in row["rates"]:
            print("%-14s %6d frames/s for %.0f s: sent %d, counted %d, dropped %d: %s"
                  % ("", r["rate_per_s"], a.seconds, r["sent"], r["counted"], r["dropped"],
                     "no loss" if r["no_loss"] else "LOSS"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
