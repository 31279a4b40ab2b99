# SPDX-License-Identifier: MIT
"""iwsimd as Ciber-Rato's agents see it: its robot model (disc, IR geometry, kinematics), requests
and latencies, the optional sensors, the progress fields, panels, robot beacons and the legacy
binary robot."""
import json
import math
import os
import signal
import socket

import pytest

from iwsimd_harness import CIBER, Server, free_port, gps, iwclient, lcm_types, spawn


def requested_run(root, *extra):
    """One Ciber-Rato agent turning on the spot for 40 cycles, asking every cycle for IRSensor0 and
    the Compass, and in the first cycle a third sensor too; every Measures it got."""
    sv = Server(root, "--lockstep", "--autostart", "--no-noise", "--agent-timeout-ms", 20000, *extra)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    got = []
    for n in range(40):
        got.append(a.measures())
        extra_ask = ' IRSensor1="Yes"' if n == 0 else ""
        a.send('<Actions LeftMotor="0.15" RightMotor="-0.15"><SensorRequests IRSensor0="Yes" '
               'Compass="Yes"%s/></Actions>' % extra_ask)
    got.append(a.measures())
    return got, sv.finish(stop=True)


def test_requestable_sensors_latencies_and_requests_per_cycle(root):
    """Ciber-Rato's requests and latencies (the parameters' *Requestable, *Latency,
    NRequestsPerCycle): a requestable sensor goes out only in the Measures after the Actions that
    asked for it, at most N requests a cycle count, and a sensor with latency L shows the reading
    of L cycles before (its default until then)."""
    plain, _ = requested_run(root)
    asked, s = requested_run(root, "--param", root / "tests/data/server/requests_param.xml")
    first = asked[0].find("Sensors")
    assert first.find("IRSensor") is None and first.get("Compass") is None  # nothing asked yet
    assert first.get("Collision") == "No" and first.get("Ground") is not None  # not requestable
    second = asked[1].find("Sensors")
    assert [e.get("Id") for e in second.iter("IRSensor")] == ["0"]  # IRSensor1 was the third ask
    assert s["requests_refused"] == 1
    ir = lambda m: m.find("Sensors/IRSensor").get("Value")
    compass = lambda m: m.find("Sensors").get("Compass")
    truth_ir = [ir(m) for m in plain]
    truth_compass = [compass(m) for m in plain]
    # It turned: the readings change from cycle to cycle, so a wrong delay shows.
    assert len(set(truth_compass)) > 5 and len(set(truth_ir)) > 3
    for t in range(1, 41):  # asked[t] answers the request made on asked[t - 1]
        # The state is recorded once a cycle from the first Measures on: index t holds cycle t's.
        assert ir(asked[t]) == (truth_ir[t - 3] if t >= 3 else "0"), t
        assert compass(asked[t]) == (truth_compass[t - 2] if t >= 2 else "0"), t


def test_ciber_rato_robots_are_discs_with_ciber_ratos_ir_values(root, tmp_path):
    """A Ciber-Rato registration gets Ciber-Rato's robot: a disc of diameter 1 with its IR sensors on
    the rim, seeing by its three rays. CIBERRATO-PROTOCOL.md's hand-checked values: a robot at
    (5, 7) heading 0 in a lab 10 m wide reads "0.2" in front (the limit, 4.5 m from the rim) and
    "0.3" on its right (-60 degrees) from a robot at (5, 3), which is partly in that cone."""
    lab, grid = tmp_path / "lab.xml", tmp_path / "grid.xml"
    lab.write_text('<Lab Name="open" Width="10" Height="14"></Lab>\n')
    grid.write_text('<Grid><Position X="5" Y="7" Dir="0"/><Position X="5" Y="3" Dir="0"/></Grid>\n')
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--lab", str(lab), "--grid", str(grid), "--port",
                          str(port), "--lockstep", "--agents", "2", "--autostart", "--no-noise",
                          "--cycles", "3", "--agent-timeout-ms", "20000", "--json"])
    assert "listening" in p.stderr.readline()
    a = iwclient.Agent.robot(("127.0.0.1", port), CIBER.format(id=1))
    b = iwclient.Agent.robot(("127.0.0.1", port), CIBER.format(id=2))
    for _ in range(3):
        m = a.measures()
        b.measures()
        a.actions(0, 0)
        b.actions(0, 0)
    ir = iwclient.ir_values(m)
    assert ir[0] == 0.2 and ir[2] == 0.3
    p.communicate(timeout=20)


