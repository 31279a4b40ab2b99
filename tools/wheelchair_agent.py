#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The seed's Wheelchair agent (chapter 5): several chairs from one program, each with its own body,
sensors and start pose, a live readout of their sensors, and keyboard control.

    tools/wheelchair_agent.py [--server 127.0.0.1:6000] --chair FILE[@X,Y,DIR] [--chair ...]
                              [--readout-every N] [--power 0.1] [--log FILE]

Each --chair is a seed registration file (`<Robot>` with its body, `<IRSensor>`s, encoder, Type);
chairs are numbered 1, 2, ... in the order given, and registered as their own agents (Id from the
file, else the next free grid position; @X,Y,DIR in m, m, degrees places it instead). Every
Measures of every chair is answered with that chair's current command, so the agent keeps a lockstep
server going.

Commands, one per line on stdin (a terminal, a pipe or a script); CHAIR is a number or "all":
    CHAIR f|b|l|r|s    forward, back, turn left, turn right, stop (at --power, Ciber-Rato units)
    CHAIR m L R        any motor powers
    show | hide        the live readout on or off
    wait N             let N cycles pass before the next command
    quit               (or the end of input)

The readout, every --readout-every cycles (default 10) while shown, one line per chair:
    chair 1 id 3 t 120 pos 10.25 6.10 0.0 ir 0:1.74 1:NoEcho enc 1024 1030 collision No
(pos is the Measures' GPS: m, m, degrees; ir is every sensor's value, or its Status.)
"""
import argparse
import os
import queue
import select
import sys
import threading
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import iwclient  # noqa: E402
import iwversion  # noqa: E402


def motion(key, power):
    return {"f": (power, power), "b": (-power, -power), "l": (-power, power), "r": (power, -power),
            "s": (0.0, 0.0)}[key]


def registration(spec):
    """The registration XML of FILE[@X,Y,DIR]."""
    path, _, pose = spec.partition("@")
    root = ET.parse(path).getroot()
    if root.tag != "Robot":
        raise ValueError("%s: the root element is <%s>, not <Robot>" % (path, root.tag))
    if pose:
        x, y, d = (float(v) for v in pose.split(","))
        root.set("X", repr(x))
        root.set("Y", repr(y))
        root.set("DIR", repr(d))
    return ET.tostring(root, encoding="unicode")


def readout(number, m, robot_id):
    s = m.find("Sensors")
    ir = " ".join("%s:%s" % (e.get("Id"), e.get("Status") or e.get("Value")) for e in s.iter("IRSensor"))
    g, enc = s.find("GPS"), s.find("Encoders")
    pos = "%s %s %s" % (g.get("X"), g.get("Y"), g.get("Dir")) if g is not None else "? ? ?"
    ticks = "%s %s" % (enc.get("Left"), enc.get("Right")) if enc is not None else "? ?"
    return "chair %d id %s t %s pos %s ir %s enc %s collision %s" % (
        number, robot_id, m.get("Time"), pos, ir, ticks, s.get("Collision"))


class Chairs:
    def __init__(self, server, specs, trace):
        self.agents, self.commands, self.latest = [], [], []
        for spec in specs:
            a = iwclient.Agent.robot(server, registration(spec), trace=trace)
            a.sock.setblocking(False)
            self.agents.append(a)
            self.commands.append((0.0, 0.0))
            self.latest.append(None)
        self.ids = [a.id for a in self.agents]

    def cycle(self, timeout=5.0):
        """Waits for every chair's next Measures and answers each once; False when the server is
        gone. Measures that piled up (a slow start, a busy machine) are read to the latest and
        answered once: an answer to each would, in lockstep, count as answers to Measures the
        chair has not seen yet, and the server would step ahead of it."""
        waiting = set(range(len(self.agents)))
        while waiting:
            socks = [self.agents[k].sock for k in waiting]
            ready = select.select(socks, [], [], timeout)[0]
            if not ready:
                return False
            for k in list(waiting):
                a = self.agents[k]
                if a.sock not in ready:
                    continue
                try:
                    while True:
                        root, _ = a.receive()
                        if root.tag == "Measures":
                            self.latest[k] = root
                            waiting.discard(k)
                except (BlockingIOError, ET.ParseError):
                    pass
                if k not in waiting:
                    a.actions(*self.commands[k])
        return True


def commands_from(stream, q):
    for line in stream:
        q.put(line.strip())
    q.put("quit")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    iwversion.add_version(ap, "wheelchair_agent.py")
    ap.add_argument("--server", default="127.0.0.1:6000")
    ap.add_argument("--chair", action="append", required=True, help="FILE[@X,Y,DIR]")
    ap.add_argument("--readout-every", type=int, default=10)
    ap.add_argument("--power", type=float, default=0.1)
    ap.add_argument("--log", help="every datagram both ways")
    a = ap.parse_args()
    try:
        chairs = Chairs(iwclient.address(a.server), a.chair, iwclient.file_trace(a.log))
    except (iwclient.Refused, ValueError, OSError, ET.ParseError) as e:
        print("wheelchair_agent: %s" % e, file=sys.stderr)
        return 2
    q = queue.Queue()
    threading.Thread(target=commands_from, args=(sys.stdin, q), daemon=True).start()
    shown, wait_left, cycles = True, 0, 0
    while True:
        while wait_left == 0:  # commands until a wait (or quit)
            cmd = q.get()
            words = cmd.split()
            if not words:
                continue
            if words[0] == "quit":
                return 0
            if words[0] == "wait":
                wait_left = int(words[1])
            elif words[0] in ("show", "hide"):
                shown = words[0] == "show"
            else:
                which = range(len(chairs.agents)) if words[0] == "all" else [int(words[0]) - 1]
                power = (float(words[2]), float(words[3])) if words[1] == "m" else motion(words[1], a.power)
                for k in which:
                    chairs.commands[k] = power
        if not chairs.cycle():
            print("wheelchair_agent: the server stopped answering", file=sys.stderr)
            return 1
        cycles += 1
        wait_left -= 1
        if shown and cycles % a.readout_every == 0:
            for k, m in enumerate(chairs.latest):
                print(readout(k + 1, m, chairs.ids[k]), flush=True)


if __name__ == "__main__":
    sys.exit(main())
