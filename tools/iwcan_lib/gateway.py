# SPDX-License-Identifier: MIT
"""The simulated chair as the CAN bus's power module (iwcan pm).

    CAN bus  --joystick-->  Gateway  --INPUTS (the stick)-->  iwfw-serial --firmware joystick
                            (the boards to the firmware)  <--MOTORS--
                            Gateway  --MOTORS-->  iwbridge --mode virtual (the world)
                                     <--report set (proximity, encoders, inputs, status)--
    CAN bus  <--PM frames (distance, current, battery) and iwsim's own (encoders, proximity)--

The joystick firmware is the real one, linked against the HAL's serial backend, so the stick's
mapping (speed range, acceleration limit) is exactly the in-process one's. The gateway only puts
the bus's stick into the boards' INPUTS and holds the motors at 0 while the joystick is silent.

Lockstep: each joystick frame is one control cycle (the report set waits for it), so a run is
reproducible whatever the bus's timing. Real time: the latest stick goes into every report set,
and no joystick frame or heartbeat for watchdog_ms zeroes the motors (a logged, counted fault).
"""
import collections
import os
import select
import sys
import threading
import time

import can

import iwproto
from iwcan_lib.chain import Chain
from iwcan_lib.codec import BadFrame, Codec

# Power-module models (documented in tools/IWCAN.md): each motor draws 20 A at full power, the
# electronics 0.5 A; a 50 Ah battery.
AMPS_PER_MOTOR = 20.0
IDLE_AMPS = 0.5
CAPACITY_AH = 50.0
OUTPUT_NAMES = ("BatteryLevel", "MotorCurrent", "DistanceCounter", "IwsimProximity", "IwsimEncoders",
                "IwsimFault")
MAX_QUEUE = 4096  # frames waiting to be read; beyond it the oldest go (counted)
MAX_SET = 64      # frames in one report set from iwbridge (it sends 4)
MAX_HELD = 16     # report sets waiting for a joystick frame (lockstep holds at most 2)


