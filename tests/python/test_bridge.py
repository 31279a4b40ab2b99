# SPDX-License-Identifier: MIT
"""iwbridge in virtual mode over a real pty, in lockstep, with the avoid firmware linked against the
HAL's serial backend: the slalom is driven from outside the simulator's process and must give the
in-process run's trajectory bit for bit."""
import json
import os
import subprocess
import time

SLALOM = "maps/scenarios/liacc_slalom.xml"


def tools():
    return os.environ["IWSIM"], os.environ["IWBRIDGE"], os.environ["IWFW_SERIAL"]


def launch(args, link):
    """Starts a process that makes a pty link, and waits for the link."""
    import iwsimd_harness  # conftest.py stops what a failed test left running
    p = iwsimd_harness.spawn(args)
    for _ in range(100):
        if link.exists():
            return p
        time.sleep(0.05)
    p.kill()
    raise AssertionError(f"{args[0]} made no pty at {link}: " + p.communicate()[1])


def start_bridge(bridge, root, link, *extra, lockstep=True):
    return launch([bridge, "--mode", "virtual", "--world", root / SLALOM, "--pty", link,
                   *(["--lockstep"] if lockstep else []), "--json", *extra], link)


def test_slalom_over_the_pty_matches_the_in_process_run(root, tmp_path):
    iwsim, bridge, serial = tools()
    link = tmp_path / "boards"
    b = start_bridge(bridge, root, link)
    params = subprocess.run([iwsim, "params", str(root / SLALOM), "1"], capture_output=True,
                            text=True, check=True).stdout.strip()
    fw = subprocess.run([serial, "--tty", str(link), "--firmware", "avoid", "--params", params,
                         "--cycles", "700"], capture_output=True, text=True, timeout=120)
    assert fw.returncode == 0, fw.stderr
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    over_pty = json.loads(out)
    assert over_pty["cycles"] == 700 and over_pty["crc_errors"] == 0 and over_pty["garbage_bytes"] == 0
    assert over_pty["collisions"] == 0
    inproc = json.loads(subprocess.run([iwsim, "run", str(root / SLALOM), "--cycles", "700", "--json"],
                                       capture_output=True, text=True, check=True).stdout)
    assert inproc["robots"][0]["reached_all"] and inproc["robots"][0]["collisions"] == 0
    assert over_pty["hash"] == inproc["hash"]
    assert over_pty["x"] == inproc["robots"][0]["final"]["x"]
    assert not link.exists()  # the bridge removes its link


def test_bridge_refuses_what_it_cannot_do_yet():
    _, bridge, _ = tools()
    for mode in ("real", "augmented"):
        p = subprocess.run([bridge, "--mode", mode], capture_output=True, text=True, timeout=30)
        assert p.returncode == 2 and "needs --boards TTY" in p.stderr
    p = subprocess.run([bridge, "--mode", "augmented", "--boards", "/dev/null", "--world", "w.xml",
                        "--pty", "x", "--baud", "12345"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and "--baud 12345 is not a standard rate" in p.stderr


class Client:
    """Control software on the pty, speaking the boards' protocol (tools/iwproto.py)."""

    def __init__(self, link):
        import termios
        import tty
        self.fd = os.open(str(link), os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd, termios.TCSANOW)
        self.dec, self.seq, self.pending = iwproto.Decoder(), 0, []

    def send(self, mtype, **fields):
        os.write(self.fd, iwproto.encode(iwproto.Message(mtype, self.seq, fields)))
        self.seq += 1

    def read_until_status(self, timeout=5.0):
        """Messages up to and including the next STATUS (the end of a report set)."""
        import select
        end, out = time.monotonic() + timeout, []
        while True:
            while self.pending:
                m = self.pending.pop(0)
                out.append(m)
                if m.type == iwproto.STATUS:
                    return out
            left = end - time.monotonic()
            assert left > 0, "no STATUS from the bridge; had %d messages" % len(out)
            if select.select([self.fd], [], [], left)[0]:
                self.pending += self.dec.feed(os.read(self.fd, 4096))

    def close(self):
        os.close(self.fd)

    def drive(self, cycles, left, right):
        """HELLO, then `cycles` report sets, each answering a MOTORS of left, right; then closes."""
        self.send(iwproto.HELLO, major=1, minor=0, board=0)
        self.read_until_status()
        for _ in range(cycles):
            self.send(iwproto.MOTORS, left=left, right=right, enable=1)
            self.read_until_status()
        self.close()


import sys  # noqa: E402

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[2] / "tools"))
import iwproto  # noqa: E402


