#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The world server's benchmark (not a test): CPU per robot per cycle and how late cycles start.

    tools/iwsimd_bench.py [--iwsimd build/bin/iwsimd] [--floor build/bin/iwsimd-floor]
                          [--agents 1,5,20,100] [--cycles-ms 50,10] [--seconds 3] [--repeat 1]
                          [--viewers 0] [--json]

For each agent count N and cycle, iwsimd runs in real time on 127.0.0.1 (loopback only) in the
Ciber-Rato 2008 final lab, with N Ciber-Rato-form robot agents (four IR sensors each) served by this
one process: every Measures is answered by an Actions. The server's own figures (its status line
after a warm-up, and its summary at exit) give CPU time per robot-cycle over the measured part, and
the p50 / p99 of how late each cycle started against its due time.

Right after, in the same run, the same agents drive the floor (bridge/bench/udp_floor.cpp): a
server with iwsimd's sockets, wake-ups, poll, reads and datagram sizes but no world and no XML.
What it costs is the machine's part (the kernel's UDP work and waking up on time); iwsimd's minus
the floor's is iwsimd's own. On a shared VM both move by tens of percent from run to run, which is
why they are measured side by side, and why --repeat R runs each case R times (medians shown).

The real Ciber-Rato server (2.2.7, built from its public source, its message log and window off)
costs 146-156 us of CPU per robot per cycle plus 335-341 us per cycle on this workload and kind of
machine (measured for issue 16); the target is a tenth of that per robot: 10 us, 15 us with a
viewer attached (--viewers 1: each viewer reads every robot's status every cycle). A line per
cycle time splits the cost into a fixed part per cycle and the slope per robot, fitted over the
agent counts, for iwsimd and for the floor.
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import json
import pathlib
import select
import socket
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from iwclient import free_port  # noqa: E402
import iwversion  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
LAB = ROOT / "tests/data/ciberrato-labs/CiberRato2008/Ciber2008_FinalLab.xml"
ROBOT = ('<Robot Name="b{id}" Id="{id}"><IRSensor Id="0" Angle="0"/><IRSensor Id="1" Angle="60"/>'
         '<IRSensor Id="2" Angle="-60"/><IRSensor Id="3" Angle="180"/></Robot>')


def grid_file(n, directory):
    """N start positions on a lattice across the lab (some touch walls, as in a crowded run)."""
    rows = ["<Grid>"]
    for i in range(n):
        rows.append('<Position X="%.2f" Y="%.2f" Dir="0"/>' % (2 + 1.2 * (i % 20), 1 + 1.2 * (i // 20)))
    rows.append("</Grid>")
    path = pathlib.Path(directory) / ("grid%d.xml" % n)
    path.write_text("\n".join(rows) + "\n")
    return path


def drive(cmd, n, directory, status_prefix, viewers=0):
    """Runs a server command with N agents answering every Measures (and `viewers` viewers reading
    every status); its figures over the part after its first status line, and the mean size of
    the Measures it sent."""
    port = free_port()
    p = subprocess.Popen(cmd(port), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert "listening" in p.stderr.readline()
    watchers = []
    for _ in range(viewers):
        v = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        v.sendto(b"<View/>", ("127.0.0.1", port))
        v.settimeout(5)
        assert b'Status="Ok"' in v.recvfrom(4096)[0]
        v.setblocking(False)
        watchers.append(v)
    # All registrations at once: the server takes them at its next cycle (as Ciber-Rato does).
    socks, peers = [], {}
    for i in range(n):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.sendto(ROBOT.format(id=i + 1).encode(), ("127.0.0.1", port))
        socks.append(s)
    for s in socks:
        s.settimeout(5)
        data, peer = s.recvfrom(4096)
        assert b'Status="Ok"' in data, data
        s.setblocking(False)
        peers[s.fileno()] = (s, peer)
    answers, measures_bytes = 0, 0
    while p.poll() is None:
        ready = select.select(socks + watchers, [], [], 0.2)[0]
        for s in ready:
            if s in watchers:
                try:
                    while s.recv(4096):
                        pass
                except BlockingIOError:
                    pass
                continue
            try:
                while True:
                    data = s.recv(4096)
                    if data.startswith(b"<Measures"):
                        s.sendto(b'<Actions LeftMotor="0.05" RightMotor="0.04"/>', peers[s.fileno()][1])
                        answers += 1
                        measures_bytes += len(data)
            except BlockingIOError:
                pass
    out, err = p.communicate()
    end = json.loads(out)
    start = [json.loads(line.split("status ", 1)[1]) for line in err.splitlines()
             if status_prefix + "status {" in line][0]
    robot_cycles = end["robot_cycles"] - start["robot_cycles"]
    for s in socks + watchers:
        s.close()
    return {"cpu_us_per_robot_cycle": (end["cpu_us"] - start["cpu_us"]) / max(1, robot_cycles),
            "late_p50_us": end["period_error_p50_us"], "late_p99_us": end["period_error_p99_us"],
            "answers": answers, "measures_bytes": measures_bytes // max(1, answers)}


def one_run(iwsimd, floor, n, cycle_ms, seconds, directory, viewers=0):
    """iwsimd with N agents, then the floor with the same agents, cycle and datagram size."""
    cycles = max(20, int(seconds * 1000 / cycle_ms))
    warm = max(5, cycles // 10)
    grid = grid_file(n, directory)
    server = drive(lambda port: [iwsimd, "--lab", str(LAB), "--grid", str(grid), "--port", str(port),
                                 "--cycle-ms", str(cycle_ms), "--autostart", "--cycles", str(cycles),
                                 "--status-every", str(warm), "--json", "--no-noise", "--sim-time", "0"],
                   n, directory, "iwsimd: ", viewers)
    base = drive(lambda port: [floor, "--port", str(port), "--cycle-ms", str(cycle_ms), "--cycles",
                               str(cycles), "--status-every", str(warm), "--bytes",
                               str(server["measures_bytes"])],
                 n, directory, "iwsimd-floor: ")
    return {"agents": n, "cycle_ms": cycle_ms, "cycles": cycles,
            "cpu_us_per_robot_cycle": server["cpu_us_per_robot_cycle"],
            "floor_us_per_robot_cycle": base["cpu_us_per_robot_cycle"],
            "late_p50_us": server["late_p50_us"], "late_p99_us": server["late_p99_us"],
            "floor_late_p50_us": base["late_p50_us"], "floor_late_p99_us": base["late_p99_us"],
            "measures_bytes": server["measures_bytes"], "answers": server["answers"]}


def medians(runs):
    """One row of the runs' medians (each figure on its own: a noisy machine's runs)."""
    row = dict(runs[0], repeats=len(runs))
    for key, value in runs[0].items():
        if isinstance(value, (int, float)) and key not in ("agents", "cycle_ms", "cycles"):
            row[key] = statistics.median(r[key] for r in runs)
    return row


def line(xs, ys):
    """Least squares y = a + b x: (a, b)."""
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return my - b * mx, b


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    iwversion.add_version(ap, "iwsimd_bench.py")
    ap.add_argument("--iwsimd", default=str(ROOT / "build/bin/iwsimd"))
    ap.add_argument("--floor", default=str(ROOT / "build/bin/iwsimd-floor"))
    ap.add_argument("--agents", default="1,5,20,100")
    ap.add_argument("--cycles-ms", default="50,10")
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--repeat", type=int, default=1,
                    help="pairs (iwsimd, floor) per case; the figures are their medians")
    ap.add_argument("--viewers", type=int, default=0,
                    help="viewers attached to iwsimd, each reading every robot's status")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for cycle_ms in [int(x) for x in a.cycles_ms.split(",")]:
            for n in [int(x) for x in a.agents.split(",")]:
                r = medians([one_run(a.iwsimd, a.floor, n, cycle_ms, a.seconds, d, a.viewers)
                             for _ in range(max(1, a.repeat))])
                rows.append(r)
                if a.json:
                    print(json.dumps(r))
                else:
                    print("%4d agents  %3d ms cycle  %5d cycles  %7.2f us CPU per robot per cycle"
                          " (floor %6.2f, iwsimd's own %6.2f)  late p50 %5d us  p99 %5d us"
                          " (floor %5d, %5d)"
                          % (n, cycle_ms, r["cycles"], r["cpu_us_per_robot_cycle"],
                             r["floor_us_per_robot_cycle"],
                             r["cpu_us_per_robot_cycle"] - r["floor_us_per_robot_cycle"],
                             r["late_p50_us"], r["late_p99_us"], r["floor_late_p50_us"],
                             r["floor_late_p99_us"]))
                sys.stdout.flush()
            # CPU per cycle = fixed + per_robot * N, by least squares over this cycle's runs: the
            # fixed part is the cycle's own wake-up and bookkeeping, the slope what a robot adds.
            mine = [r for r in rows if r["cycle_ms"] == cycle_ms]
            xs = [r["agents"] for r in mine]
            if len(set(xs)) >= 2:  # a line needs two agent counts
                fit = {"cycle_ms": cycle_ms}
                for key in ("cpu_us_per_robot_cycle", "floor_us_per_robot_cycle"):
                    fixed, slope = line([r["agents"] for r in mine], [r[key] * r["agents"] for r in mine])
                    name = "iwsimd" if key.startswith("cpu") else "floor"
                    fit[name + "_fixed_us_per_cycle"], fit[name + "_us_per_robot_per_cycle"] = fixed, slope
                print(json.dumps(fit) if a.json else
                      "     %3d ms cycle: iwsimd %.1f us fixed per cycle + %.2f us per robot per cycle;"
                      " floor %.1f + %.2f; iwsimd's own %.1f + %.2f"
                      % (cycle_ms, fit["iwsimd_fixed_us_per_cycle"], fit["iwsimd_us_per_robot_per_cycle"],
                         fit["floor_fixed_us_per_cycle"], fit["floor_us_per_robot_per_cycle"],
                         fit["iwsimd_fixed_us_per_cycle"] - fit["floor_fixed_us_per_cycle"],
                         fit["iwsimd_us_per_robot_per_cycle"] - fit["floor_us_per_robot_per_cycle"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
