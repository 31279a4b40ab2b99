#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The seed's Simple UDP agent (chapter 5): registers as a robot or a viewer, sends the four motion
commands or any message, and logs all traffic to a file.

    tools/simple_agent.py [--server 127.0.0.1:6000] (--robot FILE | --name N [--id I] | --viewer)
                          [--log FILE]

Commands, one per line on stdin (a terminal, a pipe or a script):
    f  forward   <Actions LeftMotor="0.1" RightMotor="0.1"/>
    b  back      <Actions LeftMotor="-0.1" RightMotor="-0.1"/>
    l  left      <Actions LeftMotor="-0.1" RightMotor="0.1"/>
    r  right     <Actions LeftMotor="0.1" RightMotor="-0.1"/>
    s  stop      <Actions LeftMotor="0" RightMotor="0"/>
    wait N       let N datagrams from the server arrive (logged) before the next command
    <...>        any XML message, sent as it is
    quit         (or the end of input)

The log has one line per datagram: "SEC > xml" sent, "SEC < xml" received, SEC being seconds since
the start (wall time: this is a tool for people, not part of a simulation).
"""
import argparse
import os
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import iwclient  # noqa: E402
import iwversion  # noqa: E402

MOTION = {"f": (0.1, 0.1), "b": (-0.1, -0.1), "l": (-0.1, 0.1), "r": (0.1, -0.1), "s": (0, 0)}


class Log:
    def __init__(self, path):
        self.f = open(path, "w") if path else None
        self.t0 = time.monotonic()
        self.lock = threading.Lock()
        self.received = 0
        self.not_started = 0  # Measures that say the simulation has not started
        self.cv = threading.Condition(self.lock)

    def line(self, way, text):
        with self.cv:
            if way == "<":
                self.received += 1
                self.cv.notify_all()
                if "<Measures" in text and 'Start="Off"' in text:
                    self.not_started += 1
                    if self.not_started == 10:  # say it once: otherwise "f" seems to do nothing
                        print("simple_agent: the simulation has not started, so nothing moves: start "
                              "the server with --autostart, or press Start in a viewer",
                              file=sys.stderr)
            if self.f:
                flat = " ".join(text.split())
                self.f.write("%.3f %s %s\n" % (time.monotonic() - self.t0, way, flat))
                self.f.flush()

    def wait_for(self, count, timeout=10.0):
        with self.cv:
            return self.cv.wait_for(lambda: self.received >= count, timeout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    iwversion.add_version(ap, "simple_agent.py")
    ap.add_argument("--server", default="127.0.0.1:6000")
    who = ap.add_mutually_exclusive_group(required=True)
    who.add_argument("--robot", help="a file with the <Robot> registration")
    who.add_argument("--name", help="register a Ciber-Rato-style robot of this name")
    who.add_argument("--viewer", action="store_true")
    ap.add_argument("--id", type=int, default=0)
    ap.add_argument("--log")
    a = ap.parse_args()
    host, port = a.server.rsplit(":", 1)
    if a.robot:
        registration = open(a.robot).read()
    elif a.name:
        registration = '<Robot Name="%s" Id="%d"/>' % (a.name, a.id)
    else:
        registration = "<View/>"
    log = Log(a.log)
    try:
        agent = iwclient.Agent((host, int(port)), registration, trace=log.line)
    except iwclient.Refused as e:
        print("simple_agent: refused: %s" % e, file=sys.stderr)
        return 1
    except OSError as e:
        print("simple_agent: no reply from %s: %s" % (a.server, e), file=sys.stderr)
        return 1
    agent.sock.settimeout(0.2)

    def listen():
        while True:
            try:
                agent.receive()
            except (TimeoutError, OSError):
                if agent.sock.fileno() < 0:
                    return
            except Exception:  # a datagram that is not XML: logged already
                pass

    threading.Thread(target=listen, daemon=True).start()
    for raw in sys.stdin:
        cmd = raw.strip()
        if not cmd:
            continue
        if cmd == "quit":
            break
        if cmd in MOTION:
            agent.actions(*MOTION[cmd])
        elif cmd.startswith("wait "):
            if not log.wait_for(log.received + int(cmd.split()[1])):
                print("simple_agent: the server went quiet", file=sys.stderr)
        elif cmd.startswith("<"):
            agent.send(cmd)
        else:
            print("simple_agent: unknown command %r (f b l r s, wait N, <xml>, quit)" % cmd,
                  file=sys.stderr)
    agent.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