def test_a_ciber_rato_robots_ground_is_the_target_that_holds_all_of_it(root, tmp_path):
    """Ciber-Rato's Ground (CIBERRATO-PROTOCOL.md 6.4): the target that fully contains the robot,
    not the one its centre is over (the seed's rule, which Intellwheels robots keep)."""
    lab, grid = tmp_path / "lab.xml", tmp_path / "grid.xml"
    lab.write_text('<Lab Name="targets" Width="20" Height="14">\n'
                   '<Target X="5" Y="7" Radius="1"/>\n<Target X="15" Y="7" Radius="1.5"/>\n</Lab>\n')
    # 0.45 m off the first target's centre: all of it inside. 1.2 m off the second's: its centre
    # is in, its rim out. 0.8 m off the second's: inside.
    grid.write_text('<Grid><Position X="5.45" Y="7" Dir="0"/><Position X="15" Y="8.2" Dir="0"/>'
                    '<Position X="14.2" Y="7" Dir="0"/></Grid>\n')
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--lab", str(lab), "--grid", str(grid), "--port",
               str(port), "--lockstep", "--agents", "3", "--autostart", "--no-noise",
               "--cycles", "2", "--agent-timeout-ms", "20000", "--json"])
    assert "listening" in p.stderr.readline()
    agents = [iwclient.Agent.robot(("127.0.0.1", port), CIBER.format(id=k)) for k in (1, 2, 3)]
    grounds = []
    for _ in range(2):
        grounds = [a.measures().find("Sensors").get("Ground") for a in agents]
        for a in agents:
            a.actions(0, 0)
    assert grounds == ["0", "-1", "1"]
    p.communicate(timeout=20)


def test_only_the_ciber_rato_robot_that_moved_is_told_of_a_collision(root, tmp_path):
    """Ciber-Rato flags a robot-robot contact on the robot moving towards the other
    (CIBERRATO-PROTOCOL.md 6.3): robot 1 drives into robot 2, which stands still. Robot 1's
    Collision sensor and its viewer status say so; robot 2's never do."""
    lab, grid = tmp_path / "lab.xml", tmp_path / "grid.xml"
    lab.write_text('<Lab Name="open" Width="10" Height="14"></Lab>\n')
    grid.write_text('<Grid><Position X="3" Y="7" Dir="0"/><Position X="4.6" Y="7" Dir="0"/></Grid>\n')
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--lab", str(lab), "--grid", str(grid), "--port", str(port),
               "--lockstep", "--agents", "2", "--autostart", "--no-noise", "--cycles", "15",
               "--agent-timeout-ms", "20000", "--json"])
    assert "listening" in p.stderr.readline()
    a = iwclient.Agent.robot(("127.0.0.1", port), CIBER.format(id=1))
    b = iwclient.Agent.robot(("127.0.0.1", port), CIBER.format(id=2))
    v = iwclient.Agent.viewer(("127.0.0.1", port))
    told = {1: [], 2: []}
    for _ in range(14):
        told[1].append(a.measures().find("Sensors").get("Collision"))
        told[2].append(b.measures().find("Sensors").get("Collision"))
        a.actions(0.15, 0.15)
        b.actions(0, 0)
    p.communicate(timeout=20)
    shown = {1: [], 2: []}
    v.sock.setblocking(False)
    try:
        while True:
            s = iwclient.ET.fromstring(v.sock.recvfrom(65536)[0].rstrip(b"\0").decode())
            if s.tag == "Robot":
                shown[int(s.get("Id"))].append(s.get("Collision"))
    except BlockingIOError:
        pass
    assert "Yes" in told[1] and set(told[2]) == {"No"}
    assert "True" in shown[1] and set(shown[2]) == {"False"}


