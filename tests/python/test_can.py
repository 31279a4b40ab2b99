# SPDX-License-Identifier: MIT
"""The chair's CAN bus (tools/iwcan, tools/IWCAN.md): the DBC, the power-module gateway driven by a
joystick module on python-can's virtual bus (bit for bit the joystick firmware driven directly),
its watchdog, bad frames, capture and replay, and the gateway and a joystick in two processes on
udp_multicast inside a private network namespace."""
import json
import os
import pathlib
import random
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET

import can
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from iwcan_lib.codec import BadFrame, Codec  # noqa: E402
from iwcan_lib.gateway import Gateway  # noqa: E402

CORRIDOR = ROOT / "maps/scenarios/manual_corridor.xml"
IWCAN = [sys.executable, str(ROOT / "tools/iwcan.py")]
# A drive: straight, a turn right, a slower turn left, then the stick let go (the run ends at rest,
# so the serial firmware's last word, motors off, changes nothing the in-process run lacks).
STICK = [(0, 100)] * 20 + [(30, 100)] * 20 + [(-20, 80)] * 20 + [(0, 0)] * 15


def tools():
    return {"iwsim": os.environ["IWSIM"], "iwbridge": os.environ["IWBRIDGE"],
            "iwfw_serial": os.environ["IWFW_SERIAL"]}


def direct_scenario(path, stick, dt=0.1):
    """The corridor scenario with the stick as its joystick script: value n from cycle n on (the
    event half a cycle before, so no rounding of times can move it)."""
    tree = ET.parse(CORRIDOR)
    root = tree.getroot()
    root.set("Map", str((CORRIDOR.parent / root.get("Map")).resolve()))
    for j in root.findall("Joystick"):
        root.remove(j)
    last = None
    for n, v in enumerate(stick):
        if v != last:
            ET.SubElement(root, "Joystick", Robot="1", Time="%.3f" % max(0.0, (n - 0.5) * dt),
                          X="%g" % (v[0] / 100), Y="%g" % (v[1] / 100))
            last = v
    tree.write(path)
    return path


def lockstep_jsm(bus, codec, stick, stop, extra=None):
    """A joystick module in lockstep with the gateway: the next position after each cycle's end
    (IwsimEncoders); `extra(n)` may send more before position n."""
    def run():
        n = 0
        while n <= len(stick) and not stop.is_set():
            if extra:
                extra(n)
            x, y = stick[min(n, len(stick) - 1)]
            bus.send(codec.encode("JoystickPosition", X=x, Y=y))
            n += 1
            while not stop.is_set():
                r = bus.recv(timeout=0.1)
                if r is not None and r.arbitration_id == 0x1F400100:
                    break
    t = threading.Thread(target=run, daemon=True)
    t.start()
    return t


def lockstep_run(tmp_path, channel, stick=STICK, extra=None, capture=None):
    codec = Codec()
    gw_bus = can.Bus(interface="virtual", channel=channel)
    jsm = can.Bus(interface="virtual", channel=channel)
    work = tempfile.mkdtemp(dir=tmp_path)
    g = Gateway(gw_bus, CORRIDOR, lockstep=True, cycles=len(stick), workdir=work, tools=tools(),
                capture=capture)
    t = lockstep_jsm(jsm, codec, stick, g.stop, extra)
    s = g.run()
    t.join(timeout=5)
    gw_bus.shutdown()
    jsm.shutdown()
    return s


def test_every_dbc_message_round_trips_and_bad_frames_are_named():
    codec = Codec()
    rnd = random.Random(7)
    for m in codec.db.messages:
        for _ in range(50):
            values = {}
            for s in m.signals:
                lo, hi = int(s.minimum), int(s.maximum)
                v = rnd.randint(lo, hi)
                values[s.name] = round(v * s.scale, 1) if s.scale != 1 else v
            if m.name == "JsmHeartbeat":
                values["Pattern"] = 0x8787878787878787
            msg = codec.encode(m.name, **values)
            assert msg.is_extended_id and len(msg.data) == m.length
            name, back = codec.decode(msg)
            assert name == m.name
            for k, v in values.items():
                assert back[k] == pytest.approx(v, abs=1e-9), (m.name, k)
    bad = [(can.Message(arbitration_id=0x02000000, is_extended_id=True, data=b"\x01"), "wrong_length"),
           (can.Message(arbitration_id=0x02000000, is_extended_id=True, data=bytes([0x80, 0])), "out_of_range"),
           (can.Message(arbitration_id=0x03C30F0F, is_extended_id=True, data=bytes(8)), "out_of_range"),
           (can.Message(arbitration_id=0x02000000, is_extended_id=False, data=b"\0\0"), "unknown_id"),
           (can.Message(arbitration_id=0x1ABCDEF, is_extended_id=True, data=b""), "unknown_id"),
           (can.Message(arbitration_id=0x02000000, is_extended_id=True, is_remote_frame=True, dlc=2), "remote_frame")]
    for msg, kind in bad:
        with pytest.raises(BadFrame) as e:
            codec.decode(msg)
        assert e.value.kind == kind


