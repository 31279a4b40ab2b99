# SPDX-License-Identifier: MIT
"""A chair driven by hand from the page: the viewer server registers it with iwsimd as an agent
of its own and answers every Measures with wheel powers from the latest stick position, mixed and
limited as the joystick firmware does (firmware_shim/examples/joystick.c: max 0.8 of full power,
0.5 of the range to turning, 1.0 of full power per second of slew).

Safety: a stick not refreshed for STICK_TIMEOUT_S (the page went away, its tab stalled, the
network dropped) is the stick at rest, so the chair slows to a stop at the slew limit."""
import asyncio
import time
from xml.sax.saxutils import quoteattr

from . import status

FULL_POWER = 0.15          # a wheel's power at full command (the protocol's limit)
STICK_TIMEOUT_S = 0.5

# The prototype chair of Fig 5.12 (the slalom's): eight SRF08 sonars.
PROTOTYPE_SENSORS = [(0, 0.72, 0.24, 0), (1, 0.72, -0.24, 0), (2, 0.54, 0.24, 90), (3, 0.54, -0.24, -90),
                     (4, 0.05, 0.28, 90), (5, 0.05, -0.28, -90), (6, -0.03, 0.28, 180), (7, -0.03, -0.28, 180)]


def prototype_registration(name, x, y, dir_deg):
    sensors = "".join('<IRSensor Id="%d" X="%r" Y="%r" Angle="%r" Cone="60" Model="srf08"/>' % s
                      for s in PROTOTYPE_SENSORS)
    return ('<Robot Name=%s Type="Simulated" Height="0.66" Width="1.04" COM="0.81" MaxSpeed="0.5" '
            'AccelerationCurve="0.2" X="%r" Y="%r" DIR="%r">%s</Robot>' % (quoteattr(name), x, y, dir_deg, sensors))


class Mixer:
    """The joystick firmware's mapping: stick (x right, y forward, each in [-1, 1]) to wheel
    fractions, then slewed by at most accel * dt per cycle."""

    def __init__(self, max_fraction=0.8, turn=0.5, accel=1.0):
        self.max, self.turn, self.accel = max_fraction, turn, accel
        self.left = self.right = 0.0

    def step(self, x, y, dt):
        l, r = y + self.turn * x, y - self.turn * x
        big = max(1.0, abs(l), abs(r))
        l, r = l / big * self.max, r / big * self.max
        step = self.accel * dt
        self.left += max(-step, min(step, l - self.left))
        self.right += max(-step, min(step, r - self.right))
        return self.left, self.right


class ManualChair(asyncio.DatagramProtocol):
    def __init__(self, server, registration, on_event, log_path=None, truth=None):
        """truth(id): the viewer's latest status of the robot (its true pose), for the log."""
        self.server = server
        self.registration = registration
        self.on_event = on_event
        self.transport = None
        self.peer = None
        self.id = None
        self.dt = 0.05
        self.mixer = Mixer()
        self.stick = (0.0, 0.0)
        self.stick_at = 0.0
        self.measures = 0
        self.refused = None
        self.truth = truth
        self.log = open(log_path, "w", buffering=1) if log_path else None
        if self.log:
            self.log.write("cycle,stick_x,stick_y,left,right,gps_x,gps_y,gps_dir,x,y,dir_deg,collision\n")

    def set_stick(self, x, y):
        self.stick = (max(-1.0, min(1.0, x)), max(-1.0, min(1.0, y)))
        self.stick_at = time.monotonic()

    def connection_made(self, transport):
        self.transport = transport
        transport.sendto(self.registration.encode(), self.server)

    def datagram_received(self, data, addr):
        try:
            root = status.parse_xml(data, "server datagram to the manual chair")
        except status.BadMessage as e:
            return self.on_event("error", {"kind": "malformed", "message": str(e)})
        if root.tag == "Reply":
            if root.get("Status") != "Ok":
                self.refused = root.get("Reason", "")
                return self.on_event("error", {"kind": "refused",
                                               "message": "the server refused the manual chair: %s" % self.refused})
            self.peer = addr
            self.id = int(root.get("Id", "0") or 0) or None
            p = root.find("Parameters")
            if p is not None and p.get("CycleTime"):
                try:
                    self.dt = min(10.0, max(0.001, float(p.get("CycleTime")) / 1000.0))
                except ValueError:
                    pass
            self.on_event("manual", {"id": self.id})
        elif root.tag == "Measures" and addr == self.peer:
            self.answer(root)

    def answer(self, measures):
        self.measures += 1
        x, y = self.stick if time.monotonic() - self.stick_at <= STICK_TIMEOUT_S else (0.0, 0.0)
        left, right = self.mixer.step(x, y, self.dt)
        self.transport.sendto(b'<Actions LeftMotor="%.6f" RightMotor="%.6f"/>'
                              % (left * FULL_POWER, right * FULL_POWER), self.peer)
        if self.log:
            sensors = measures.find("Sensors")
            gps = sensors.find("GPS") if sensors is not None else None
            g = [gps.get(k, "") for k in ("X", "Y", "Dir")] if gps is not None else ["", "", ""]
            truth = self.truth(self.id) if self.truth else None
            t = [repr(truth[k]) for k in ("x", "y", "dir")] if truth else ["", "", ""]
            self.log.write("%s,%.3f,%.3f,%.6f,%.6f,%s,%s,%s\n" % (
                measures.get("Time", ""), x, y, left * FULL_POWER, right * FULL_POWER, ",".join(g), ",".join(t),
                sensors.get("Collision", "") if sensors is not None else ""))

    def close(self):
        if self.transport is not None and self.peer is not None:
            self.transport.sendto(b'<Actions LeftMotor="0" RightMotor="0"/>', self.peer)
        if self.log:
            self.log.close()