def test_ciber_rato_robots_move_as_ciber_ratos_do(root, tmp_path):
    """Ciber-Rato's kinematics (CIBERRATO-PROTOCOL.md 6.1-6.2): from rest at power 0.1 on both
    wheels, the filtered output after k cycles is 0.1 (1 - 0.5^k) and the robot moves that many
    units a cycle; then at (-0.05, 0.05) it turns on the spot by out_r - out_l radians a cycle.
    The poses come from the server's LCM log."""
    lcm_mod, types = lcm_types()
    log = tmp_path / "poses.lcmlog"
    sv = Server(root, "--lockstep", "--autostart", "--no-noise", "--cycles", 12,
                "--agent-timeout-ms", 20000, "--lcm", "file://%s?mode=w" % log)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    for n in range(12):
        a.measures()
        a.actions(0.1, 0.1) if n < 6 else a.actions(-0.05, 0.05)
    sv.finish()
    poses = [types.pose_t.decode(e.data) for e in lcm_mod.EventLog(str(log), "r")
             if e.channel == "IWSIM/1/POSE"]
    # The log starts after step 1, taken at registration before any command: the start pose
    # (grid position 1, heading -90 degrees). The Actions answering Measures T act in step T + 1.
    x0, y0, d0 = poses[0].x, poses[0].y, poses[0].dir
    assert len(poses) == 12 and (x0, y0) == (2.4, 12.8)
    out, travelled = 0.0, 0.0
    for k in range(1, 7):
        out = 0.5 * 0.1 + 0.5 * out
        travelled += out
        assert abs(poses[k].y - (y0 - travelled)) < 1e-9 and abs(poses[k].x - x0) < 1e-9, k
    left, right, heading = out, out, d0
    for k in range(7, 12):
        left, right = 0.5 * -0.05 + 0.5 * left, 0.5 * 0.05 + 0.5 * right
        heading += right - left
        assert abs(poses[k].dir - heading) < 1e-9, k


def test_a_panel_is_accepted_and_ignored_and_a_robot_beacon_needs_a_lab_without_beacons(root, tmp_path):
    """Ciber-Rato's other registrations: <Panel/> gets Ok and then nothing, its commands ignored;
    <RobotBeacon/> is refused in a lab with beacons and accepted as a robot in one without."""
    sv = Server(root, "--autostart", "--cycle-ms", 10)  # the 2008 lab has beacons
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    panel = iwclient.Agent(sv.addr, "<Panel/>")
    panel.send("<Stop/>")  # would stop the run if a viewer had said it
    panel.sock.settimeout(0.3)
    with pytest.raises(socket.timeout):  # and a panel gets no status lines
        panel.receive()
    a.drain()
    assert a.measures().find("Buttons").get("Start") == "On"  # still running
    with pytest.raises(iwclient.Refused, match="the lab has beacons"):
        iwclient.Agent(sv.addr, '<RobotBeacon Name="b" Id="2" Height="2"/>')
    s = sv.finish(stop=True)
    assert s["registrations"] == 2 and s["refused"] == 1 and s["unknown_root"] == 0
    lab, grid = tmp_path / "lab.xml", tmp_path / "grid.xml"
    lab.write_text('<Lab Name="open" Width="10" Height="14"></Lab>\n')
    grid.write_text('<Grid><Position X="5" Y="7" Dir="0"/></Grid>\n')
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--lab", str(lab), "--grid", str(grid), "--port",
                          str(port), "--autostart", "--cycle-ms", "10", "--json"])
    assert "listening" in p.stderr.readline()
    b = iwclient.Agent(("127.0.0.1", port), '<RobotBeacon Name="b" Id="1" Height="2"/>')
    assert b.id == 1 and b.measures().get("Time") is not None
    p.send_signal(signal.SIGTERM)
    assert json.loads(p.communicate(timeout=20)[0])["robots"] == 1


