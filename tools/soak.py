#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A soak run of the world server (not a test): iwsimd in real time with many robot agents, viewers
joining and leaving, bodies added and removed, and one hostile agent, for as long as asked. The
server's resident memory and how late its cycles start are sampled throughout; a server that
grows, stalls or dies shows here.

    tools/soak.py [--iwsimd build/bin/iwsimd] [--minutes 60 | --seconds S] [--agents 100]
                  [--cycle-ms 50] [--sample-s 10] [--seed 1] [--json]

Everything runs on 127.0.0.1 (loopback only). The hostile agent, every cycle or so: malformed XML,
datagrams over 1023 bytes, floods past the per-cycle budget, NaN and far Actions, registrations
with absurd bodies, spoofed Actions to other agents' ports, and robots it registers and then
abandons (the server drops them after --vanish-ms). Viewers come every few seconds, ask for the
lab and the grid, add a box, remove it later, and leave without a word (the server notices when
its datagrams are refused). The exit status is 0 when the server ran to the end and answered
every registration and viewer; the figures are printed either way.
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import collections
import json
import pathlib
import queue
import random
import select
import socket
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from iwclient import free_port  # noqa: E402
from iwsimd_bench import LAB, ROBOT, grid_file  # noqa: E402
import iwversion  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]

HOSTILE = [
    b"<Actions LeftMotor=",
    b"<Actions>" + b" " * 2000 + b"</Actions>",
    b'<Actions LeftMotor="nan" RightMotor="0.1"/>',
    b'<Actions X="1e308" Y="1" DIR="0"/>',
    b"\x00\xff" * 40,
    b'<Robot Id="1" Width="1" Width="2"/>',
    b"<Hello/>",
]
HOSTILE_REGISTRATIONS = [
    '<Robot Name="w" Width="1e308"/>',
    '<Robot Name="s"><IRSensor Id="0" X="1e308"/></Robot>',
    '<Robot Name="r"><IRSensor Id="0" MaxRange="1e300"/></Robot>',
    "<Robot",
]


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


