# SPDX-License-Identifier: MIT
"""tools/viewer: the Intellwheels Viewer (thesis chapter 6) as a web page. See tools/VIEWER.md.

    tools/viewer --server 127.0.0.1:6000 [--http 127.0.0.1:8080]      a live world (iwsimd)
    tools/viewer --replay LOG --scenario SCENARIO.xml [--http ...]     a recorded run
"""
import argparse
import asyncio
import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import project_env  # noqa: F401,E402  (first: the project's venv, whatever python3 started this)
from iwversion import version  # noqa: E402
from viewer_lib import models, replay  # noqa: E402
from viewer_lib.web import Viewer  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def host_port(text, what):
    host, sep, port = text.rpartition(":")
    if not sep or not host:
        raise argparse.ArgumentTypeError("%s: %r is not HOST:PORT" % (what, text))
    try:
        p = int(port)
    except ValueError:
        raise argparse.ArgumentTypeError("%s: port %r is not a number" % (what, port)) from None
    if not 0 <= p <= 65535:
        raise argparse.ArgumentTypeError("%s: port %d is outside 0-65535" % (what, p))
    return host, p


def pose(text):
    try:
        x, y, d = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError("--drive: %r is not X,Y,DIR (m, m, degrees)" % text) from None
    if not all(abs(v) < 1e7 for v in (x, y, d)):
        raise argparse.ArgumentTypeError("--drive: %r is out of range" % text)
    return x, y, d


def model_arg(text):
    key, sep, path = text.partition("=")
    if not sep or not key or not path:
        raise argparse.ArgumentTypeError("--model: %r is not NAME=FILE.stl (NAME a robot's name, or id:N)" % text)
    return key, path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="tools/viewer", description="The iwsim viewer: a web page of a live "
                                 "world (iwsimd) or of a recorded run, in 2D and 3D.")
    ap.add_argument("--server", type=lambda t: host_port(t, "--server"), help="iwsimd's HOST:PORT (live view)")
    ap.add_argument("--replay", metavar="LOG", help="an `iwsim run --log` CSV or an iwbridge LCM capture")
    ap.add_argument("--scenario", metavar="SCENARIO.xml",
                    help="the scenario of the replay (needed), or of the live world (to draw its checkpoints)")
    ap.add_argument("--http", default="127.0.0.1:8080", type=lambda t: host_port(t, "--http"),
                    help="where the page is served (default 127.0.0.1:8080; port 0: any free one)")
    ap.add_argument("--model", action="append", default=[], type=model_arg, metavar="NAME=FILE.stl",
                    help="draw the robot of this name (or id:N) with this STL in 3D (repeatable)")
    ap.add_argument("--drive", type=pose, metavar="X,Y,DIR",
                    help="register a chair driven from the page (keyboard, gamepad) at this pose")
    ap.add_argument("--drive-log", metavar="FILE.csv", help="the manual chair's every cycle: stick, powers, pose")
    ap.add_argument("--iwsim", default=os.environ.get("IWSIM", os.path.join(os.path.dirname(HERE), "build", "bin", "iwsim")),
                    help="the iwsim program (for `scenario info`); default $IWSIM or build/bin/iwsim")
    ap.add_argument("--version", action="version", version="tools/viewer %s" % version())
    a = ap.parse_args(argv)
    if bool(a.server) == bool(a.replay):
        ap.error("give one of --server (live) and --replay (recorded)")
    if a.replay and not a.scenario:
        ap.error("--replay needs --scenario (the map and the robots' bodies)")
    if a.drive_log and not a.server:
        ap.error("--drive-log needs --server")
    for key, path in a.model:
        try:
            models.check_stl(path)
        except models.BadModel as e:
            print("tools/viewer: --model %s: %s" % (key, e), file=sys.stderr)
            return 2
    try:
        rep = replay.load(a.replay, a.scenario, a.iwsim) if a.replay else None
        scen = replay.scenario_info(a.iwsim, a.scenario) if a.scenario and not a.replay else None
    except replay.ReplayError as e:
        print("tools/viewer: %s" % e, file=sys.stderr)
        return 2
    v = Viewer(a.http[0], a.http[1], server=a.server, replay=rep, scenario=scen,
               user_models=dict(a.model), drive=a.drive, drive_log=a.drive_log)
    loop = asyncio.new_event_loop()
    try:
        url = loop.run_until_complete(v.start())
    except OSError as e:
        print("tools/viewer: cannot serve on %s:%d: %s" % (a.http[0], a.http[1], e.strerror), file=sys.stderr)
        return 1
    print("tools/viewer: %s (2D: %s?view=2d, 3D: %s?view=3d&camera=third)" % (url, url, url), flush=True)
    stop = asyncio.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    loop.run_until_complete(stop.wait())
    loop.run_until_complete(v.close())  # the manual chair's motors zeroed first
    return 0


if __name__ == "__main__":
    sys.exit(main())
