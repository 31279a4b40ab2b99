# SPDX-License-Identifier: MIT
"""iwcan: the chair's CAN bus through python-can (tools/IWCAN.md).

    tools/iwcan pm --interface I --channel C (--world SCENARIO | --lcm URL --server CHAIR.xml
                   [--cycle-ms 50]) [--robot ID] [--lockstep] [--watchdog-ms 100] [--cycles N]
                   [--capture FILE.log|.asc|.blf] [--json]
    tools/iwcan jsm --interface I --channel C (--script SCENARIO | --stdin
                    | --firmware NAME --world SCENARIO [--cycles N]) [--robot ID]
                    [--max-speed P] [--seconds S] [--json]
    tools/iwcan capture --interface I --channel C --capture FILE [--seconds S]
    tools/iwcan replay --capture FILE --world SCENARIO [--robot ID] [--json]

pm: the simulated chair is the power module (iwcan_lib/gateway.py). jsm: the simulated joystick
module (iwcan_lib/jsm.py), positions every 10 ms and the heartbeat, from a scenario's joystick
script, from lines "X Y" on standard input, or from a firmware's motor commands as it drives a
simulated chair. replay: a capture's joystick
frames driven again through the same gateway in lockstep, on python-can's virtual bus; its frames
are compared with the captured ones (the first that differs is reported) and the final state hash
printed. Exit codes: 0 done (replay: the same frames), 1 a replay that differs or a damaged
capture, 2 bad usage, 3 an internal error."""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import json
import os
import pathlib
import signal
import sys
import tempfile
import threading
import time

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import can  # noqa: E402

from iwcan_lib.codec import BadFrame, Codec  # noqa: E402
from iwcan_lib.gateway import Gateway  # noqa: E402
from iwcan_lib.chain import Chain  # noqa: E402
from iwcan_lib.jsm import FirmwareStick, Joystick, script_timeline  # noqa: E402
import iwversion  # noqa: E402

BUILD = HERE.parent / "build" / "bin"
MAX_CAPTURE_FRAMES = 5_000_000  # a replay holds its capture in memory (about 1 GB at most)
INPUT_NAMES = {"JoystickPosition", "JsmHeartbeat", "MaxSpeed", "HornStart", "HornStop"}


def tools():
    env = os.environ
    return {"iwsim": env.get("IWSIM", str(BUILD / "iwsim")),
            "iwbridge": env.get("IWBRIDGE", str(BUILD / "iwbridge")),
            "iwfw_serial": env.get("IWFW_SERIAL", str(BUILD / "iwfw-serial"))}


def positive(text):
    try:
        v = int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a whole number" % text)
    if v < 1:
        raise argparse.ArgumentTypeError("%r is not positive" % text)
    return v


def percent(text):
    v = positive(text) if text != "0" else 0
    if v > 100:
        raise argparse.ArgumentTypeError("%r is over 100" % text)
    return v


def parser():
    ap = argparse.ArgumentParser(prog="iwcan", description="the chair's CAN bus through python-can")
    iwversion.add_version(ap, "iwcan")
    sub = ap.add_subparsers(dest="mode", required=True)
    pm = sub.add_parser("pm", help="the simulated chair as the power module")
    pm.add_argument("--interface", required=True)
    pm.add_argument("--channel", required=True)
    pm.add_argument("--world", help="a scenario, run in the bridge's process")
    pm.add_argument("--server", help="a <Robot> registration file: the chair in iwsimd's world")
    pm.add_argument("--lcm", help="the world server's LCM URL (with --server)")
    pm.add_argument("--robot", type=positive, default=1)
    pm.add_argument("--cycle-ms", type=positive, help="the world server's cycle (default 50)")
    pm.add_argument("--lockstep", action="store_true", help="each joystick frame is one cycle")
    pm.add_argument("--watchdog-ms", type=positive, default=100)
    pm.add_argument("--cycles", type=positive)
    pm.add_argument("--capture", help="every frame in and out: .log (candump), .asc or .blf")
    pm.add_argument("--json", action="store_true")
    js = sub.add_parser("jsm", help="the simulated joystick module")
    js.add_argument("--interface", required=True)
    js.add_argument("--channel", required=True)
    src = js.add_mutually_exclusive_group(required=True)
    src.add_argument("--script", help="a scenario whose <Joystick> script is played in real time")
    src.add_argument("--stdin", action="store_true", help='lines "X Y", -100..100')
    src.add_argument("--firmware", help="a firmware (iwfw-serial's names) driving --world's chair: "
                                        "its motor commands become the stick")
    js.add_argument("--world", help="with --firmware: the scenario its chair lives in")
    js.add_argument("--cycles", type=positive, help="with --firmware: its cycles, then stop")
    js.add_argument("--robot", type=positive, default=1)
    js.add_argument("--max-speed", type=percent, help="a MaxSpeed frame first, 0..100 (%%)")
    js.add_argument("--seconds", type=float, default=0,
                    help="after the script's last event (or, with --stdin, in all; 0: until EOF)")
    js.add_argument("--json", action="store_true")
    cap = sub.add_parser("capture", help="record a bus")
    cap.add_argument("--interface", required=True)
    cap.add_argument("--channel", required=True)
    cap.add_argument("--capture", required=True)
    cap.add_argument("--seconds", type=float, default=0, help="0: until SIGTERM or SIGINT")
    rep = sub.add_parser("replay", help="a capture's joystick frames through the gateway again")
    rep.add_argument("--capture", required=True)
    rep.add_argument("--world", required=True)
    rep.add_argument("--robot", type=positive, default=1)
    rep.add_argument("--json", action="store_true")
    return ap


