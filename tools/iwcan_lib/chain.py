# SPDX-License-Identifier: MIT
"""A firmware and the world, with iwcan between them: iwbridge in virtual mode (a scenario of its
own, or a chair of the world server's over LCM) on one pty, a firmware linked against the HAL's
serial backend (iwfw-serial) on a pty of iwcan's, so that iwcan is the control software to the
bridge and the boards to the firmware (relay.py)."""
import json
import math
import os
import signal
import subprocess
import time
import xml.etree.ElementTree as ET

import iwproto
from iwcan_lib import relay


class Chain:
    def __init__(self, tools, workdir, firmware, world=None, server=None, lcm=None, robot=1,
                 lockstep=False, cycles=None, cycle_ms=None):
        self.tools, self.firmware_name = tools, firmware
        self.world, self.server, self.lcm, self.robot = world, server, lcm, robot
        self.lockstep, self.cycles = lockstep, cycles
        self.bridge_link = os.path.join(workdir, "iwcan-bridge")
        self.fw_link = os.path.join(workdir, "iwcan-boards")
        if world:
            self.params = subprocess.run([tools["iwsim"], "params", str(world), str(robot)],
                                         capture_output=True, text=True, check=True).stdout.strip()
            self.cycle_s = float(ET.parse(world).getroot().get("CycleTime", "100")) / 1000.0
        else:  # a chair of the world server's: its <Param>s and encoder from the registration file
            root = ET.parse(server).getroot()
            items = ["%s=%s" % (q.get("Name"), q.get("Value")) for q in root.iter("Param")]
            enc = root.find("Encoder")
            if enc is not None:
                items += ["wheel_radius=" + enc.get("WheelRadius", "0.17"),
                          "ticks_per_rev=" + enc.get("TicksPerRev", "1024")]
            self.params = ",".join(items)
            self.cycle_s = (cycle_ms or 50) / 1000.0
        p = dict(item.split("=", 1) for item in self.params.split(",") if "=" in item)
        self.param = p
        radius, ticks = float(p.get("wheel_radius", "0.17")), float(p.get("ticks_per_rev", "1024"))
        self.mm_per_tick = 2 * math.pi * radius / ticks * 1000.0

    def start(self):
        t = self.tools
        args = [t["iwbridge"], "--mode", "virtual", "--pty", self.bridge_link, "--robot", str(self.robot),
                "--json", "--exit-on-hangup"]
        args += ["--world", str(self.world)] if self.world else ["--server", str(self.server), "--lcm", self.lcm]
        if self.lockstep:
            args.append("--lockstep")
        self.bridge = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for _ in range(200):
            if os.path.exists(self.bridge_link) or self.bridge.poll() is not None:
                break
            time.sleep(0.025)
        if not os.path.exists(self.bridge_link):
            raise RuntimeError("iwbridge made no pty: " + self.bridge.communicate()[1])
        self.boards = relay.open_tty(self.bridge_link)
        self.fw, self.fw_slave = relay.new_pty(self.fw_link)
        fw_args = [t["iwfw_serial"], "--tty", self.fw_link, "--firmware", self.firmware_name,
                   "--cycle-ms", str(round(self.cycle_s * 1000))]
        if self.params:
            fw_args += ["--params", self.params]
        if self.cycles:
            fw_args += ["--cycles", str(self.cycles)]
        self.firmware = subprocess.Popen(fw_args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def kill(self):
        """After a start that failed midway: whatever it began, ended."""
        for name in ("firmware", "bridge"):
            proc = getattr(self, name, None)
            if proc is not None and proc.poll() is None:
                proc.kill()
                proc.communicate()
        if os.path.lexists(self.fw_link):
            os.unlink(self.fw_link)

    def stop(self):
        """Motors off (a MOTORS with enable 0 to the bridge), the firmware and the bridge ended;
        the bridge's summary."""
        if not self.boards.closed:
            self.boards.send(iwproto.Message(iwproto.MOTORS, 0, {"left": 0, "right": 0, "enable": 0}))
            self.boards.flush()
        if self.firmware.poll() is None:
            self.firmware.send_signal(signal.SIGTERM)
        try:
            self.firmware.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            self.firmware.kill()
            self.firmware.communicate()
        os.close(self.boards.fd)
        try:
            out, err = self.bridge.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            self.bridge.send_signal(signal.SIGTERM)
            out, err = self.bridge.communicate(timeout=10)
        os.close(self.fw_slave)
        os.close(self.fw.fd)
        if os.path.lexists(self.fw_link):
            os.unlink(self.fw_link)
        return json.loads(out) if out.strip().startswith("{") else {"error": err[-500:]}