def test_the_legacy_binary_robot_registers_senses_and_drives(root):
    """Ciber-Rato's binary MicroRato robot (CIBERRATO-PROTOCOL.md 4.6): a 22-byte registration
    answered by comm 25 and the cycle time; 22-byte sense packets every cycle; 6-byte actions with
    powers as (p + 2) * 1000. Driven forward, it moves (seen by a viewer)."""
    import struct
    sv = Server(root, "--autostart", "--cycle-ms", 20, "--no-noise")
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.settimeout(5)
    s.sendto(struct.pack(">H20s", 10, b"micro"), sv.addr)
    reply, peer = s.recvfrom(64)
    assert len(reply) == 22 and struct.unpack(">HH", reply[:4]) == (25, 20)
    v = iwclient.Agent.viewer(sv.addr)
    start = v.receive_root("Robot").find("Position")
    times = []
    for _ in range(40):
        data, _ = s.recvfrom(64)
        assert len(data) == 22
        fields = struct.unpack(">11H", data)
        times.append(fields[0])
        s.sendto(struct.pack(">HHH", 2100, 2100, 0), peer)  # 0.1 on both wheels
    time_, left, right, center, light, compass, ground, collision, start_b, stop_b, end = fields
    assert times == sorted(times) and times[-1] > times[0]
    assert (start_b, stop_b) == (1, 0) and ground in (65535,) + tuple(range(10))
    assert 180 <= compass <= 540  # compass + 360, degrees
    v.drain()
    now = v.receive_root("Robot").find("Position")
    moved = math.hypot(float(now.get("X")) - float(start.get("X")), float(now.get("Y")) - float(start.get("Y")))
    assert moved > 0.5
    s.sendto(struct.pack(">H20s", 99, b"x"), sv.addr)  # not a registration: dropped, no reply
    for _ in range(3):  # the server reads the port at its cycles: let a few go by
        s.recvfrom(64)
    result = sv.finish(stop=True)
    assert result["registrations"] == 2 and result["actions"] >= 39 and result["malformed"] == 1


REAL = ('<Robot Name="r" Id="2" Type="Real" Shape="Disc" Width="0.6" Height="0.6" '
        'X="3.7" Y="12.5" DIR="-90"/>')


