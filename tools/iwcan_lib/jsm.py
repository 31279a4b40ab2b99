# SPDX-License-Identifier: MIT
"""The simulated joystick module (iwcan jsm): a stick's positions as R-net-like joystick frames
every 10 ms and the heartbeat every 100 ms, to drive a power module (a real one in a
hardware-in-the-loop test, or iwcan pm). The positions come from a timeline (a scenario's
<Joystick> script), from lines "X Y" (-100..100) read from a stream (an agent, a keyboard), or
from a firmware's motor commands while it drives a simulated chair (FirmwareStick)."""
import threading
import time
import xml.etree.ElementTree as ET

import iwproto
from iwcan_lib.codec import HEARTBEAT, Codec

POSITION_S = 0.010
HEARTBEAT_S = 0.100


def script_timeline(scenario, robot=1):
    """[(t seconds, x, y)] from a scenario's Joystick elements for one robot (values -100..100)."""
    root = ET.parse(scenario).getroot()
    out = []
    for j in root.iter("Joystick"):
        if int(j.get("Robot", "1")) == robot:
            out.append((float(j.get("Time", "0")), round(float(j.get("X", "0")) * 100),
                        round(float(j.get("Y", "0")) * 100)))
    if not out:
        raise ValueError("%s has no <Joystick> for robot %d" % (scenario, robot))
    return sorted(out)


class Joystick:
    def __init__(self, bus, max_speed=None):
        self.bus, self.codec = bus, Codec()
        self.stick = (0, 0)
        self.lock = threading.Lock()
        self.stop = threading.Event()
        self.sent = {"positions": 0, "heartbeats": 0}
        self.max_speed = max_speed

    def set(self, x, y):
        if not (-100 <= x <= 100 and -100 <= y <= 100):
            raise ValueError("a stick position is -100..100: %r, %r" % (x, y))
        with self.lock:
            self.stick = (int(x), int(y))

    def run(self, timeline=None, seconds=None):
        """Sends until stop (or the timeline's end plus `seconds`), paced by the monotonic clock
        (a hardware-in-the-loop test runs in real time); the stick is centred before it stops."""
        start = time.monotonic()
        next_pos = next_beat = start
        if self.max_speed is not None:
            self.bus.send(self.codec.encode("MaxSpeed", Speed=self.max_speed))
        end = None
        if timeline is not None:
            end = timeline[-1][0] + (seconds or 0)
        elif seconds:
            end = seconds
        k = 0
        while not self.stop.is_set():
            now = time.monotonic()
            t = now - start
            if end is not None and t >= end:
                break
            if timeline is not None:
                while k + 1 < len(timeline) and timeline[k + 1][0] <= t:
                    k += 1
                if timeline[k][0] <= t:
                    self.set(timeline[k][1], timeline[k][2])
            if now >= next_pos:
                with self.lock:
                    x, y = self.stick
                self.bus.send(self.codec.encode("JoystickPosition", X=x, Y=y))
                self.sent["positions"] += 1
                next_pos += POSITION_S
            if now >= next_beat:
                self.bus.send(self.codec.encode("JsmHeartbeat", Pattern=HEARTBEAT))
                self.sent["heartbeats"] += 1
                next_beat += HEARTBEAT_S
            time.sleep(max(0.0, min(next_pos, next_beat) - time.monotonic()))
        for _ in range(3):  # let go of the stick before going silent
            self.bus.send(self.codec.encode("JoystickPosition", X=0, Y=0))
            self.sent["positions"] += 1
        return dict(self.sent)


class FirmwareStick:
    """A firmware's motor commands as the stick: the firmware (iwfw-serial --firmware NAME) drives
    a simulated chair (iwbridge, real time) through a Chain, and each command (l, r) it gives is
    turned back into the joystick that the joystick firmware's mix would map to it: forward
    y = (l + r) / 2 and turn x = (l - r) / (2 turn), over the speed limit `max` (the scenario
    robot's `max` and `turn` params, 0.8 and 0.5 by default), in -100..100. So a real power module
    on the bus drives its chair as the simulated one is driven."""

    def __init__(self, joystick, chain):
        self.joystick, self.chain = joystick, chain
        self.max = float(chain.param.get("max", "0.8"))
        self.turn = float(chain.param.get("turn", "0.5"))
        self.commands = 0

    def stick(self, left, right):
        l, r = left / 10000.0, right / 10000.0
        y = (l + r) / 2 / self.max
        x = (l - r) / (2 * self.turn) / self.max
        clamp = lambda v: max(-100, min(100, int(round(v * 100))))
        return clamp(x), clamp(y)

    def run(self):
        """Relays between the firmware and the bridge until the firmware ends or the joystick is
        stopped; the bridge's summary."""
        import select
        c = self.chain
        c.start()
        try:
            while not self.joystick.stop.is_set():
                select.select([c.boards.fd, c.fw.fd], [], [], 0.01)
                for m in c.fw.read():
                    if m.type == iwproto.MOTORS and m.fields["enable"]:
                        self.joystick.set(*self.stick(m.fields["left"], m.fields["right"]))
                        self.commands += 1
                    c.boards.send(m)
                for m in c.boards.read():
                    c.fw.send(m)
                c.fw.flush()
                c.boards.flush()
                if c.firmware.poll() is not None or c.boards.closed:
                    break
        finally:
            self.joystick.set(0, 0)
            summary = c.stop()
        return summary
