# SPDX-License-Identifier: MIT
"""A robot registered the Ciber-Rato way senses as on the real server: its default IR sensors, the
parameters' noise, live readings before the start, NBeacons, the start's timing, the score
before the start and the Lab's wall order. The expected values come from ciberrato_model.py, the
real server's algorithm worked out independently; the start pose's readings are those measured
on the real server (issue 16: {2.0, 1.2, 1.2, 0.3})."""
import json
import math
import os
import statistics
import subprocess

import ciberrato_model as model
from iwsimd_harness import Server, iwclient

LABS = "tests/data/ciberrato-labs/CiberRato2009"
LAB = LABS + "/Ciber2009_FinalLab.xml"
GRID = LABS + "/Ciber2009_FinalGrid.xml"
NOISE_FREE = "tests/data/server/noise_free_param.xml"
LIBROBSOCK = '<Robot Name="ref" Id="{id}"></Robot>'  # libRobSock's registration: no IRSensor
# The scripted robot: a turn on the spot, a straight run and an arc, clear of everything.
SCRIPT = [(-0.04, 0.04)] * 40 + [(0.06, 0.06)] * 15 + [(0.05, -0.03)] * 25


def Daemon(root, param, *extra):
    """iwsimd in the 2009 final lab with these parameters."""
    return Server(root, "--param", root / param, "--agent-timeout-ms", 20000, *extra, lab=LAB, grid=GRID)


def ir(m):
    return [float(e.get("Value")) for e in m.iter("IRSensor")]


def buttons(m):
    return m.find("Buttons").get("Start")


def until_started(agent):
    """Skips the Measures sent while stopped; the first with Start="On"."""
    while True:
        m = agent.measures()
        if buttons(m) == "On":
            return m


def test_a_ciber_rato_robot_senses_and_starts_as_on_the_real_server(root):
    """libRobSock's registration gets the real server's four IR sensors (0, +60, -60, 180 degrees
    on the rim), readings are live while stopped, the step that reads Start sends Time="0" with
    Start="On" and the answer to it moves the robot in step 1; with the parameters' noise at 0,
    every IR, compass and beacon reading of an 80-cycle run is the real server's."""
    lab = model.Lab(root / LAB)
    sv = Daemon(root, NOISE_FREE, "--lockstep")
    a = iwclient.Agent.robot(sv.addr, LIBROBSOCK.format(id=1))
    assert a.parameters.get("NBeacons") == "1"  # the lab's one beacon (libRobSock sizes by it)
    for k in ("ReturnTimePenalty", "CollisionWallPenalty", "TargetReward", "HomeReward"):
        assert a.parameters.get(k) is not None, k
    stopped = a.measures()
    assert stopped.get("Time") == "0" and buttons(stopped) == "Off"
    assert ir(stopped) == [2.0, 1.2, 1.2, 0.3]  # measured on the real server at this pose
    assert all(e.get("Status") is None for e in stopped.iter("IRSensor"))
    assert [e.get("Id") for e in stopped.iter("IRSensor")] == ["0", "1", "2", "3"]
    b = iwclient.Agent.robot(sv.addr, LIBROBSOCK.format(id=4))  # a robot the first one sees
    a.drain()
    viewer = iwclient.Agent.viewer(sv.addr)
    # Stopped, the readings follow the world: the back sensor now sees robot 4.
    while True:
        m = a.measures()
        if ir(m)[3] != 0.3:
            break
    assert ir(m) == [2.0, 1.2, 1.2, 0.7] and m.get("Time") == "0"
    viewer.send("<Start/>")
    me = model.Robot(1.5, 10.5, -90)
    other = model.Robot(1.5, 13.0, 90)
    first = until_started(a)
    assert first.get("Time") == "0"  # the step that read Start does not move
    until_started(b)
    m = first
    for t, (left, right) in enumerate(SCRIPT, start=1):
        a.actions(left, right)
        b.actions(0, 0)
        x, y = me.step(left, right)
        # The script is clear of the walls and of robot 4 (its precondition, in the model).
        assert model.wall_distance(lab, (x, y)) >= 0.5 and math.hypot(x - other.x, y - other.y) >= 1
        me.x, me.y = x, y
        m = a.measures()
        b.measures()
        assert m.get("Time") == str(t)
        s = m.find("Sensors")
        assert ir(m) == me.ir_values(lab, [other]), t
        assert float(s.get("Compass")) == me.compass(), t
        beacon = s.find("BeaconSensor").get("Value")
        want = me.beacon(lab, 0)
        assert beacon == ("NotVisible" if want is None else "%d" % want), t
    # The step-1 check above is what the timing means: were the first move one cycle late, the
    # pose (and so every reading after the turn began) would be one cycle behind.
    summary = sv.finish(stop=True)
    assert summary["lockstep_timeouts"] == 0