def test_the_referee_scores_states_and_simtime_over_the_wire(root):
    """Ciber-Rato's competitive referee as agents and viewers see it (referee.hpp). A Ciber-Rato
    robot backs into the top wall: its Score sensor goes from 300 (two targets) to 302, one
    collision. A Real robot visits both targets with its visiting LED (VisitedMask 10, then 11),
    starts its return at the second (100 off), comes back to its start (the way-back term falls to
    0) and finishes with the end LED; from then it is held where it is. At --sim-time 30 the
    simulation is Finished: Time stays 30, nothing moves, the run says so."""
    sv = Server(root, "--lockstep", "--autostart", "--no-noise", "--agents", 2, "--sim-time", 30,
                "--agent-timeout-ms", 20000, "--param", root / "tests/data/server/sensors_param.xml")
    c = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    r = iwclient.Agent.robot(sv.addr, REAL)
    v = iwclient.Agent.viewer(sv.addr)
    start = (3.7, 12.5)
    plan = {2: (7.5, 12, ' VisitingLed="On"'), 3: (18.1, 5.9, ""), 4: (18.1, 5.9, ' VisitingLed="Off" ReturningLed="On"'),
            5: (3.2, 12.0, ""), 6: start + ("",), 7: start + (' EndLed="On"',), 9: (10.0, 3.0, "")}
    pose = start + ("",)
    scores, times = [], []
    for n in range(36):
        mc, mr = c.measures(), r.measures()
        scores.append(mc.find("Sensors/Score"))
        times.append(int(mc.get("Time")))
        c.send('<Actions LeftMotor="-0.15" RightMotor="-0.15"/>')
        x, y, leds = pose = plan.get(n, pose[:2] + ("",))
        r.send('<Actions X="%r" Y="%r" DIR="-90"%s/>' % (x, y, leds))
    statuses = []
    v.sock.setblocking(False)
    try:
        while True:
            data, _ = v.sock.recvfrom(65536)
            statuses.append(iwclient.ET.fromstring(data.rstrip(b"\0").decode()))
    except BlockingIOError:
        pass
    result = sv.finish(stop=True)
    # The Ciber-Rato robot: 300 at first, 302 after its one contact with the wall.
    assert scores[0].get("Score") == "300" and scores[0].get("VisitedMask") == "00"
    assert scores[-1].get("Score") == "302" and scores[-1].get("Collisions") == "1"
    assert scores[-1].get("Collision") == "True"  # still pushing against it
    # SimTime: the time stops at 30 and the Measures go on.
    assert max(times) == 30 and times[-1] == 30 and times.count(30) > 2
    assert result["finished"] is True and result["cycles"] == 30
    # The Real robot as the viewer sees it, cycle by cycle.
    seen = [(int(s.get("Time")), s.get("Score"), s.get("State"), s.get("VisitedMask"),
             float(s.find("Position").get("X"))) for s in statuses if s.tag == "Robot" and s.get("Id") == "2"]
    by_score = [(sc, st, vm) for _, sc, st, vm, _ in seen]
    assert ("300", "Running", "10") in by_score  # visited the first: 100 off, shown as 100 + 200
    assert ("200", "Running", "11") in by_score  # and the second
    # The return began: 100 off, the way back whole. The state changes after the cycle's status
    # went out (Ciber-Rato's UpdateState comes after UpdateViews): Returning from the next one.
    at = by_score.index(("100", "Running", "11"))
    assert by_score[at + 1][1] == "Returning"
    way_back = [int(sc) for sc, st, _ in by_score if st == "Returning"]
    assert 0 < min(w for w in way_back if w > 0) < 100  # nearer the start: less of the way back
    assert seen[-1][1:4] == ("0", "Finished", "11")  # home, the way back is 0
    assert seen[-1][4] == start[0]  # held: the poses sent after the end LED did not move it


@pytest.mark.parametrize("switched", [False, True])
def test_ciber_rato_robots_carry_the_sensors_the_parameters_switch_on(root, switched):
    """A Ciber-Rato robot's Measures follow the parameters' CompassSensor (default On),
    BeaconSensor, GPS and ScoreSensor (default Off); an Intellwheels robot carries them all."""
    extra = ["--param", root / "tests/data/server/sensors_param.xml"] if switched else []
    sv = Server(root, "--lockstep", "--autostart", "--no-noise", "--agents", 2,
                "--agent-timeout-ms", 20000, *extra)
    ciber = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    seed = iwclient.Agent.robot(sv.addr, open(root / "tests/data/robots/prototype.xml").read())
    for _ in range(3):
        m = ciber.measures()
        s = seed.measures()
        ciber.actions(0, 0)
        seed.actions(0, 0)
    sensors = m.find("Sensors")
    assert (sensors.get("Compass") is None) == switched
    assert (len(sensors.findall("BeaconSensor")) == 2) == switched  # the 2008 lab has two beacons
    gps, score = sensors.find("GPS"), sensors.find("Score")
    assert (gps is not None) == switched and (score is not None) == switched
    if switched:
        assert gps.get("Dir") is None and float(gps.get("X")) == 2.4  # grid position 1, to 0.1
        assert score.get("VisitedMask") == "00" and score.get("Collision") == "False"
    intellwheels = s.find("Sensors")
    assert intellwheels.get("Compass") is not None and intellwheels.find("GPS").get("Dir") is not None
    assert intellwheels.find("Encoders") is not None and intellwheels.find("Score") is None
    sv.finish(stop=True)
