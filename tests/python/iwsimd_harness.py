# SPDX-License-Identifier: MIT
"""What the iwsimd tests share: the 2008 lab and grid, a Ciber-Rato registration, a server on a free
loopback port, and processes that never outlive their test (conftest.py stops what is left)."""
import json
import os
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import iwclient  # noqa: E402

LABS = "tests/data/ciberrato-labs/CiberRato2008"
LAB = LABS + "/Ciber2008_FinalLab.xml"
GRID = LABS + "/Ciber2008_FinalGrid.xml"
CIBER = ('<Robot Name="c{id}" Id="{id}"><IRSensor Id="0" Angle="0"/><IRSensor Id="1" Angle="60"/>'
         '<IRSensor Id="2" Angle="-60"/><IRSensor Id="3" Angle="180"/></Robot>')


free_port = iwclient.free_port


def lcm_types():
    sys.path.insert(0, os.environ["IWSIM_LCM_PYTHON"])
    import lcm
    import iwsim as types
    return lcm, types


_running = []  # processes not finished yet: conftest.py stops them after each test


def stop_leftovers():
    """Kills whatever a test left running (a failure midway)."""
    while _running:
        p = _running.pop()
        if p.poll() is None:
            p.kill()
        p.communicate()


def spawn(args):
    """A process of the test's, stopped after the test if it is still running."""
    p = subprocess.Popen([str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    _running.append(p)
    return p


class Server:
    def __init__(self, root, *extra, lab=LAB, grid=GRID):
        self.port = free_port()
        self.p = spawn([os.environ["IWSIMD"], "--lab", root / lab, "--grid", root / grid,
                        "--port", self.port, "--json", *extra])
        line = self.p.stderr.readline()
        assert "listening on 127.0.0.1:%d" % self.port in line, line + self.p.stderr.read()
        self.addr = ("127.0.0.1", self.port)

    def finish(self, stop=False):
        """The server's summary; stop=True ends a server that has no --cycles."""
        if stop:
            self.p.send_signal(signal.SIGTERM)
        out, err = self.p.communicate(timeout=20)
        _running.remove(self.p)
        assert self.p.returncode == 0, err
        return json.loads(out)


def gps(m):
    g = m.find("Sensors/GPS")
    return float(g.get("X")), float(g.get("Y"))