class Soak:
    def __init__(self, args, port):
        self.args, self.port = args, port
        self.server = ("127.0.0.1", port)
        self.rng = random.Random(args.seed)
        self.agents = {}      # fd -> (socket, peer)
        self.viewers = []     # (socket, peer, body id or None, leave time)
        self.hostile = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.hostile.setblocking(False)
        self.counts = {"answers": 0, "viewers_joined": 0, "viewers_left": 0, "bodies_added": 0,
                       "bodies_removed": 0, "labs": 0, "hostile_datagrams": 0,
                       "hostile_registrations": 0, "abandoned_robots": 0, "unanswered": 0}

    def register(self, xml, timeout=5.0, hostile=False):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.settimeout(timeout)
        s.sendto(xml.encode(), self.server)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                data, peer = s.recvfrom(65536)
            except socket.timeout:
                break
            if data.startswith(b"<Reply"):
                return s, peer, b'Status="Ok"' in data
        if not hostile:  # a malformed registration gets no answer, as on Ciber-Rato
            self.counts["unanswered"] += 1
        return s, None, False

    def start_agents(self):
        """Every registration at once (the server answers them all at its next cycle), so no agent
        waits unanswered for the others and vanishes."""
        socks = []
        for i in range(self.args.agents):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            s.sendto(ROBOT.format(id=i + 1).encode(), self.server)
            socks.append(s)
        for i, s in enumerate(socks):
            s.settimeout(10)
            while True:
                data, peer = s.recvfrom(65536)
                if data.startswith(b"<Reply"):
                    break
            assert b'Status="Ok"' in data, "agent %d was refused: %r" % (i + 1, data[:200])
            s.setblocking(False)
            self.agents[s.fileno()] = (s, peer)

    def serve_agents(self, wait):
        socks = [s for s, _ in self.agents.values()] + [v[0] for v in self.viewers]
        for s in select.select(socks, [], [], wait)[0]:
            entry = self.agents.get(s.fileno())
            try:
                while True:
                    data = s.recv(65536)
                    if entry and data.startswith(b"<Measures"):
                        left, right = self.rng.uniform(-0.05, 0.15), self.rng.uniform(-0.05, 0.15)
                        s.sendto(b'<Actions LeftMotor="%.3f" RightMotor="%.3f"/>' % (left, right), entry[1])
                        self.counts["answers"] += 1
                    elif not entry and data.startswith(b"<BodyAdded"):
                        for k, v in enumerate(self.viewers):
                            if v[0] is s:
                                body = int(data.split(b'Id="')[1].split(b'"')[0])
                                self.viewers[k] = (v[0], v[1], body, v[3])
                                self.counts["bodies_added"] += 1
                    elif not entry and (data.startswith(b"<Lab") or data.startswith(b"<LabRefused")):
                        self.counts["labs"] += 1
            except (BlockingIOError, ConnectionRefusedError):
                pass

    def viewer_comes(self, now):
        s, peer, ok = self.register("<View/>")
        if not ok:
            return
        s.setblocking(False)
        s.sendto(b"<LabReq/>", peer)
        s.sendto(b"<GridReq/>", peer)
        x, y = self.rng.uniform(2, 26), self.rng.uniform(2, 12)
        s.sendto(b'<AddBody><Robot Name="box" Width="0.4" Height="0.4" X="%.2f" Y="%.2f" DIR="0"/></AddBody>'
                 % (x, y), peer)
        self.viewers.append((s, peer, None, now + self.rng.uniform(2, 8)))
        self.counts["viewers_joined"] += 1

    def viewers_go(self, now):
        for v in [v for v in self.viewers if v[3] <= now]:
            s, peer, body, _ = v
            if body is not None:
                s.sendto(b'<Robot Id="%d" Removed="Yes"/>' % body, peer)
                self.counts["bodies_removed"] += 1
            s.close()  # gone without a word
            self.viewers.remove(v)
            self.counts["viewers_left"] += 1

    def be_hostile(self):
        peers = [peer for _, peer in self.agents.values()]
        for _ in range(20):
            data = self.rng.choice(HOSTILE)
            target = self.rng.choice(peers) if peers and self.rng.random() < 0.5 else self.server
            try:
                self.hostile.sendto(data, target)
                self.counts["hostile_datagrams"] += 1
            except OSError:
                pass
        s, peer, ok = self.register(self.rng.choice(HOSTILE_REGISTRATIONS), timeout=0.3, hostile=True)
        self.counts["hostile_registrations"] += 1
        s.close()
        if self.rng.random() < 0.2:  # a robot registered and then abandoned
            s, peer, ok = self.register('<Robot Name="gone"/>', timeout=1.0, hostile=True)
            self.counts["abandoned_robots"] += int(ok)
            s.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    iwversion.add_version(ap, "soak.py")
    ap.add_argument("--iwsimd", default=str(ROOT / "build/bin/iwsimd"))
    ap.add_argument("--minutes", type=float, default=60)
    ap.add_argument("--seconds", type=float, help="instead of --minutes")
    ap.add_argument("--agents", type=int, default=100)
    ap.add_argument("--cycle-ms", type=int, default=50)
    ap.add_argument("--sample-s", type=float, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    seconds = args.seconds if args.seconds is not None else args.minutes * 60
    if not (0 < seconds <= 7 * 86400 and 1 <= args.agents <= 200 and 1 <= args.cycle_ms <= 10000):
        ap.error("--seconds in ]0, a week], --agents in [1, 200], --cycle-ms in [1, 10000]")
    with tempfile.TemporaryDirectory() as tmp:
        grid = grid_file(args.agents + 20, tmp)  # room for the robots the hostile agent abandons
        port = free_port()
        every = max(1, int(1000 / args.cycle_ms))
        p = subprocess.Popen([args.iwsimd, "--lab", str(LAB), "--grid", str(grid), "--port", str(port),
                              "--cycle-ms", str(args.cycle_ms), "--autostart", "--sim-time", "0",
                              "--vanish-ms", "2000", "--status-every", str(every), "--json"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        assert "listening" in p.stderr.readline()
        soak = Soak(args, port)
        soak.start_agents()
        samples, statuses = [], []
        t0 = time.monotonic()
        next_sample = next_viewer = next_hostile = t0
        lines = queue.Queue()  # the server's stderr, read by a thread of its own
        tail = collections.deque(maxlen=50)  # its last lines, shown if the run fails

        def read_stderr():
            for line in p.stderr:
                lines.put(line)

        reader = threading.Thread(target=read_stderr, daemon=True)
        reader.start()
        while time.monotonic() - t0 < seconds and p.poll() is None:
            now = time.monotonic()
            soak.serve_agents(0.01)
            if now >= next_viewer:
                soak.viewer_comes(now)
                next_viewer = now + soak.rng.uniform(1, 5)
            soak.viewers_go(now)
            if now >= next_hostile:
                soak.be_hostile()
                next_hostile = now + 0.5
            while not lines.empty():
                line = lines.get_nowait()
                tail.append(line)
                if "iwsimd: status {" in line:
                    statuses.append(json.loads(line.split("status ", 1)[1]))
                    del statuses[:-2]  # only the newest is sampled
            if now >= next_sample:
                s = statuses[-1] if statuses else {}
                samples.append({"t_s": round(now - t0, 1), "rss_kb": rss_kb(p.pid),
                                "cycles": s.get("cycles"), "robots": s.get("robots"), "agents": s.get("agents"),
                                "late_p50_us": s.get("period_error_p50_us"),
                                "late_p99_us": s.get("period_error_p99_us")})
                if not args.json:
                    print(json.dumps(samples[-1]), flush=True)
                next_sample = now + args.sample_s
        alive = p.poll() is None
        p.send_signal(15)
        out = p.stdout.read()
        p.wait(timeout=30)
        reader.join(timeout=5)
        summary = json.loads(out) if out.strip() else {}
    rss = [s["rss_kb"] for s in samples]
    warm = rss[len(rss) // 10:] or rss
    report = {"seconds": round(time.monotonic() - t0, 1), "agents": args.agents,
              "cycle_ms": args.cycle_ms, "server_alive": alive, "client": soak.counts,
              "rss_kb_first": rss[0] if rss else None, "rss_kb_after_warmup": warm[0] if warm else None,
              "rss_kb_max": max(rss) if rss else None, "rss_kb_last": rss[-1] if rss else None,
              "server": summary, "samples": samples}
    print(json.dumps(report) if args.json else json.dumps({k: v for k, v in report.items() if k != "samples"}, indent=1))
    ok = alive and summary and soak.counts["unanswered"] == 0
    if not ok:
        while not lines.empty():
            tail.append(lines.get_nowait())
        sys.stderr.write("".join(tail))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