def stop_on_signals(event):
    def handler(signum, frame):
        event.set()
    signal.signal(signal.SIGTERM, handler)
    signal.signal(signal.SIGINT, handler)


def run_pm(a):
    if bool(a.world) == bool(a.server) or (a.server and not a.lcm):
        print("iwcan pm: give --world SCENARIO, or --server CHAIR.xml with --lcm URL", file=sys.stderr)
        return 2
    bus = can.Bus(interface=a.interface, channel=a.channel, receive_own_messages=False)
    try:
        with tempfile.TemporaryDirectory(prefix="iwcan") as d:
            g = Gateway(bus, a.world, robot=a.robot, lockstep=a.lockstep, watchdog_ms=a.watchdog_ms,
                        cycles=a.cycles, capture=a.capture, workdir=d, tools=tools(), server=a.server,
                        lcm=a.lcm, cycle_ms=a.cycle_ms)
            stop_on_signals(g.stop)
            s = g.run()
    finally:
        bus.shutdown()
    print(json.dumps(s) if a.json else "iwcan: %s" % json.dumps(s))
    return 0


def run_jsm(a):
    bus = can.Bus(interface=a.interface, channel=a.channel)
    j = Joystick(bus, max_speed=a.max_speed)
    stop_on_signals(j.stop)
    if a.firmware:
        if not a.world:
            print("iwcan jsm: --firmware needs --world SCENARIO", file=sys.stderr)
            return 2
        with tempfile.TemporaryDirectory(prefix="iwcan") as d:
            source = FirmwareStick(j, Chain(tools(), d, a.firmware, world=a.world, robot=a.robot,
                                            cycles=a.cycles))
            sender = threading.Thread(target=j.run, daemon=True)
            sender.start()
            chair = source.run()
            j.stop.set()
            sender.join(timeout=2)
        bus.shutdown()
        out = dict(j.sent, commands=source.commands, chair=chair)
        print(json.dumps(out) if a.json else "iwcan: sent %s" % json.dumps(out))
        return 0
    if a.script:
        sent = j.run(timeline=script_timeline(a.script, a.robot), seconds=a.seconds)
    else:
        bad = 0

        def read_lines():
            nonlocal bad
            while True:
                line = sys.stdin.buffer.readline(256).decode("utf-8", "replace")  # bounded
                if not line:
                    break
                try:
                    x, y = (int(v, 10) for v in line.split())
                    j.set(x, y)
                except ValueError:
                    bad += 1
                    print("iwcan jsm: not a position (X Y, -100..100): %r" % line.strip(), file=sys.stderr)
            j.stop.set()
        threading.Thread(target=read_lines, daemon=True).start()
        sent = j.run(seconds=a.seconds or None)
        sent["bad_lines"] = bad
    bus.shutdown()
    print(json.dumps(sent) if a.json else "iwcan: sent %s" % json.dumps(sent))
    return 0


def run_capture(a):
    bus = can.Bus(interface=a.interface, channel=a.channel)
    writer = can.Logger(a.capture)
    stop = threading.Event()
    stop_on_signals(stop)
    if a.seconds > 0:
        threading.Timer(a.seconds, stop.set).start()
    n = 0
    while not stop.is_set():
        msg = bus.recv(timeout=0.05)
        if msg is not None:
            writer.on_message_received(msg)
            n += 1
    writer.stop()  # flushed and closed: the file stays readable
    bus.shutdown()
    print("iwcan: captured %d frames to %s" % (n, a.capture))
    return 0


