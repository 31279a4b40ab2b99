# SPDX-License-Identifier: MIT
"""iwbridge against a control software that misbehaves (issue 11): one that writes but never reads,
one that closes its tty, and one that floods it with noise. The chair must stop, the bridge must
stay responsive to signals, and nothing may grow without bound."""
import json
import os
import signal
import time

from test_bridge import Client, iwproto, launch, lcm_types, tools

FAST_SLALOM = """<Scenario Name="fast" Map="{map}" Seed="1" Noise="Off" TimeLimit="600" CycleTime="10">
  <Robot Name="chair" Id="1" Type="Simulated" Height="0.66" Width="1.04" COM="0.81"
         MaxSpeed="0.5" AccelerationCurve="0.2" X="10.0" Y="6.1" DIR="0">
    <IRSensor Id="0" X="0.72" Y="0.24" Angle="0" Cone="60" Model="srf08"/>
    <IRSensor Id="1" X="0.72" Y="-0.24" Angle="0" Cone="60" Model="srf08"/>
    <Encoder WheelRadius="0.17" TicksPerRev="1024"/>
  </Robot>
</Scenario>
"""


def fast_world(root, tmp_path):
    """The slalom's chair in the LIACC corridor at a 10 ms cycle: a pty fills ten times sooner."""
    p = tmp_path / "fast.xml"
    p.write_text(FAST_SLALOM.format(map=root / "maps" / "IW_LIACC.xml"))
    return p


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_a_controller_that_never_reads_cannot_defeat_the_watchdog(root, tmp_path):
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    link, cap = tmp_path / "boards", tmp_path / "deaf.lcmlog"
    b = launch([bridge, "--mode", "virtual", "--world", fast_world(root, tmp_path), "--pty", link,
                "--watchdog-ms", "250", "--capture", cap, "--json"], link)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    # Full speed ahead for 6 s, never reading: about 3,000 report sets, far more than the pty holds.
    end = time.monotonic() + 6
    while time.monotonic() < end:
        c.send(iwproto.MOTORS, left=10000, right=10000, enable=1)
        time.sleep(0.02)
    time.sleep(1.5)  # silence, the tty still open and unread
    t0 = time.monotonic()
    b.send_signal(signal.SIGTERM)
    out, err = b.communicate(timeout=10)  # before the fix it never exited (only SIGKILL did)
    assert time.monotonic() - t0 < 5
    assert b.returncode == 0, err
    summary = json.loads(out)
    assert summary["watchdog_trips"] == 1 and "watchdog" in err
    assert summary["tx_coalesced"] > 100  # the sets the controller never read gave way to newer ones
    c.close()
    # In the capture (simulation time): the watchdog fault within 250 ms plus two cycles of the
    # last command, and from a few cycles after it the chair at rest.
    last_cmd, fault_t, poses = None, None, []
    for e in lcm.EventLog(str(cap), "r"):
        if e.channel == "IWSIM/1/MOTORS":
            m = types.motor_cmd_t.decode(e.data)
            last_cmd = m.utime
        elif e.channel == "IWSIM/1/STATUS" and fault_t is None:
            s = types.status_t.decode(e.data)
            if s.faults & 1:
                fault_t = s.utime
        elif e.channel == "IWSIM/1/POSE":
            poses.append(types.pose_t.decode(e.data))
    assert last_cmd is not None and fault_t is not None
    # Simulation time: a tick late on a busy machine adds no simulated time, so only the bound
    # above is firm.
    assert 0 < fault_t - last_cmd <= 250000 + 20000 + 20000
    rest = [p for p in poses if p.utime > fault_t + 500000]  # the acceleration curve has let go
    assert len(rest) > 50
    assert max(abs(p.v) for p in rest) < 1e-3 and rest[-1].x - rest[0].x < 1e-3
    assert poses[-1].x > 10.5  # it had driven before