def test_a_joystick_on_the_virtual_bus_drives_the_chair_as_the_firmware_driven_directly(tmp_path):
    """Lockstep: the CAN path (joystick module -> gateway -> the joystick firmware over the boards'
    protocol -> iwbridge) ends on the state hash of `iwsim run` with the same stick as a script;
    and the gateway's frames, decoded with cantools, say what the simulation did."""
    cap = str(tmp_path / "run.log")
    s = lockstep_run(tmp_path, "drive", capture=cap)
    assert s["bad"] == {} and s["watchdog_trips"] == 0
    direct = direct_scenario(tmp_path / "direct.xml", STICK)
    r = subprocess.run([os.environ["IWSIM"], "run", str(direct), "--cycles", str(len(STICK)), "--json"],
                       capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr  # 1: the cut-short drive misses its checkpoints
    d = json.loads(r.stdout)
    assert s["robot"]["hash"] == d["hash"]
    assert s["robot"]["x"] == d["robots"][0]["final"]["x"] > 11.5  # it drove down the corridor
    codec = Codec()
    frames = [codec.decode(m) for m in can.LogReader(cap)]
    ticks = [v for n, v in frames if n == "IwsimEncoders"]
    dist = [v for n, v in frames if n == "DistanceCounter"]
    current = [v["Current"] for n, v in frames if n == "MotorCurrent"]
    battery = [v["Level"] for n, v in frames if n == "BatteryLevel"]
    assert len(ticks) == len(STICK) + 1  # one a cycle, and the readings before the first
    mm_per_tick = 2 * 3.141592653589793 * 0.17 / 1024 * 1000
    assert dist[-1]["Left"] == pytest.approx(abs(ticks[-2]["LeftTicks"]) * mm_per_tick, abs=mm_per_tick * 40)
    assert max(current) > 10 and current[0] == 0.5  # idle before it moves, tens of amps driving
    assert battery[0] == 100 and battery == sorted(battery, reverse=True)
    prox = [v for n, v in frames if n == "IwsimProximity"]
    assert {p["Count"] for p in prox} == {2}  # the chair's two sonars


@pytest.mark.parametrize("suffix", [".asc", ".blf"])
def test_captures_in_asc_and_blf_hold_every_frame(tmp_path, suffix):
    cap = str(tmp_path / ("run" + suffix))
    s = lockstep_run(tmp_path, "fmt" + suffix[1:], stick=STICK[:10], capture=cap)
    frames = list(can.LogReader(cap))
    assert len(frames) == s["frames_in"] + s["frames_out"]
    assert sum(1 for m in frames if m.arbitration_id == 0x1F400100) == 11  # each cycle's end


def test_bad_frames_are_counted_and_change_nothing(tmp_path):
    """Wrong lengths, out-of-range values, unknown ids and a burst of 10,000 of them in the middle of
    a drive: counted by kind, and the run ends on the same hash as without them."""
    clean = lockstep_run(tmp_path, "clean", stick=STICK[:40])
    junk = can.Bus(interface="virtual", channel="junky")

    def flood(n):
        if n == 10:
            for k in range(10000):
                kind = k % 4
                if kind == 0:
                    m = can.Message(arbitration_id=0x02000000, is_extended_id=True, data=b"\x05")
                elif kind == 1:
                    m = can.Message(arbitration_id=0x02000000, is_extended_id=True, data=bytes([0x7F, 0x9C]))
                elif kind == 2:
                    m = can.Message(arbitration_id=0x1234567, is_extended_id=True, data=b"\1\2")
                else:
                    m = can.Message(arbitration_id=0x02000000, is_extended_id=True, data=bytes([0x81, 0x81]))
                junk.send(m)
            time.sleep(0.2)  # all of it taken before the next position
    dirty = lockstep_run(tmp_path, "junky", stick=STICK[:40], extra=flood)
    junk.shutdown()
    assert dirty["robot"]["hash"] == clean["robot"]["hash"]
    bad = dirty["bad"]
    assert sum(bad.values()) + dirty["queue_dropped"] == 10000
    assert bad.get("wrong_length", 0) > 0 and bad.get("out_of_range", 0) > 0 and bad.get("unknown_id", 0) > 0


def test_the_watchdog_zeroes_the_motors_when_the_joystick_falls_silent(tmp_path):
    """Real time: a joystick module sends for a second, then stops. Within 100 ms and a cycle the
    commands the world gets are 0; the fault is logged, counted and on the bus (in the capture)."""
    codec = Codec()
    gw_bus = can.Bus(interface="virtual", channel="watch")
    jsm = can.Bus(interface="virtual", channel="watch")
    cap = str(tmp_path / "watch.log")
    log = tmp_path / "gw.log"
    with open(log, "w") as lf:
        g = Gateway(gw_bus, CORRIDOR, lockstep=False, watchdog_ms=100, workdir=str(tmp_path),
                    tools=tools(), capture=cap, log=lf)

        def jsm_run(g):
            end = time.monotonic() + 1.0
            k = 0
            while time.monotonic() < end:
                jsm.send(codec.encode("JoystickPosition", X=0, Y=100))
                if k % 10 == 0:
                    jsm.send(codec.encode("JsmHeartbeat", Pattern=0x8787878787878787))
                k += 1
                time.sleep(0.01)
            time.sleep(1.0)
            g.stop.set()
        s = g.run_with(jsm_run)
    gw_bus.shutdown()
    jsm.shutdown()
    # Tripped when it fell silent (and at the start too, when the gateway's first pass came before
    # the first position).
    assert s["watchdog_trips"] in (1, 2) and len(s["zeroed_after_ms"]) == s["watchdog_trips"]
    # 100 ms of silence, then the firmware's next command (a 100 ms cycle) goes out as 0; the rest
    # is this machine's scheduling.
    assert s["zeroed_after_ms"][-1] <= 100 + 100 + 150, s["zeroed_after_ms"]
    assert "no joystick frame or heartbeat for 100 ms" in log.read_text()
    frames = [Codec().decode(m) for m in can.LogReader(cap)]
    faults = [v["Faults"] for n, v in frames if n == "IwsimFault"]
    assert faults[-1] == 1  # the last word on the bus: the fault holds
    assert s["robot"]["x"] > 10.0  # it drove while the joystick spoke


def test_capture_then_replay_gives_the_same_hash_and_a_damaged_capture_is_reported(tmp_path):
    cap = tmp_path / "drive.log"
    live = lockstep_run(tmp_path, "cap", stick=STICK[:50], capture=str(cap))
    r = subprocess.run(IWCAN + ["replay", "--capture", str(cap), "--world", str(CORRIDOR), "--json"],
                       capture_output=True, text=True, timeout=120, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    rep = json.loads(r.stdout)
    assert rep["replay"]["same"] and rep["robot"]["hash"] == live["robot"]["hash"]
    # A capture cut mid-line: its whole frames are replayed, and the run says so (exit 1).
    text = cap.read_text()
    cut = tmp_path / "cut.log"
    cut.write_text(text[: len(text) // 2] + "(12.5) vcan0 02000000#0")
    r = subprocess.run(IWCAN + ["replay", "--capture", str(cut), "--world", str(CORRIDOR), "--json"],
                       capture_output=True, text=True, timeout=120, env=dict(os.environ))
    assert r.returncode == 1
    assert "damaged after frame" in r.stderr
    assert json.loads(r.stdout)["replay"]["damage"]
    # A changed frame: the first difference is named.
    lines = text.splitlines()
    at = next(i for i, l in enumerate(lines) if "1F400100#" in l and i > 100)
    lines[at] = lines[at].split("#")[0] + "#FFFFFFFF00000000" + lines[at].split("#")[1][16:]
    changed = tmp_path / "changed.log"
    changed.write_text("\n".join(lines) + "\n")
    r = subprocess.run(IWCAN + ["replay", "--capture", str(changed), "--world", str(CORRIDOR), "--json"],
                       capture_output=True, text=True, timeout=120, env=dict(os.environ))
    assert r.returncode == 1
    first = json.loads(r.stdout)["replay"]["first_difference"]
    assert first is not None and "1f400100" in first["captured"].lower()


NETNS_RUN = r"""
set -e
"$PY" "$IWCAN" pm --interface udp_multicast --channel 239.74.163.2 --world "$WORLD" --capture "$CAP" --json > "$OUT" 2> "$ERR" &
gw=$!
sleep 1
"$PY" "$IWCAN" jsm --interface udp_multicast --channel 239.74.163.2 --script "$SCRIPT" --json > "$SENT"
sleep 0.5
kill -TERM $gw
wait $gw
"""


def test_the_gateway_and_a_joystick_in_two_processes_on_udp_multicast_in_a_private_netns(tmp_path):
    """Across processes on python-can's udp_multicast, in a network namespace of the test's own (the
    network rule); SIGTERM ends the gateway with its motors off and its capture readable."""
    script = direct_scenario(tmp_path / "stick.xml", [(0, 100)] * 10 + [(40, 100)] * 5 + [(0, 100)])
    env = dict(os.environ, PY=sys.executable, IWCAN=str(ROOT / "tools/iwcan.py"), WORLD=str(CORRIDOR),
               CAP=str(tmp_path / "net.log"), OUT=str(tmp_path / "out.json"), ERR=str(tmp_path / "err.txt"),
               SENT=str(tmp_path / "sent.txt"), SCRIPT=str(script))
    r = subprocess.run(["sh", str(ROOT / "tests/in_netns.sh"), "sh", "-c", NETNS_RUN], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr + (tmp_path / "err.txt").read_text()
    s = json.loads((tmp_path / "out.json").read_text())
    js = json.loads((tmp_path / "sent.txt").read_text())
    sent = js["positions"] + js["heartbeats"]
    assert js["positions"] > 100 and js["heartbeats"] >= 10  # 1.5 s at 10 ms and 100 ms
    assert s["frames_in"] == sent  # every position and heartbeat came across, none lost
    assert s["robot"]["x"] > 10.05  # the stick drove it
    frames = list(can.LogReader(str(tmp_path / "net.log")))
    assert sum(1 for m in frames if m.arbitration_id == 0x02000000) == js["positions"]
    assert s["watchdog_trips"] >= 1  # the joystick went silent before SIGTERM


def test_the_joystick_module_plays_a_script_with_its_heartbeat_and_speed_setting(tmp_path):
    """iwcan jsm's module on the virtual bus, in real time, drives the gateway: every frame arrives,
    the MaxSpeed frame scales the stick, and the chair goes forward then turns left."""
    from iwcan_lib.jsm import Joystick, script_timeline
    script = direct_scenario(tmp_path / "stick.xml", [(0, 100)] * 8 + [(-60, 60)] * 6 + [(0, 0)])
    timeline = script_timeline(script)
    assert timeline[0] == (0.0, 0, 100) and timeline[1][1:] == (-60, 60)
    gw_bus = can.Bus(interface="virtual", channel="jsm")
    jsm_bus = can.Bus(interface="virtual", channel="jsm")
    g = Gateway(gw_bus, CORRIDOR, lockstep=False, workdir=str(tmp_path), tools=tools(),
                log=open(tmp_path / "gw.log", "w"))
    j = Joystick(jsm_bus, max_speed=50)
    sent = {}

    def play(g):
        time.sleep(0.3)  # the gateway's children start
        sent.update(j.run(timeline=timeline, seconds=0.3))
        time.sleep(0.3)
        g.stop.set()
    s = g.run_with(play)
    gw_bus.shutdown()
    jsm_bus.shutdown()
    assert sent["positions"] > 100 and sent["heartbeats"] >= 10
    assert s["frames_in"] == sent["positions"] + sent["heartbeats"] + 1  # and the MaxSpeed frame
    assert g.max_speed == 50 and s["bad"] == {}
    assert s["robot"]["x"] > 10.02 and s["robot"]["y"] > 6.1  # forward, then to the left


SERVER_RUN = r"""
set -e
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
"$IWSIMD" --lab "$LAB" --grid "$GRID" --lcm "$URL" --lockstep --autostart --no-noise --cycle-ms 100 \
    --agent-timeout-ms 20000 --cycles 41 --json > "$TMP/server.json" 2> "$TMP/server.err" &
S=$!
"$PY" "$IWCAN" pm --interface udp_multicast --channel 239.74.163.4 --server "$CHAIR" --lcm "$URL" \
    --lockstep --cycle-ms 100 --cycles 40 --json > "$TMP/pm.json" 2> "$TMP/pm.err" &
P=$!
sleep 1
"$PY" "$IWCAN" jsm --interface udp_multicast --channel 239.74.163.4 --script "$SCRIPT" --seconds 1.5 --json > "$TMP/jsm.json"
wait $P
wait $S
"""


def test_the_power_module_drives_a_chair_of_the_world_server(tmp_path):
    """--server CHAIR.xml --lcm URL: the chair lives in iwsimd's world (over LCM, in a private
    netns with the CAN bus's udp_multicast); a joystick module's frames drive it there, one
    lockstep cycle a frame."""
    script = direct_scenario(tmp_path / "stick.xml", [(0, 100)] * 10 + [(0, 100)])
    env = dict(os.environ, PY=sys.executable, IWCAN=str(ROOT / "tools/iwcan.py"), TMP=str(tmp_path),
               LAB=str(ROOT / "maps/IW_LIACC.xml"), GRID=str(ROOT / "tests/data/server/liacc_grid.xml"),
               URL="udpm://239.255.76.68:7668?ttl=0", CHAIR=str(ROOT / "tests/data/robots/prototype.xml"),
               SCRIPT=str(script))
    r = subprocess.run(["sh", str(ROOT / "tests/in_netns.sh"), "sh", "-c", SERVER_RUN], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr + (tmp_path / "pm.err").read_text() + (tmp_path / "server.err").read_text()
    pm = json.loads((tmp_path / "pm.json").read_text())
    sv = json.loads((tmp_path / "server.json").read_text())
    assert pm["cycles"] == 41 and pm["bad"] == {}
    assert sv["cycles"] == 41 and sv["lcm_drives"] >= 40 and sv["lockstep_timeouts"] == 0
    assert pm["robot"]["x"] > 10.3  # grid position 1 is (10, 6.1): it drove forward in the server's world


def test_a_firmware_drives_a_power_module_through_the_joystick_module(tmp_path):
    """iwcan jsm --firmware: the joystick firmware drives the corridor's simulated chair, and its
    commands go out as the stick; a power module on the bus (iwcan pm, in this process) drives its
    own chair forward with them."""
    cap = str(tmp_path / "pm.log")
    # Both ends in one network namespace, on udp_multicast, as two processes.
    env = dict(os.environ, PY=sys.executable, IWCAN=str(ROOT / "tools/iwcan.py"), WORLD=str(CORRIDOR),
               TMP=str(tmp_path), CAP=cap)
    script = r"""
set -e
"$PY" "$IWCAN" pm --interface udp_multicast --channel 239.74.163.5 --world "$WORLD" --capture "$CAP" --json > "$TMP/pm.json" 2> "$TMP/pm.err" &
P=$!
sleep 1
"$PY" "$IWCAN" jsm --interface udp_multicast --channel 239.74.163.5 --firmware joystick --world "$WORLD" --cycles 25 --json > "$TMP/jsm.json"
sleep 0.3
kill -TERM $P
wait $P
"""
    r = subprocess.run(["sh", str(ROOT / "tests/in_netns.sh"), "sh", "-c", script], env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr + (tmp_path / "pm.err").read_text()
    js = json.loads((tmp_path / "jsm.json").read_text())
    pm = json.loads((tmp_path / "pm.json").read_text())
    assert js["commands"] >= 20 and js["chair"]["x"] > 10.0  # the firmware drove its chair
    assert pm["frames_in"] == js["positions"] + js["heartbeats"] and pm["bad"] == {}
    codec = Codec()
    ys = [codec.decode(m)[1]["Y"] for m in can.LogReader(cap) if m.arbitration_id == 0x02000000]
    assert max(ys) >= 90  # the firmware's full forward (its speed limit) is the stick's full travel
    assert pm["robot"]["x"] > 10.05  # and the power module's chair went forward with it