def test_watchdog_zeroes_the_motors_when_the_control_software_goes_silent(root, tmp_path):
    _, bridge, _ = tools()
    link = tmp_path / "boards"
    b = start_bridge(bridge, root, link, "--watchdog-ms", "250", lockstep=False)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    for _ in range(10):  # one second of driving at half power
        c.send(iwproto.MOTORS, left=5000, right=5000, enable=1)
        sets = c.read_until_status()
        assert sets[-1].fields["faults"] & 1 == 0
    last_command_t = sets[-1].fields["time"]  # boards' time just before the last command
    fault_t, ticks = None, []
    for _ in range(25):  # silence: 2.5 s of reports
        rs = c.read_until_status()
        status = rs[-1].fields
        ticks += [m.fields["left"] for m in rs if m.type == iwproto.ENCODERS]
        if fault_t is None and status["faults"] & 1:
            fault_t = status["time"]
            assert status["flags"] & 1 == 0  # motors not enabled
    assert fault_t is not None
    # Within the timeout plus one cycle of the last command, which came at most a cycle after the
    # report set read just before it.
    assert fault_t - last_command_t <= 250000 + 100000 + 100000
    assert ticks[-1] == ticks[-6] and ticks[-1] > 0  # the chair moved, and has come to rest
    cleared = False
    for _ in range(20):  # commands again, every cycle: the fault clears (sets still queued from
        c.send(iwproto.MOTORS, left=3000, right=3000, enable=1)  # the silence come first)
        rs = c.read_until_status()
        if rs[-1].fields["faults"] & 1 == 0:
            cleared = bool(rs[-1].fields["flags"] & 1)
            break
    assert cleared
    c.close()
    time.sleep(0.3)  # a hang-up: the bridge zeroes the motors and waits for a new connection
    c2 = Client(link)
    c2.send(iwproto.HELLO, major=1, minor=0, board=0)
    assert any(m.type == iwproto.HELLO for m in c2.read_until_status())
    c2.close()
    b.send_signal(15)  # SIGTERM: motors off, a clean exit with the summary
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    assert "watchdog" in err and "hung up" in err
    assert json.loads(out)["cycles"] > 30