def test_a_closed_tty_costs_no_cpu_and_a_new_controller_gets_fresh_sets(root, tmp_path):
    _, bridge, _ = tools()
    link = tmp_path / "boards"
    b = launch([bridge, "--mode", "virtual", "--world", fast_world(root, tmp_path), "--pty", link,
                "--json"], link)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    for _ in range(150):  # fill the pty: 3 s of 10 ms report sets, unread
        c.send(iwproto.MOTORS, left=2000, right=2000, enable=1)
        time.sleep(0.02)
    c.close()
    time.sleep(0.5)
    before = cpu_seconds(b.pid)
    time.sleep(2.0)
    spent = cpu_seconds(b.pid) - before
    assert spent < 0.1, f"the bridge spent {spent:.2f} s of CPU in 2 s with no controller"
    c2 = Client(link)  # a new controller: its first set is about now, not the old one's backlog
    c2.send(iwproto.HELLO, major=1, minor=0, board=0)
    # The HELLO's answer comes within the first sets: a set due while the HELLO was on its way
    # may go out first (10 ms apart; on a loaded machine a few), but not the old one's backlog,
    # which filled the pty with far more.
    sets = []
    while not any(m.type == iwproto.HELLO for m in sum(sets, [])):
        sets.append(c2.read_until_status())
        assert len(sets) <= 10, "no HELLO answer in the first 10 report sets: an old backlog?"
    c2.close()
    b.send_signal(signal.SIGTERM)
    out, err = b.communicate(timeout=10)
    assert b.returncode == 0, err
    summary = json.loads(out)
    # The counters cover every connection, not only the last one.
    assert summary["frames"] >= 150 and summary["hangups"] >= 1


def test_line_noise_without_a_delimiter_does_not_grow_memory_and_is_all_captured(root, tmp_path):
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    link, cap = tmp_path / "boards", tmp_path / "noise.lcmlog"
    b = launch([bridge, "--mode", "virtual", "--world", fast_world(root, tmp_path), "--pty", link,
                "--lockstep", "--capture", cap, "--json"], link)
    fd = Client(link)
    hello = iwproto.encode(iwproto.Message(iwproto.HELLO, 0, dict(major=1, minor=0, board=0)))
    os.write(fd.fd, hello)  # connected: its hang-up ends the run
    fd.read_until_status()

    def rss_kb():
        return int([ln for ln in open(f"/proc/{b.pid}/status") if ln.startswith("VmRSS")][0].split()[1])

    before = rss_kb()
    noise = bytes((k % 255) + 1 for k in range(1 << 16))  # no 0x00: never a frame end
    for _ in range(512):  # 32 MiB
        os.write(fd.fd, noise)
    grown_kb = rss_kb() - before
    fd.close()
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    # Every noise byte is garbage, but for the last frame's worth the decoder still held at the end.
    assert (512 << 16) - 163 <= json.loads(out)["garbage_bytes"] <= 512 << 16
    # It kept all of it before the fix (and a 32 MiB record in the capture). The bound leaves room
    # for a sanitizer build's quarantine of freed memory (tools/sanitize).
    assert grown_kb < 16384, f"{grown_kb} kB more resident after 32 MiB of noise"
    frames_in = [types.frame_t.decode(e.data) for e in lcm.EventLog(str(cap), "r")
                 if e.channel == "IWSIM/1/FRAME"]
    sizes = [f.length for f in frames_in if f.direction == 0]
    assert sum(sizes) == (512 << 16) + len(hello) and max(sizes) <= 1024  # every byte, in bounded records