def test_the_compass_carries_the_parameters_noise(root):
    """CompassNoise is applied (5 degrees here); with 0 the compass is exact (above)."""
    sv = Daemon(root, "tests/data/server/compass_noise_param.xml", "--lockstep", "--autostart")
    a = iwclient.Agent.robot(sv.addr, LIBROBSOCK.format(id=1))
    me = model.Robot(1.5, 10.5, -90)
    errors = []
    for _ in range(300):
        m = a.measures()
        e = float(m.find("Sensors").get("Compass")) - me.compass()
        errors.append((e + 180) % 360 - 180)
        a.actions(0, 0)
    sv.finish(stop=True)
    sd = statistics.pstdev(errors)
    assert 4.0 < sd < 6.0, sd  # the library's own 2 degrees would give about 2


def test_the_score_is_0_before_the_start_and_walls_go_out_counter_clockwise(root):
    """The viewer status says Score="0" while stopped (Ciber-Rato's), and the Lab message lists
    every wall counter-clockwise, as the real server reverses a wall read clockwise."""
    sv = Daemon(root, NOISE_FREE)
    a = iwclient.Agent.robot(sv.addr, LIBROBSOCK.format(id=1))
    v = iwclient.Agent.viewer(sv.addr)
    status = v.receive_root("Robot")
    assert status.get("Score") == "0" and status.get("State") == "Stopped"
    v.send("<LabReq/>")
    got = v.receive_root("Lab")
    walls = [[(float(c.get("X")), float(c.get("Y"))) for c in w.iter("Corner")] for w in got.iter("Wall")]
    lab = model.Lab(root / LAB)
    assert walls == [w.corners for w in lab.walls[1:]]
    assert all(model.signed_area(w) > 0 for w in walls)
    # The file has clockwise walls (so the test shows the reversal).
    import xml.etree.ElementTree as ET
    raw = [[(float(c.get("X")), float(c.get("Y"))) for c in w.iter("Corner")]
           for w in ET.parse(root / LAB).getroot().iter("Wall")]
    assert any(model.signed_area(w) < 0 for w in raw)
    a.close()
    sv.finish(stop=True)


def test_a_libRobSock_like_c_agent_sizes_its_beacons_from_the_reply_and_reads_them(root):
    """The C test agent (tests/ciber_agent.c) keeps only the beacons NBeacons made room for: it
    must see the lab's beacon every cycle, and its IR and compass readings must be the real
    server's as it turns on the spot."""
    lab = model.Lab(root / LAB)
    sv = Daemon(root, NOISE_FREE, "--lockstep", "--autostart")
    p = subprocess.run([os.environ["IWSIM_CIBER_AGENT"], "127.0.0.1", str(sv.port), "40", "-0.05", "0.05"],
                       capture_output=True, text=True, timeout=60)
    sv.finish(stop=True)
    assert p.returncode == 0, p.stderr
    lines = [json.loads(l) for l in p.stdout.splitlines()]
    assert len(lines) == 40
    me = model.Robot(1.5, 10.5, -90)
    for k, got in enumerate(lines):
        # Measures 1 comes before its first answer; answer k moves the robot in step k + 1.
        if k > 0:
            me.x, me.y = me.step(-0.05, 0.05)
        assert got["time"] == k + 1
        assert got["beacons"] == 1 and got["ready"] == [1] and got["ignored"] == 0, got
        want = me.beacon(lab, 0)
        assert got["beacon"] == ["NotVisible" if want is None else "%d" % want], k
        assert got["ir"] == me.ir_values(lab), k
        assert got["compass"] == me.compass(), k