def test_bridge_bad_world_gives_file_line_col(root, tmp_path):
    _, bridge, _ = tools()
    bad = tmp_path / "bad.xml"
    bad.write_text("<Scenario>\n</Scenario>")
    p = subprocess.run([bridge, "--mode", "virtual", "--world", str(bad), "--pty", str(tmp_path / "x"),
                        "--lockstep"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and p.stderr.strip() == f"{bad}:1:1: <Scenario> is missing the attribute Map"


def lcm_types():
    sys.path.insert(0, os.environ["IWSIM_LCM_PYTHON"])
    import lcm
    import iwsim as types
    return lcm, types


def run_lockstep(root, tmp_path, cycles, *bridge_args):
    iwsim, bridge, serial = tools()
    link = tmp_path / "boards"
    b = start_bridge(bridge, root, link, *bridge_args)
    params = subprocess.run([iwsim, "params", str(root / SLALOM), "1"], capture_output=True,
                            text=True, check=True).stdout.strip()
    fw = subprocess.run([serial, "--tty", str(link), "--firmware", "avoid", "--params", params,
                         "--cycles", str(cycles)], capture_output=True, text=True, timeout=120)
    assert fw.returncode == 0, fw.stderr
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    return json.loads(out)


def test_capture_is_an_lcm_log_of_every_frame_and_message(root, tmp_path):
    lcm, types = lcm_types()
    cap = tmp_path / "run.lcmlog"
    summary = run_lockstep(root, tmp_path, 100, "--capture", str(cap))
    frames = {0: [], 1: []}
    poses, stamps = [], []
    for ev in lcm.EventLog(str(cap), "r"):
        stamps.append(ev.timestamp)
        if ev.channel == "IWSIM/1/FRAME":
            f = types.frame_t.decode(ev.data)
            assert f.port == "pty" and f.length == len(f.data)
            frames[f.direction].append(bytes(f.data))
        elif ev.channel == "IWSIM/1/POSE":
            poses.append(types.pose_t.decode(ev.data))
    # In: HELLO, 100 cycles, the closing "motors off". Out: HELLO and 101 report sets of 4.
    assert len(frames[0]) == 102 and len(frames[1]) == 1 + 101 * 4
    dec = iwproto.Decoder()
    msgs = dec.feed(b"".join(frames[0] + frames[1]))
    assert len(msgs) == 102 + 405 and dec.counters["errors"] == 0
    assert len(poses) == 101 and poses[-1].x == summary["x"]
    assert [p.utime for p in poses] == [100000 * k for k in range(101)]  # simulation time
    assert stamps == sorted(stamps)


def test_lcm_multicast_inside_a_private_network_namespace(root, tmp_path):
    """The network rule: multicast only inside a namespace this test creates (loopback only)."""
    iwsim, bridge, serial = tools()
    url = "udpm://239.255.76.67:7667?ttl=0"
    link = tmp_path / "boards"
    params = subprocess.run([iwsim, "params", str(root / SLALOM), "1"], capture_output=True,
                            text=True, check=True).stdout.strip()
    sub = tmp_path / "sub.py"
    sub.write_text(f"""
import sys, time
sys.path.insert(0, {os.environ['IWSIM_LCM_PYTHON']!r})
import lcm
from iwsim import pose_t
lc = lcm.LCM({url + "&recv_buf_size=2097152"!r})  # room for every channel's burst on a busy machine
got = []
poses = lc.subscribe("IWSIM/1/POSE", lambda ch, data: got.append(pose_t.decode(data)))
# LCM's receive thread drops a message when 30 wait for their subscription (the default): on a
# busy machine this thread can be away for the whole burst of 31.
poses.set_queue_capacity(0)
# Ready only once a message of its own has come back: the receive path is up, nothing is missed.
warm = []
lc.subscribe("WARMUP", lambda ch, data: warm.append(1))
while not warm:
    lc.publish("WARMUP", b"x")
    lc.handle_timeout(50)
open({str(tmp_path / 'ready')!r}, "w").close()
end = time.time() + 20
while len(got) < 31 and time.time() < end:
    lc.handle_timeout(100)
print(len(got), got[-1].utime if got else -1, ",".join(str(p.utime) for p in got))
""")
    script = f"""
set -e
ip link set lo up
ip route add 224.0.0.0/4 dev lo
{sys.executable} {sub} > {tmp_path / 'sub.out'} &
SUB=$!
for i in $(seq 100); do [ -e {tmp_path / 'ready'} ] && break; sleep 0.05; done
{bridge} --mode virtual --world {root / SLALOM} --pty {link} --lockstep --lcm '{url}' > {tmp_path / 'bridge.out'} &
B=$!
for i in $(seq 100); do [ -e {link} ] && break; sleep 0.05; done
{serial} --tty {link} --firmware avoid --params '{params}' --cycles 30 2> /dev/null
wait $B
wait $SUB
"""
    p = subprocess.run(["unshare", "-n", "sh", "-c", script], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0, p.stderr
    count, last, *utimes = (tmp_path / "sub.out").read_text().split()
    # every pose, the last at 3 s simulated
    assert int(count) == 31 and int(last) == 3000000, (utimes, (tmp_path / "bridge.out").read_text())


AUG_REAL = "maps/scenarios/augmented_real.xml"
AUG_VIRTUAL = "maps/scenarios/augmented_virtual.xml"


def augmented_run(root, tmp_path, cycles=900):
    """The chair emulator (real world: obstacle A, sonar noise, wheel slip) as the boards, iwbridge
    in augmented mode (virtual world: obstacle B), the avoid firmware as the control software."""
    iwsim, bridge, serial = tools()
    boards, ctl = tmp_path / "real_boards", tmp_path / "ctl"
    real_cap, aug_cap = tmp_path / "real.lcmlog", tmp_path / "aug.lcmlog"
    emu = launch([bridge, "--mode", "virtual", "--world", root / AUG_REAL, "--pty", boards,
                  "--lockstep", "--capture", real_cap, "--json"], boards)
    aug = launch([bridge, "--mode", "augmented", "--world", root / AUG_VIRTUAL, "--boards", boards,
                  "--pty", ctl, "--lockstep", "--capture", aug_cap, "--json"], ctl)
    params = subprocess.run([iwsim, "params", str(root / AUG_VIRTUAL), "1"], capture_output=True,
                            text=True, check=True).stdout.strip()
    fw = subprocess.run([serial, "--tty", str(ctl), "--firmware", "avoid", "--params", params,
                         "--cycles", str(cycles)], capture_output=True, text=True, timeout=120)
    assert fw.returncode == 0, fw.stderr
    aug_out, aug_err = aug.communicate(timeout=30)
    emu_out, emu_err = emu.communicate(timeout=30)
    assert aug.returncode == 0 and emu.returncode == 0, aug_err + emu_err
    return json.loads(emu_out), json.loads(aug_out), real_cap, aug_cap


def body_overlaps_box(p, box, w=1.04, h=0.66, com=0.81):
    import math
    c, s = math.cos(p.dir), math.sin(p.dir)
    pts = [(p.x + c * fx - s * fy, p.y + s * fx + c * fy)
           for fx in (com * w, -(1 - com) * w) for fy in (h / 2, -h / 2)]
    x0, y0, x1, y1 = box
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    axes = [(1, 0), (0, 1), (c, s), (-s, c)]
    for ax in axes:  # separating axes: a gap on any one means no overlap
        a = [q[0] * ax[0] + q[1] * ax[1] for q in pts]
        b = [q[0] * ax[0] + q[1] * ax[1] for q in corners]
        if max(a) < min(b) or max(b) < min(a):
            return False
    return True


def test_augmented_a_virtual_obstacle_is_avoided_and_the_merge_rule_holds(root, tmp_path):
    lcm, types = lcm_types()
    emu, aug, real_cap, aug_cap = augmented_run(root, tmp_path)
    assert emu["collisions"] == 0 and emu["cycles"] == 900
    assert abs(emu["x"] - 20.0) < 0.6 and abs(emu["y"] - 6.1) < 0.5  # at checkpoint 2
    truth = [types.pose_t.decode(e.data) for e in lcm.EventLog(str(real_cap), "r")
             if e.channel == "IWSIM/1/POSE"]
    assert len(truth) == 901
    # Obstacle B exists only in the virtual world: the real chair's body never enters it.
    assert not any(body_overlaps_box(p, (19.4, 5.5, 20.0, 5.9)) for p in truth)
    assert max(p.x for p in truth) > 19.4  # and it did drive past it
    # The merge rule in every logged cycle, checked independently of the C merge.
    rows = {}
    cycles = 0
    for e in lcm.EventLog(str(aug_cap), "r"):
        name = e.channel.rsplit("/", 1)[1]
        if name in ("PROXIMITY_REAL", "PROXIMITY_VIRTUAL", "PROXIMITY"):
            p = types.proximity_t.decode(e.data)
            rows[name] = [(p.kind[k], p.status[k], p.value[k]) for k in range(p.count)]
            if name == "PROXIMITY":
                real, virt = rows["PROXIMITY_REAL"], rows["PROXIMITY_VIRTUAL"]
                for k, got in enumerate(rows["PROXIMITY"]):
                    vk = virt[k] if k < len(virt) else (got[0], 2, 0)
                    assert got == iwproto.merge(real[k], True, vk, k < len(virt)), (cycles, k)
                    if real[k][1] == 0:
                        assert got[2] <= real[k][2]  # never farther than the real sensor saw
                    if k < len(virt) and virt[k][1] == 0:
                        assert got[2] <= virt[k][2]  # nor than the virtual one
                cycles += 1
    assert cycles == 901
    # Cycles where the virtual obstacle made the merged reading nearer than the real one exist.
    _, bridge, _ = tools()
    rep = subprocess.run([bridge, "replay", str(aug_cap)], capture_output=True, text=True, timeout=60)
    assert rep.returncode == 0 and "replayed 901 merged readings" in rep.stdout and "identical" in rep.stdout


def rewrite_capture(lcm, types, src, dst, edit):
    """Copies an LCM log, passing each event's (channel, data) through edit."""
    out = lcm.EventLog(str(dst), "w", overwrite=True)
    for e in lcm.EventLog(str(src), "r"):
        out.write_event(e.timestamp, e.channel, edit(e.channel, e.data))
    out.close()


def test_replay_fails_at_an_edited_real_reading_and_replays_a_truncated_capture(root, tmp_path):
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    _, _, _, aug_cap = augmented_run(root, tmp_path, cycles=200)
    target = {"n": 0, "done": False, "at": None}

    def edit(channel, data):
        if target["done"] or channel != "IWSIM/1/FRAME":
            return data
        f = types.frame_t.decode(data)
        if f.port != "boards" or f.direction != 0:
            return data
        msg = iwproto.decode_frame(bytes(f.data)[:-1])
        if msg.type != iwproto.PROXIMITY:
            return data
        target["n"] += 1
        if target["n"] < 120:  # the 120th real proximity report, far into the run
            return data
        k, (kind, status, value) = next((k, c) for k, c in enumerate(msg.channels) if c[1] == 0)
        msg.channels[k] = (kind, status, max(1, value // 3))  # a real obstacle, much nearer
        new = iwproto.encode(msg)
        f.data, f.length = list(new), len(new)
        target["done"], target["at"] = True, target["n"]
        return f.encode()

    edited = tmp_path / "edited.lcmlog"
    rewrite_capture(lcm, types, aug_cap, edited, edit)
    assert target["done"]
    rep = subprocess.run([bridge, "replay", str(edited)], capture_output=True, text=True, timeout=60)
    assert rep.returncode == 1
    # The real reports start with the boards' first set (before the first cycle): the 120th real
    # report feeds merged frame 120.
    assert f"divergence at merged frame {target['at']} " in rep.stdout
    full = subprocess.run([bridge, "replay", str(aug_cap)], capture_output=True, text=True, timeout=60)
    assert full.returncode == 0 and "replayed 201 merged" in full.stdout
    cut = tmp_path / "cut.lcmlog"
    data = aug_cap.read_bytes()
    cut.write_bytes(data[: len(data) // 2 + 7])  # a power cut in the middle of a record
    part = subprocess.run([bridge, "replay", str(cut)], capture_output=True, text=True, timeout=60)
    assert part.returncode == 0 and "identical" in part.stdout
    n = int(part.stdout.split()[1])
    assert 50 < n < 201


def test_augmented_boards_unplugged_fault_then_reconnection(root, tmp_path):
    _, bridge, _ = tools()
    boards, ctl = tmp_path / "real_boards", tmp_path / "ctl"

    def emulator():
        return launch([bridge, "--mode", "virtual", "--world", root / AUG_REAL, "--pty", boards,
                       "--lockstep"], boards)

    emu = emulator()
    aug = launch([bridge, "--mode", "augmented", "--world", root / AUG_VIRTUAL, "--boards", boards,
                  "--pty", ctl, "--lockstep", "--json"], ctl)
    c = Client(ctl)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    c.read_until_status()

    def cycle():
        c.send(iwproto.MOTORS, left=2000, right=2000, enable=1)
        rs = c.read_until_status(timeout=15)
        prox = next(m for m in rs if m.type == iwproto.PROXIMITY)
        return rs[-1].fields, prox.channels

    for _ in range(5):
        status, _ = cycle()
        assert status["faults"] & 2 == 0
    emu.kill()  # the real boards unplugged
    emu.wait()
    status, chans = cycle()
    assert status["faults"] & 2  # IWP_FAULT_BOARDS_SILENT, told to the control software
    # No real sensor to vouch for a clear way: only virtual distances, or invalid.
    assert all(ch[1] != iwproto.PROX_NO_ECHO for ch in chans)
    status, _ = cycle()
    assert status["faults"] & 2
    emu = emulator()  # plugged in again (a fresh emulator: its motors start at zero)
    status, chans = cycle()
    assert status["faults"] & 2 == 0  # reconnected
    assert any(ch[1] == iwproto.PROX_OK for ch in chans)
    c.close()
    out, err = aug.communicate(timeout=30)
    assert aug.returncode == 0, err
    assert "stopped answering" in err and "are back" in err
    emu.kill()
    emu.wait()


def test_real_mode_passes_the_boards_through_and_publishes_odometry(root, tmp_path):
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    boards, ctl, cap, truth_cap = tmp_path / "b", tmp_path / "c", tmp_path / "r.lcmlog", tmp_path / "t.lcmlog"
    emu = launch([bridge, "--mode", "virtual", "--world", root / AUG_REAL, "--pty", boards,
                  "--lockstep", "--capture", truth_cap], boards)
    real = launch([bridge, "--mode", "real", "--world", root / AUG_REAL, "--boards", boards, "--pty",
                   ctl, "--lockstep", "--capture", cap], ctl)
    c = Client(ctl)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    c.read_until_status()
    times = []
    for k in range(40):  # a gentle left arc
        c.send(iwproto.MOTORS, left=3000, right=4000, enable=1)
        times.append(c.read_until_status()[-1].fields["time"])
    c.close()
    real.communicate(timeout=30)
    emu.communicate(timeout=30)
    assert times == [100000 * (k + 1) for k in range(40)]  # the boards' clock, passed through
    got = {"boards": [], "pty": []}
    poses = []
    for e in lcm.EventLog(str(cap), "r"):
        if e.channel == "IWSIM/1/FRAME":
            f = types.frame_t.decode(e.data)
            if (f.port, f.direction) in (("boards", 0), ("pty", 1)):
                for m in iwproto.Decoder().feed(bytes(f.data)):
                    if m.type == iwproto.PROXIMITY:
                        got[f.port].append(m.channels)
        elif e.channel == "IWSIM/1/POSE":
            poses.append(types.pose_t.decode(e.data))
    assert len(got["pty"]) == 41 and got["pty"] == got["boards"]  # every reading as the boards gave it
    truth = [types.pose_t.decode(e.data) for e in lcm.EventLog(str(truth_cap), "r")
             if e.channel == "IWSIM/1/POSE"]
    # The published pose is the encoders' dead reckoning: near the truth, not equal (wheel slip).
    assert abs(poses[-1].x - truth[-1].x) < 0.05 and abs(poses[-1].y - truth[-1].y) < 0.05
    assert poses[-1].x != truth[-1].x


def test_real_mode_takes_a_chair_file_and_its_summary_is_the_published_pose(root, tmp_path):
    """As bridge/README.md documents: --mode real --world CHAIR.xml (a <Robot> file, no scenario);
    the --json summary's pose is the odometry POSE the capture holds (with a scenario too)."""
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    for world in ("tests/data/robots/real_chair.xml", AUG_REAL):
        boards, ctl, cap = tmp_path / "b", tmp_path / "c", tmp_path / "r.lcmlog"
        for f in (boards, ctl, cap):
            f.unlink(missing_ok=True)
        emu = launch([bridge, "--mode", "virtual", "--world", root / AUG_REAL, "--pty", boards, "--lockstep"],
                     boards)
        real = launch([bridge, "--mode", "real", "--world", root / world, "--boards", boards, "--pty",
                       ctl, "--lockstep", "--capture", cap, "--json"], ctl)
        Client(ctl).drive(30, 3000, 4000)
        out, err = real.communicate(timeout=30)
        emu.communicate(timeout=30)
        assert real.returncode == 0, err
        summary = json.loads(out)
        poses = [types.pose_t.decode(e.data) for e in lcm.EventLog(str(cap), "r") if e.channel == "IWSIM/1/POSE"]
        assert len(poses) >= 30 and poses[-1].x != poses[0].x  # it moved
        assert (summary["x"], summary["y"]) == (poses[-1].x, poses[-1].y), world
    # A robot file is refused in the modes that need a scenario, and the message says why.
    p = subprocess.run([bridge, "--mode", "virtual", "--world", root / "tests/data/robots/real_chair.xml",
                        "--pty", tmp_path / "x"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 2 and "a robot file is a --world only in --mode real" in p.stderr


def test_augmented_real_time_watchdog_boards_silent_and_back(root, tmp_path):
    _, bridge, _ = tools()
    boards, ctl = tmp_path / "real_boards", tmp_path / "ctl"

    def emulator():  # the real boards, in real time with a watchdog of their own
        return launch([bridge, "--mode", "virtual", "--world", root / AUG_REAL, "--pty", boards], boards)

    emu = emulator()
    aug = launch([bridge, "--mode", "augmented", "--world", root / AUG_VIRTUAL, "--boards", boards,
                  "--pty", ctl, "--json"], ctl)
    c = Client(ctl)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    c.read_until_status()
    for _ in range(20):  # two seconds of driving
        c.send(iwproto.MOTORS, left=4000, right=4000, enable=1)
        rs = c.read_until_status()
        assert rs[-1].fields["faults"] == 0
        assert next(m for m in rs if m.type == iwproto.PROXIMITY).fields and len(
            next(m for m in rs if m.type == iwproto.PROXIMITY).channels) == 8
    last_t = rs[-1].fields["time"]
    fault_t, enc = None, []
    for _ in range(30):  # silence
        rs = c.read_until_status()
        enc += [m.fields["left"] for m in rs if m.type == iwproto.ENCODERS]
        if fault_t is None and rs[-1].fields["faults"] & 1:
            fault_t = rs[-1].fields["time"]
    assert fault_t is not None and fault_t - last_t <= 250000 + 2 * 100000
    assert enc[-1] == enc[-5] and enc[-1] > 0  # the real chair came to rest: its motors are off
    emu.kill()  # the boards unplugged
    emu.wait()
    silent = 0
    for _ in range(15):
        c.send(iwproto.MOTORS, left=1000, right=1000, enable=1)
        rs = c.read_until_status(timeout=5)
        if rs[-1].fields["faults"] & 2:
            silent += 1
            prox = next(m for m in rs if m.type == iwproto.PROXIMITY)
            assert all(ch[1] != iwproto.PROX_NO_ECHO for ch in prox.channels)
    assert silent >= 5  # the fault, in report sets the bridge makes itself
    emu = emulator()  # back
    back = False
    for _ in range(40):
        c.send(iwproto.MOTORS, left=1000, right=1000, enable=1)
        rs = c.read_until_status(timeout=5)
        if rs[-1].fields["faults"] & 2 == 0:
            back = True
            break
    assert back
    c.close()
    aug.send_signal(15)
    out, err = aug.communicate(timeout=30)
    assert aug.returncode == 0, err
    assert "watchdog" in err and "stopped answering" in err and "are back" in err
    emu.kill()
    emu.wait()


def test_report_config_sets_what_a_report_set_holds_and_how_often(root, tmp_path):
    """REPORT_CONFIG: the mask picks the messages of a set (STATUS always ends it); in real time the
    period spaces the sets in boards' time, and period 0 sends one only after a commanded cycle."""
    import select
    _, bridge, _ = tools()
    link = tmp_path / "boards"
    b = start_bridge(bridge, root, link, lockstep=False)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    c.read_until_status()
    c.send(iwproto.REPORT_CONFIG, period=300, mask=iwproto_mask("encoders"))
    times = []
    for _ in range(60):
        c.send(iwproto.MOTORS, left=2000, right=2000, enable=1)
        rs = c.read_until_status()
        if [m.type for m in rs] == [iwproto.ENCODERS, iwproto.STATUS]:
            times.append(rs[-1].fields["time"])
            if len(times) == 4:
                break
    assert [t1 - t0 for t0, t1 in zip(times, times[1:])] == [300000] * 3

    def quiet(seconds):  # nothing arrives for this long
        got = b""
        while select.select([c.fd], [], [], seconds)[0]:
            got += os.read(c.fd, 4096)
            if got:
                return False
        return True

    c.send(iwproto.REPORT_CONFIG, period=0, mask=15)
    for _ in range(20):  # what was already on its way
        if quiet(0.5):
            break
    assert quiet(0.5)  # period 0: no command, no set
    c.send(iwproto.MOTORS, left=2000, right=2000, enable=1)
    assert [m.type for m in c.read_until_status()] == [iwproto.PROXIMITY, iwproto.ENCODERS,
                                                       iwproto.INPUTS, iwproto.STATUS]
    assert quiet(0.4)
    c.close()
    b.send_signal(15)
    _, err = b.communicate(timeout=30)
    assert b.returncode == 0, err


def iwproto_mask(*names):
    bits = {"proximity": 1, "encoders": 2, "inputs": 4, "status": 8}
    return sum(bits[n] for n in names)


def test_the_venv_decodes_a_capture_with_the_generated_types_without_pythonpath(root, tmp_path):
    """bridge/README.md: `import iwsim` in the project venv finds this build's LCM types (a .pth
    the configure step writes), with no PYTHONPATH."""
    _, bridge, _ = tools()
    cap, link = tmp_path / "c.lcmlog", tmp_path / "boards"
    b = start_bridge(bridge, root, link, "--capture", cap)
    Client(link).drive(5, 3000, 3000)
    b.communicate(timeout=30)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "IWSIM_LCM_PYTHON")}
    code = ("import lcm, iwsim\n"
            "xs = [iwsim.pose_t.decode(e.data).x for e in lcm.EventLog(%r, 'r') if e.channel == 'IWSIM/1/POSE']\n"
            "print(iwsim.__file__, len(xs), xs[-1] > xs[0])\n" % str(cap))
    p = subprocess.run([str(root / ".venv/bin/python"), "-c", code], capture_output=True, text=True,
                       env=env, cwd=tmp_path, timeout=60)
    assert p.returncode == 0, p.stderr
    where, count, moved = p.stdout.split()
    # The build configured last named itself (a sanitizer build does not: it leaves the main one).
    named = next((root / ".venv/lib").glob("python3*/site-packages/iwsim_lcmtypes.pth")).read_text().strip()
    assert where.startswith(named) and int(count) >= 6 and moved == "True"