def test_replay_of_damaged_captures_never_crashes_and_says_where(root, tmp_path):
    import random
    import struct
    import subprocess

    from test_bridge import augmented_run, rewrite_capture

    lcm, types = lcm_types()
    _, bridge, _ = tools()
    _, _, _, cap = augmented_run(root, tmp_path, cycles=60)
    good = cap.read_bytes()
    ok = subprocess.run([bridge, "replay", str(cap)], capture_output=True, text=True, timeout=60)
    assert ok.returncode == 0 and "identical" in ok.stdout
    rng = random.Random(11)
    outcomes = {}
    for k in range(200):  # before the fix 8 of 200 such copies crashed the replay
        b = bytearray(good)
        for _ in range(8):
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
        copy = tmp_path / "flipped.lcmlog"
        copy.write_bytes(bytes(b))
        r = subprocess.run([bridge, "replay", str(copy)], capture_output=True, text=True, timeout=60)
        assert r.returncode in (0, 1), (k, r.returncode, r.stderr[-500:])
        outcomes[r.returncode] = outcomes.get(r.returncode, 0) + 1
    assert outcomes.get(1, 0) > 100  # most damage is found and said

    def set_int32(data, at, value):
        return data[:at] + struct.pack(">i", value) + data[at + 4:]

    for channel, offset in (("IWSIM/1/FRAME", None), ("IWSIM/1/PROXIMITY_VIRTUAL", 8 + 8 + 4)):
        done = {"n": 0}

        def edit(ch, data):
            if ch != channel or done["n"]:
                return data
            done["n"] = 1
            if offset is not None:
                return set_int32(data, offset, -1)  # proximity_t.count = -1
            f = types.frame_t.decode(data)  # frame_t.length = -1, after the port string
            at = 8 + 8 + 4 + 4 + len(f.port) + 1 + 1
            return set_int32(data, at, -1)

        bad = tmp_path / "bad_length.lcmlog"
        rewrite_capture(lcm, types, cap, bad, edit)
        r = subprocess.run([bridge, "replay", str(bad)], capture_output=True, text=True, timeout=60)
        assert r.returncode == 1, r.stderr
        assert "count -1 is outside" in r.stderr and "not verified" in r.stdout

    at = 0
    for _ in range(100):  # the 100th record's offset, from the event-log format
        chlen, dlen = struct.unpack(">ii", good[at + 20:at + 28])
        at += 28 + chlen + dlen
    damaged = bytearray(good)
    damaged[at:at + 4] = b"\xff\xff\xff\xff"  # its sync word
    copy = tmp_path / "damaged.lcmlog"
    copy.write_bytes(bytes(damaged))
    r = subprocess.run([bridge, "replay", str(copy)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 1
    assert f"damaged: byte {at}: no record starts here" in r.stdout and "from 100 events" in r.stdout


def test_a_capture_limit_stops_a_flood_from_filling_the_disk(root, tmp_path):
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    link, cap = tmp_path / "boards", tmp_path / "limited.lcmlog"
    b = launch([bridge, "--mode", "virtual", "--world", fast_world(root, tmp_path), "--pty", link,
                "--lockstep", "--capture", cap, "--capture-limit-mb", "1", "--json"], link)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    c.read_until_status()
    noise = bytes((k % 255) + 1 for k in range(1 << 16))
    for _ in range(64):  # 4 MiB
        os.write(c.fd, noise)
    c.close()
    out, err = b.communicate(timeout=30)
    assert b.returncode == 0, err
    assert json.loads(out)["capture_dropped"] > 1000 and "reached its limit" in err
    assert cap.stat().st_size <= 1 << 20
    assert sum(1 for _ in lcm.EventLog(str(cap), "r")) > 100  # whole and readable


def test_pose_and_status_go_on_while_no_controller_is_connected(root, tmp_path):
    lcm, types = lcm_types()
    _, bridge, _ = tools()
    link, cap = tmp_path / "boards", tmp_path / "gap.lcmlog"
    b = launch([bridge, "--mode", "virtual", "--world", fast_world(root, tmp_path), "--pty", link,
                "--capture", cap, "--json"], link)
    c = Client(link)
    c.send(iwproto.HELLO, major=1, minor=0, board=0)
    for _ in range(20):
        c.send(iwproto.MOTORS, left=3000, right=3000, enable=1)
        c.read_until_status()
    c.close()
    time.sleep(1.0)  # the controller is gone: before the fix the capture had a hole here
    b.send_signal(signal.SIGTERM)
    out, err = b.communicate(timeout=10)
    assert b.returncode == 0, err
    poses = [types.pose_t.decode(e.data).utime for e in lcm.EventLog(str(cap), "r")
             if e.channel == "IWSIM/1/POSE"]
    statuses = [types.status_t.decode(e.data).utime for e in lcm.EventLog(str(cap), "r")
                if e.channel == "IWSIM/1/STATUS"]
    assert poses[-1] - poses[0] > 1000000
    gaps = [b2 - a for a, b2 in zip(poses, poses[1:])]
    assert max(gaps) <= 10000, max(gaps)  # every 10 ms cycle has its pose
    assert len(statuses) >= len(poses) - 2