class Gateway:
    def __init__(self, bus, world, robot=1, lockstep=False, watchdog_ms=100, cycles=None,
                 capture=None, workdir=".", tools=None, server=None, lcm=None, log=sys.stderr,
                 cycle_ms=None):
        self.bus, self.world, self.robot, self.lockstep = bus, world, robot, lockstep
        self.watchdog_s = watchdog_ms / 1000.0
        self.cycles, self.workdir, self.log = cycles, workdir, log
        self.server, self.lcm = server, lcm
        self.cycle_ms = cycle_ms  # the world server's cycle (a scenario gives its own)
        self.tools = tools or {}
        self.codec = Codec()
        self.capture = can.Logger(capture) if capture else None
        self.queue = collections.deque()
        self.queue_lock = threading.Lock()
        self.wake_r, self.wake_w = os.pipe()
        os.set_blocking(self.wake_r, False)
        os.set_blocking(self.wake_w, False)
        self.stop = threading.Event()
        self.counters = {"frames_in": 0, "frames_out": 0, "bad": collections.Counter(),
                         "watchdog_trips": 0, "cycles": 0, "queue_dropped": 0, "bus_errors": 0,
                         "own_echoes": 0, "report_frames_dropped": 0, "report_sets_dropped": 0}
        self.own_ids = {self.codec.db.get_message_by_name(n).frame_id for n in OUTPUT_NAMES}
        self.joy_fifo = collections.deque(maxlen=MAX_QUEUE)
        self.latest = (0, 0)
        self.last_heard = None
        self.tripped = False
        self.sim_us = 0
        self.motors = (0, 0)
        self.travel = [0, 0]
        self.last_ticks = None
        self.charge_used_ah = 0.0
        self.next_current_us = self.next_second_us = 0
        self.faults = 0
        self.max_speed = 100  # %: MaxSpeed frames set it
        # Lockstep: when the joystick frame behind the report set in the firmware's hands came,
        # and from each such frame to the command it caused (s).
        self.answering = None
        self.latency_s = collections.deque(maxlen=100000)
        # The watchdog's record: how long from the last word heard to the first zeroed command,
        # one entry a trip.
        self.trip_silent_since = None
        self.zeroed_after_ms = []

    # --- the bus -------------------------------------------------------------------------------

    def _receive(self):
        while not self.stop.is_set():
            try:
                msg = self.bus.recv(timeout=0.05)
            except can.CanError as e:  # reported, not fatal
                self.counters["bus_errors"] += 1
                print("iwcan: bus error: %s" % e, file=self.log)
                time.sleep(0.01)
                continue
            if msg is None:
                continue
            with self.queue_lock:
                if len(self.queue) >= MAX_QUEUE:
                    self.queue.popleft()
                    self.counters["queue_dropped"] += 1
                self.queue.append((msg, time.monotonic()))
            try:
                os.write(self.wake_w, b"\0")  # the main loop sleeps in select: wake it
            except BlockingIOError:
                pass  # a wake-up is already waiting

    def _send(self, name, **values):
        msg = self.codec.encode(name, timestamp=self.sim_us / 1e6, **values)
        try:
            self.bus.send(msg)
            self.counters["frames_out"] += 1
        except can.CanError as e:
            self.counters["bus_errors"] += 1
            print("iwcan: bus error sending %s: %s" % (name, e), file=self.log)
        if self.capture:
            self.capture.on_message_received(msg)

    def _take_frames(self, limit=2000):
        """Acts on what came (at most `limit` a pass, so a flood never starves the cycle)."""
        with self.queue_lock:
            batch = [self.queue.popleft() for _ in range(min(limit, len(self.queue)))]
        for msg, arrival in batch:
            if msg.arbitration_id in self.own_ids and msg.is_extended_id:
                # What this power module sent (udp_multicast loops a sender's frames back to it).
                self.counters["own_echoes"] += 1
                continue
            self.counters["frames_in"] += 1
            if self.capture:
                msg.timestamp = self.sim_us / 1e6
                self.capture.on_message_received(msg)
            try:
                name, values = self.codec.decode(msg)
            except BadFrame as e:
                self.counters["bad"][e.kind] += 1
                continue
            if name == "JoystickPosition":
                self.latest = (int(values["X"]), int(values["Y"]))
                self.joy_fifo.append((self.latest, arrival))
                self.last_heard = time.monotonic()
            elif name == "JsmHeartbeat":
                self.last_heard = time.monotonic()
            elif name == "MaxSpeed":  # the power module scales the stick by it
                self.max_speed = int(values["Speed"])

    # --- the watchdog --------------------------------------------------------------------------

    def _watch(self):
        if self.lockstep:
            return
        silent = self.last_heard is None or time.monotonic() - self.last_heard > self.watchdog_s
        if silent and not self.tripped:
            self.tripped = True
            self.trip_silent_since = self.last_heard if self.last_heard is not None else self.started
            self.counters["watchdog_trips"] += 1
            self.faults |= 1
            print("iwcan: fault: no joystick frame or heartbeat for %d ms: motors 0"
                  % round(self.watchdog_s * 1000), file=self.log)
            self._send("IwsimFault", Faults=self.faults, Cycle=self.counters["cycles"])
        elif not silent and self.tripped:
            self.tripped = False
            self.faults &= ~1
            print("iwcan: the joystick is back", file=self.log)
            self._send("IwsimFault", Faults=self.faults, Cycle=self.counters["cycles"])

    # --- the power module's frames -------------------------------------------------------------

    def _pm_frames(self, report):
        enc, prox = report.get(iwproto.ENCODERS), report.get(iwproto.PROXIMITY)
        if enc:
            ticks = (enc.fields["left"], enc.fields["right"])
            if self.last_ticks is not None:
                for k in range(2):
                    self.travel[k] += abs(ticks[k] - self.last_ticks[k])
            self.last_ticks = ticks
        l, r = (abs(m) / 10000.0 for m in self.motors)
        amps = IDLE_AMPS + AMPS_PER_MOTOR * (l + r)
        self.charge_used_ah += amps * self.cycle_s / 3600.0
        if prox:
            for k, (kind, status, value) in enumerate(prox.channels):
                self._send("IwsimProximity", Channel=k, Count=len(prox.channels),
                           Status=min(status, 2), Distance=value if kind == 0 else 0)
        if self.sim_us >= self.next_current_us:
            self.next_current_us = self.sim_us + 200000
            self._send("MotorCurrent", Current=min(6553.5, round(amps, 1)))
        if self.sim_us >= self.next_second_us:
            self.next_second_us = self.sim_us + 1000000
            level = max(0, min(100, round(100 * (1 - self.charge_used_ah / CAPACITY_AH))))
            self._send("BatteryLevel", Level=level)
            mm = [int(round(t * self.mm_per_tick)) % (1 << 32) for t in self.travel]
            self._send("DistanceCounter", Left=mm[0], Right=mm[1])
        if enc:  # last: it marks the cycle's end
            self._send("IwsimEncoders", LeftTicks=enc.fields["left"], RightTicks=enc.fields["right"])

    # --- the boards' protocol ------------------------------------------------------------------

    def _release(self, frames, stick):
        """A report set to the firmware, with the bus's stick in INPUTS."""
        report = {}
        for m in frames:
            if m.type == iwproto.INPUTS:  # % of the stick's travel -> 1/10000, at the speed setting
                m.fields["jx"] = stick[0] * self.max_speed
                m.fields["jy"] = stick[1] * self.max_speed
            if m.type == iwproto.STATUS:
                self.sim_us = m.fields["time"]
            report[m.type] = m
            self.fw.send(m)
        self.counters["cycles"] += 1
        self._pm_frames(report)

    def _setup(self):
        self.chain = Chain(self.tools, self.workdir, "joystick", world=self.world, server=self.server,
                           lcm=self.lcm, robot=self.robot, lockstep=self.lockstep, cycles=self.cycles,
                           cycle_ms=self.cycle_ms)
        self.cycle_s, self.mm_per_tick = self.chain.cycle_s, self.chain.mm_per_tick
        try:
            self.chain.start()
        except Exception:  # no child left running, the capture closed
            self.chain.kill()
            if self.capture:
                self.capture.stop()
            raise
        self.boards, self.fw, self.firmware = self.chain.boards, self.chain.fw, self.chain.firmware

    def run(self):
        """Until the firmware ends (--cycles) or stop is set; the summary."""
        self._setup()
        self.started = time.monotonic()
        reader = threading.Thread(target=self._receive, daemon=True)
        reader.start()
        held, current = [], []
        try:
            while not self.stop.is_set():
                ready = select.select([self.boards.fd, self.fw.fd, self.wake_r], [], [], 0.005)[0]
                if self.wake_r in ready:
                    try:
                        os.read(self.wake_r, 4096)
                    except BlockingIOError:
                        pass
                self._take_frames()
                self._watch()
                for m in self.fw.read():
                    if m.type == iwproto.MOTORS:
                        if self.tripped:
                            m.fields["left"] = m.fields["right"] = 0
                            if self.trip_silent_since is not None:
                                self.zeroed_after_ms.append(round((time.monotonic() - self.trip_silent_since) * 1000))
                                self.trip_silent_since = None
                        self.motors = (m.fields["left"], m.fields["right"])
                        if self.answering is not None:  # lockstep: the command a frame caused
                            self.latency_s.append(time.monotonic() - self.answering)
                            self.answering = None
                    self.boards.send(m)
                for m in self.boards.read():
                    if m.type == iwproto.HELLO:
                        self.fw.send(m)
                        continue
                    current.append(m)
                    if len(current) > MAX_SET:  # a set that never ends: its frames go (counted)
                        self.counters["report_frames_dropped"] += len(current)
                        current = []
                    if m.type == iwproto.STATUS:  # a report set is complete
                        held.append(current)
                        current = []
                        if len(held) > MAX_HELD:  # the oldest set waiting goes (counted)
                            held.pop(0)
                            self.counters["report_sets_dropped"] += 1
                while held and (not self.lockstep or self.joy_fifo):
                    if self.lockstep:
                        stick, self.answering = self.joy_fifo.popleft()
                    else:
                        stick = (0, 0) if self.tripped else self.latest
                    self._release(held.pop(0), stick)
                self.fw.flush()
                self.boards.flush()
                if self.fw.closed or self.firmware.poll() is not None and not self.fw.read():
                    if self.firmware.poll() is not None:
                        break
                if self.boards.closed:
                    break
        finally:
            self.stop.set()
            self._shutdown()
            reader.join(timeout=1)
        return self.summary()

    def run_with(self, driver, join_s=None):
        """run() with driver(self) beside it on a thread of its own (a joystick module, a feeder);
        the summary once both are done."""
        t = threading.Thread(target=driver, args=(self,), daemon=True)
        t.start()
        s = self.run()
        t.join(timeout=join_s)
        return s

    def _shutdown(self):
        # Motors off first (as the serial bridge does on exit), then the children, then the capture.
        self.bridge_summary = self.chain.stop()
        if self.capture:
            self.capture.stop()
        os.close(self.wake_r)
        os.close(self.wake_w)

    def summary(self):
        c = dict(self.counters)
        c["bad"] = dict(c["bad"])
        c["zeroed_after_ms"] = self.zeroed_after_ms
        b = self.bridge_summary
        c["robot"] = {k: b.get(k) for k in ("x", "y", "dir", "hash", "collisions") if k in b}
        c["bridge"] = b
        return c
