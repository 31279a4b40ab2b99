#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The seed's Door agent (5.3, Fig 5.5): an automatic door that is a robot of iwsimd's world.

    tools/door_agent.py [--server 127.0.0.1:6000] --id N --x X --y Y --dir DEG
                        [--kind normal|sliding|revolving] [--width 1.0] [--depth 0.1]
                        [--direction 1|-1] [--power 0.15] [--detect 2.0] [--keep 0.3] [--hold 5]
                        [--wait 1] [--travel 1.0] [--cycles N] [--log FILE]

A normal door turns on its hinge (COM 0.99, left = -right), a revolving one about its middle
(COM 0.5, left = -right), a sliding one moves along itself (left = right). Two sonars ride on the
leaf, one on each side (angles 90 and -90, cone 40), as in the seed's 7.4. States:
    closed  -> opening  when a sensor sees something nearer than --detect (m);
    opening -> open     after a 90 degree turn (or a slide of --travel m), which starts a timer;
    open    -> closing  once nothing has been seen for --hold s;
    closing -> closed   back at the start; -> opening if something is seen again;
    on a collision the leaf stops, waits --wait s, then resumes.
While the leaf moves only something within --keep counts (it sweeps over its own wall). The door
knows how far it has moved from its encoders (Measures' <Encoders>), as the firmware door
(firmware_shim/examples/door.c) does; time is the server's (Measures' Time times the cycle), so a
lockstep run is reproducible. Every state change is printed ("T door: STATE") and logged.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import iwclient  # noqa: E402
import iwversion  # noqa: E402

CLOSED, OPENING, OPEN, CLOSING = "closed", "opening", "open", "closing"
MAX_POWER = 0.15  # the server's full motor power
WHEEL_RADIUS, TICKS_PER_REV = 0.05, 2048


def registration(a):
    com = {"normal": 0.99, "sliding": 0.5, "revolving": 0.5}[a.kind]
    # The sonars near the free end of a hinged leaf, near one end of a revolving one, in the middle
    # of a sliding one.
    sx = {"normal": 0.9, "revolving": 0.4, "sliding": 0.0}[a.kind] * a.width
    return ('<Robot Name="Door%d" Id="%d" Type="Door" Width="%r" Height="%r" COM="%r" MaxSpeed="0.5" '
            'AccelerationCurve="0.2" X="%r" Y="%r" DIR="%r">'
            '<IRSensor Id="0" X="%r" Y="%r" Angle="90" Cone="40" Model="srf08" MaxRange="2.5"/>'
            '<IRSensor Id="1" X="%r" Y="%r" Angle="-90" Cone="40" Model="srf08" MaxRange="2.5"/>'
            '<Encoder WheelRadius="%r" TicksPerRev="%d"/></Robot>'
            % (a.id, a.id, a.width, a.depth, com, a.x, a.y, a.dir, sx, a.depth / 2, sx, -a.depth / 2,
               WHEEL_RADIUS, TICKS_PER_REV))


class Door:
    """Fig 5.5's state machine, one step per Measures."""

    def __init__(self, a, cycle_s):
        self.a, self.cycle_s = a, cycle_s
        self.state, self.last_seen, self.paused_until = CLOSED, 0.0, -1.0
        self.start = None
        self.per_tick = 2 * math.pi * WHEEL_RADIUS / TICKS_PER_REV
        self.full = a.travel if a.kind == "sliding" else math.pi / 2
        self.sign = 1.0 if a.direction >= 0 else -1.0

    def sees(self, measures, within):
        for e in measures.iter("IRSensor"):
            if e.get("Status") in (None, "TooClose") and float(e.get("Value")) < within:
                return True
        return False

    def step(self, m):
        """The motor powers for this Measures, and the state change (or None)."""
        now = int(m.get("Time")) * self.cycle_s
        enc = m.find("Sensors/Encoders")
        left, right = int(enc.get("Left")), int(enc.get("Right"))
        if self.start is None:
            self.start = (left, right)
        dl, dr = (left - self.start[0]) * self.per_tick, (right - self.start[1]) * self.per_tick
        opened = self.sign * (0.5 * (dl + dr) if self.a.kind == "sliding" else (dr - dl) / self.a.depth)
        seen = self.sees(m, self.a.detect if self.state in (CLOSED, OPEN) else self.a.keep)
        if seen:
            self.last_seen = now
        before = self.state
        if self.state == CLOSED and seen:
            self.state = OPENING
        elif self.state == OPENING and opened >= self.full:
            self.state = OPEN
            self.last_seen = now  # reaching open starts the hold timer (Fig 5.5)
        elif self.state == OPEN and not seen and now - self.last_seen >= self.a.hold:
            self.state = CLOSING
        elif self.state == CLOSING and seen:
            self.state = OPENING
        elif self.state == CLOSING and opened <= 0:
            self.state = CLOSED
        moving = self.state in (OPENING, CLOSING)
        if moving and m.find("Sensors").get("Collision") == "Yes" and now >= self.paused_until:
            self.paused_until = now + self.a.wait
        power = 0.0
        if moving and now >= self.paused_until:
            to_go = self.full - opened if self.state == OPENING else opened
            taper = 1.0 if to_go >= 0.3 else (0.15 if to_go < 0.045 else to_go / 0.3)
            power = (self.sign if self.state == OPENING else -self.sign) * self.a.power * taper * MAX_POWER
        l, r = (power, power) if self.a.kind == "sliding" else (-power, power)
        return l, r, (self.state if self.state != before else None), now


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    iwversion.add_version(ap, "door_agent.py")
    ap.add_argument("--server", default="127.0.0.1:6000")
    ap.add_argument("--id", type=int, required=True)
    ap.add_argument("--x", type=float, required=True)
    ap.add_argument("--y", type=float, required=True)
    ap.add_argument("--dir", type=float, required=True, help="degrees")
    ap.add_argument("--kind", choices=("normal", "sliding", "revolving"), default="normal")
    ap.add_argument("--width", type=float, default=1.0)
    ap.add_argument("--depth", type=float, default=0.1)
    ap.add_argument("--direction", type=int, choices=(1, -1), default=1)
    ap.add_argument("--power", type=float, default=0.15, help="fraction of full power")
    ap.add_argument("--detect", type=float, default=2.0)
    ap.add_argument("--keep", type=float, default=0.3)
    ap.add_argument("--hold", type=float, default=5.0)
    ap.add_argument("--wait", type=float, default=1.0)
    ap.add_argument("--travel", type=float, default=1.0)
    ap.add_argument("--cycles", type=int, default=-1, help="stop after N Measures (default: never)")
    ap.add_argument("--log", help="every datagram both ways")
    a = ap.parse_args()
    try:
        agent = iwclient.Agent.robot(iwclient.address(a.server), registration(a),
                                     trace=iwclient.file_trace(a.log))
    except iwclient.Refused as e:
        print("door_agent: refused: %s" % e, file=sys.stderr)
        return 2
    cycle_s = int(agent.parameters.get("CycleTime")) / 1000.0
    door = Door(a, cycle_s)
    n = 0
    try:
        while a.cycles < 0 or n < a.cycles:
            m = agent.latest_measures()
            l, r, change, now = door.step(m)
            agent.actions(l, r)
            if change:
                print("%.1f door: %s" % (now, change), flush=True)
            n += 1
    except (TimeoutError, OSError):  # the server has gone
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