def read_capture(path):
    """The capture's frames, and a message when it is damaged (its whole frames before come)."""
    frames, damage = [], None
    try:
        for msg in can.LogReader(path):
            if len(frames) == MAX_CAPTURE_FRAMES:
                damage = "%s: over %d frames, the rest not read" % (path, MAX_CAPTURE_FRAMES)
                break
            frames.append(msg)
    except Exception as e:  # a cut or corrupted line: what came before is whole
        damage = "%s: damaged after frame %d (%s: %s)" % (path, len(frames), type(e).__name__, e)
    return frames, damage


def run_replay(a):
    codec = Codec()
    frames, damage = read_capture(a.capture)
    if not frames and damage:
        print("iwcan replay: " + damage, file=sys.stderr)
        return 1

    def kind(msg):
        try:
            return codec.decode(msg)[0]
        except BadFrame:
            return None  # a bad frame came from outside: it is fed again, and refused again

    inputs = [m for m in frames if kind(m) in INPUT_NAMES or kind(m) is None]
    expected = [m for m in frames if m not in inputs]
    # Each released report set ends with IwsimEncoders: the sets before the first cycle and after
    # each of the run's cycles.
    cycles = sum(1 for m in expected if kind(m) == "IwsimEncoders") - 1
    if cycles < 1:
        print("iwcan replay: %s holds no cycle of the gateway's" % a.capture, file=sys.stderr)
        return 1
    feed = can.Bus(interface="virtual", channel="iwcan-replay", receive_own_messages=False)
    gw_bus = can.Bus(interface="virtual", channel="iwcan-replay", receive_own_messages=False)
    listener = can.Bus(interface="virtual", channel="iwcan-replay", receive_own_messages=False)
    got = []
    ends = threading.Semaphore(0)

    def collect(r):  # every frame the gateway sends, in order; a semaphore tick per cycle's end
        if kind(r) in INPUT_NAMES:
            return  # the feeder's own
        got.append(r)
        if kind(r) == "IwsimEncoders":
            ends.release()
    notifier = can.Notifier(listener, [collect], timeout=0.05)

    def feeder(g):
        for m in inputs:
            if g.stop.is_set():
                return
            feed.send(can.Message(arbitration_id=m.arbitration_id, is_extended_id=m.is_extended_id,
                                  data=m.data, dlc=m.dlc, is_remote_frame=m.is_remote_frame,
                                  is_error_frame=m.is_error_frame))
            if kind(m) == "JoystickPosition":  # one cycle: wait for its end
                while not ends.acquire(timeout=0.1):
                    if g.stop.is_set():
                        return

    with tempfile.TemporaryDirectory(prefix="iwcan") as d:
        g = Gateway(gw_bus, a.world, robot=a.robot, lockstep=True, cycles=cycles, workdir=d,
                    tools=tools())
        stop_on_signals(g.stop)
        s = g.run_with(feeder, join_s=5)
    time.sleep(0.3)  # the last frames still on their way to the listener
    notifier.stop()
    for b in (listener, feed, gw_bus):
        b.shutdown()
    first = None
    for i in range(max(len(got), len(expected))):
        e = expected[i] if i < len(expected) else None
        o = got[i] if i < len(got) else None
        if e is None or o is None or e.arbitration_id != o.arbitration_id or bytes(e.data) != bytes(o.data):
            first = {"index": i, "captured": str(e) if e else None, "replayed": str(o) if o else None}
            break
    s["replay"] = {"frames": len(frames), "inputs": len(inputs), "compared": len(expected),
                   "same": first is None and damage is None, "first_difference": first,
                   "damage": damage}
    print(json.dumps(s) if a.json else "iwcan replay: %s" % json.dumps(s["replay"]))
    if damage:
        print("iwcan replay: " + damage + "; replayed its whole frames", file=sys.stderr)
    return 0 if first is None and damage is None else 1


def main(argv=None):
    a = parser().parse_args(argv)
    try:
        return {"pm": run_pm, "jsm": run_jsm, "capture": run_capture, "replay": run_replay}[a.mode](a)
    except (OSError, RuntimeError, ValueError, can.CanError) as e:
        print("iwcan: %s" % e, file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())
