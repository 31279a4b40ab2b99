# SPDX-License-Identifier: MIT
"""iwsimd over real UDP on loopback, driven by tools/iwclient.py (a Ciber-Rato-style client written
from the protocol description): registration, refusals, robustness, viewers, lockstep, LCM."""
import json
import os
import signal
import socket
import subprocess
import sys

import pytest

from iwsimd_harness import CIBER, GRID, LAB, Server, free_port, gps, iwclient, spawn


def test_a_taken_port_is_refused_with_a_clear_message(root):
    holder = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    holder.bind(("127.0.0.1", 0))
    port = holder.getsockname()[1]
    r = subprocess.run([os.environ["IWSIMD"], "--lab", str(root / LAB), "--grid", str(root / GRID),
                        "--port", str(port)], capture_output=True, text=True, timeout=10)
    holder.close()
    assert r.returncode == 1
    assert "cannot listen on 127.0.0.1:%d" % port in r.stderr


def test_a_ciber_rato_client_registers_gets_measures_every_cycle_drives_and_collides(root):
    sv = Server(root, "--lockstep", "--autostart", "--cycles", 400, "--no-noise")
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    assert a.peer[1] != sv.port  # the reply came from the agent's own socket
    assert a.parameters.get("CycleTime") == "50"
    times, collided = [], False
    for _ in range(400):
        m = a.measures()
        times.append(int(m.get("Time")))
        assert sorted(iwclient.ir_values(m)) == [0, 1, 2, 3]
        assert m.find("Sensors/GPS") is None  # the Ciber-Rato form: its own fields only
        collided = collided or m.find("Sensors").get("Collision") == "Yes"
        a.actions(0.15, 0.15)
    assert times == list(range(1, 401))
    assert collided  # straight ahead from the grid's first position ends against a wall
    s = sv.finish()
    assert s["cycles"] == 400 and s["registrations"] == 1 and s["actions"] == 399
    assert s["lockstep_timeouts"] == 0


def test_refusals_say_why(root):
    sv = Server(root)
    iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    with pytest.raises(iwclient.Refused, match="Id 1 is taken"):
        iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    with pytest.raises(iwclient.Refused, match="Id 9 is outside the grid"):
        iwclient.Agent.robot(sv.addr, CIBER.format(id=9))
    with pytest.raises(iwclient.Refused, match="Width"):
        iwclient.Agent.robot(sv.addr, '<Robot Name="w" Id="2" Width="-1"/>')
    s = sv.finish(stop=True)
    assert s["registrations"] == 1 and s["refused"] == 3


def test_too_many_agents_are_refused_and_a_run_without_a_grid_needs_poses(root):
    """--max-agents bounds robots and viewers together; without --grid a robot must bring its
    pose (Ciber-Rato refuses every robot without a grid)."""
    sv = Server(root, "--max-agents", 2)
    iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    iwclient.Agent.viewer(sv.addr)
    with pytest.raises(iwclient.Refused, match=r"too many agents \(2\)"):
        iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    with pytest.raises(iwclient.Refused, match="too many agents"):
        iwclient.Agent.viewer(sv.addr)
    s = sv.finish(stop=True)
    assert s["registrations"] == 2 and s["refused"] == 2
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--lab", str(root / LAB), "--port", str(port), "--json"])
    assert "listening" in p.stderr.readline()
    with pytest.raises(iwclient.Refused, match=r"outside the grid \(0 positions\)"):
        iwclient.Agent.robot(("127.0.0.1", port), CIBER.format(id=1))
    placed = iwclient.Agent.robot(("127.0.0.1", port),
                                  '<Robot Name="p" Id="1" Width="1" Height="1" X="10" Y="2" DIR="0"/>')
    assert placed.id == 1
    v = iwclient.Agent.viewer(("127.0.0.1", port))
    v.send("<GridReq/>")
    assert v.receive_root("Grid").findall("Position") == []
    p.send_signal(signal.SIGTERM)
    assert json.loads(p.communicate(timeout=20)[0])["robots"] == 1


def test_spoofed_malformed_and_oversize_datagrams_are_dropped_and_counted(root):
    sv = Server(root, "--lockstep", "--autostart", "--cycles", 30, "--no-noise")
    chair = open(root / "tests/data/robots/prototype.xml").read()
    a = iwclient.Agent.robot(sv.addr, chair)
    spoof = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    start = gps(a.measures())
    for _ in range(29):
        spoof.sendto(b'<Actions LeftMotor="0.15" RightMotor="0.15"/>', a.peer)
        a.send(b"<Actions LeftMotor=")   # malformed
        a.send(b"<Actions>" + b" " * 2000 + b"</Actions>")  # oversize
        a.send(b"<Hello/>")              # an unknown root is malformed Actions too
        a.actions(0, 0)
        last = gps(a.measures())
    assert last == start  # nobody but the agent drives its robot
    s = sv.finish()
    # The agent's socket is connected to it: the kernel drops the spoofer's datagrams unread.
    assert s["spoofed"] == 0 and s["oversize"] == 29 and s["malformed"] == 58


def test_say_is_heard_by_a_robot_in_range(root):
    sv = Server(root, "--lockstep", "--autostart", "--cycles", 20, "--no-noise")
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    b = iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    heard = []
    for n in range(19):
        a.measures()
        a.actions(0, 0, say="hello %d" % n if n == 5 else None)
        mb = b.measures()
        heard += [(e.get("From"), e.text) for e in mb.iter("Message")]
        b.actions(0, 0)
    assert heard == [("1", "hello 5")]
    sv.finish()


def test_a_viewer_session(root):
    sv = Server(root, "--no-noise", "--cycle-ms", 10)
    v = iwclient.Agent.viewer(sv.addr)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    v.send("<LabReq/>")
    lab = v.receive_root("Lab")
    assert lab.get("Name") == "lab de teste" and len(lab.findall("Wall")) > 0
    v.send("<GridReq/>")
    assert len(v.receive_root("Grid").findall("Position")) == 3
    status = v.receive_root("Robot")
    assert status.get("Id") == "1" and status.get("State") == "Stopped"
    assert a.measures().find("Buttons").get("Stop") == "On"
    v.send("<Start/>")
    while v.receive_root("Robot").get("State") != "Running":
        pass
    a.drain()  # Measures from before the start
    t0 = int(a.measures().get("Time"))
    assert int(a.measures().get("Time")) > t0  # the clock runs
    v.send("<Stop/>")
    while v.receive_root("Robot").get("State") != "Stopped":
        pass
    a.drain()  # Measures from before the stop
    t1 = int(a.measures().get("Time"))
    assert int(a.measures().get("Time")) == t1  # and stops
    v.send('<Robot Id="1" Removed="Yes"/>')
    v.sock.settimeout(0.5)  # 50 cycles: once robot 1 is gone, no status comes any more
    with pytest.raises(socket.timeout):
        while True:
            v.receive_root("Robot")
    s = sv.finish(stop=True)
    assert s["robots"] == 0


def drive_lockstep(root, seed, delay=0.0, *extra):
    """One agent wandering with noise on; the final state hash."""
    import time
    sv = Server(root, "--lockstep", "--autostart", "--cycles", 200, "--seed", seed, *extra)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    for n in range(199):
        ir = iwclient.ir_values(a.measures())
        if delay:
            time.sleep(delay)
        a.actions(0.1, 0.1) if ir[0] < 1.0 else a.actions(-0.05, 0.05)
    a.measures()
    return sv.finish()["hash"]


def test_lockstep_runs_do_not_depend_on_wall_time(root):
    first = drive_lockstep(root, 7)
    assert drive_lockstep(root, 7, delay=0.003) == first
    assert drive_lockstep(root, 8) != first  # the seed matters: the hash sees the noise


def test_a_paced_lockstep_run_is_the_fast_one_and_status_lines_are_logged(root, tmp_path):
    """--speed 1 paces a lockstep run to real time (10 ms cycles: 2 s for 200) without changing
    it; --status-every and --log write the counters every N cycles and at the end."""
    import time
    fast = drive_lockstep(root, 7, 0.0, "--cycle-ms", 10)
    log = tmp_path / "server.log"
    t0 = time.monotonic()
    paced = drive_lockstep(root, 7, 0.0, "--cycle-ms", 10, "--speed", 1, "--status-every", 50,
                           "--log", log)
    assert time.monotonic() - t0 >= 1.9  # it was paced (a lower bound: load only slows it)
    assert paced == fast
    lines = log.read_text().splitlines()
    status = [json.loads(line.split(" ", 1)[1]) for line in lines if line.startswith("status ")]
    assert [s["cycles"] for s in status] == [50, 100, 150]
    assert all(s["robots"] == 1 and s["actions"] >= s["cycles"] - 1 for s in status)
    assert lines[-1].startswith("end ") and json.loads(lines[-1][4:])["hash"] == paced


def test_every_body_is_published_on_lcm_every_cycle(root, tmp_path):
    sys.path.insert(0, os.environ["IWSIM_LCM_PYTHON"])
    import lcm
    import iwsim as types
    log = tmp_path / "poses.lcmlog"
    sv = Server(root, "--lockstep", "--agents", 2, "--autostart", "--cycles", 20, "--no-noise",
                "--lcm", "file://%s?mode=w" % log)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    b = iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    for _ in range(19):
        for agent, turn in ((a, 0.1), (b, -0.1)):  # turning on the spot, opposite ways
            agent.measures()
            agent.actions(turn, -turn)
    sv.finish()
    poses = {1: [], 2: []}
    for ev in lcm.EventLog(str(log), "r"):
        p = types.pose_t.decode(ev.data)
        assert ev.channel == "IWSIM/%d/POSE" % p.robot
        poses[p.robot].append(p)
    for rid in (1, 2):
        times = [p.utime for p in poses[rid]]
        assert times[-1] == 20 * 50000  # simulation time, us
        # one pose per cycle once both agents are in (before, cycles go by without a step)
        assert [t for t in times if t > 0] == [50000 * k for k in range(1, 21)]
    assert poses[1][-1].omega != 0 and poses[1][-1].omega == -poses[2][-1].omega


def test_a_flood_from_one_agent_is_cut_to_its_budget_and_the_others_miss_no_cycle(root):
    sv = Server(root, "--lockstep", "--agents", 2, "--autostart", "--cycles", 30, "--no-noise")
    flooder = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    good = iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    flood = b'<Actions LeftMotor="0.15" RightMotor="0.15"/>'
    times = []
    for _ in range(29):
        flooder.measures()
        for _ in range(300):
            flooder.send(flood)
        times.append(int(good.measures().get("Time")))
        good.actions(0, 0)
    s = sv.finish()
    assert times == list(range(1, 30))  # every cycle, in order
    assert s["flooded"] > 0
    # 16 a cycle at most from the flooder (the kernel may drop some of the rest), 1 from the other
    assert s["actions"] <= 16 * 30 + 29


def test_the_seeds_registrations_are_accepted_with_their_values(root):
    sv = Server(root, "--no-noise", "--cycle-ms", 10)
    v = iwclient.Agent.viewer(sv.addr)
    # Fig 5.12, the prototype chair; Fig 4.13 with its typos (Heigth, COMass) and Table 4.3's
    # AccerelationCurve; Fig 4.15 below
    iwclient.Agent.robot(sv.addr, open(root / "tests/data/robots/prototype.xml").read())
    iwclient.Agent.robot(sv.addr, '<Robot Name="Teste" Id="2" Type="Simulated" Heigth="0.8" '
                                  'Width="1.2" COMass="0.7" MaxSpeed="0.4" AccerelationCurve="0.5">'
                                  '<IRSensor Id="0" X="0.3" Y="0" Angle="0" Cone="40"/></Robot>')
    # Fig 4.15 as the thesis prints it: Heigth, and typographic quotes around some values.
    fig_4_15 = ('<Robot\nName="Teste" Id="3" Width="2.0" Heigth="1.0" DIR="0.0" COM="0.5" X="11.0" Y="11.0">\n'
                '<IRSensor Id="0" X="1.0" Y="0.0" Angle="0.0" Cone=\u201d60\u201d/>\n'
                '<IRSensor Id="1" X="0.0" Y="0.5" Angle="90" Cone=\u201d50\u201d/>\n'
                '<IRSensor Id="2" X="0.0" Y="-0.5" Angle="-90" Cone=\u201d30\u201d/>\n'
                '<IRSensor Id="3" X="-1.0" Y="0.0" Angle="180\u201d Cone=\u201d60"/>\n</Robot>')
    three = iwclient.Agent.robot(sv.addr, fig_4_15)
    assert three.id == 3
    ir = iwclient.ir_values(three.measures())
    assert sorted(ir) == [0, 1, 2, 3]
    seen = {}
    while len(seen) < 3:
        r = v.receive_root("Robot")
        seen[r.get("Id")] = r
    one, two = seen["1"], seen["2"]
    three = seen["3"]
    assert (three.get("Width"), three.get("Height"), three.get("CenterOfMovement")) == ("2", "1", "0.5")
    pos = three.find("Position")
    assert (pos.get("X"), pos.get("Y"), pos.get("Dir")) == ("11", "11", "0")
    assert (one.get("Name"), one.get("Height"), one.get("Width"), one.get("CenterOfMovement")) == \
        ("WheelChair1", "0.66", "1.04", "0.81")
    assert (two.get("Name"), two.get("Height"), two.get("Width"), two.get("CenterOfMovement"),
            two.get("Type")) == ("Teste", "0.8", "1.2", "0.7", "Simulated")
    sv.finish(stop=True)


def test_a_real_agents_reported_pose_is_what_the_others_sense(root):
    sv = Server(root, "--lockstep", "--agents", 2, "--autostart", "--cycles", 10, "--no-noise")
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))  # at (2.4, 12.8), facing -y
    real = iwclient.Agent.robot(sv.addr, '<Robot Name="chair" Id="2" Type="Real" X="20" Y="2"/>')
    front = []
    for n in range(9):
        front.append(iwclient.ir_values(a.measures())[0])
        a.actions(0, 0)
        real.measures()
        # the real chair reports itself 1.5 m in front of robot 1 from cycle 4 on
        real.actions(x=2.4, y=11.3, dir=0.0) if n >= 3 else real.actions(x=20.0, y=2.0, dir=0.0)
    sv.finish()
    assert len(set(front[:4])) == 1 and front[0] < 1.0  # nothing near yet
    # then the reported body: its near face at 11.8, robot 1's front sensor on its rim at 12.3
    assert front[4:] == [2.0] * 5


def test_twenty_agents_at_once_each_get_every_cycle(root):
    sv = Server(root, "--lockstep", "--agents", 20, "--autostart", "--cycles", 50, "--no-noise")
    agents = [iwclient.Agent.robot(
        sv.addr, '<Robot Name="r%d" Id="%d" X="%g" Y="%g" DIR="90"/>'
        % (i + 1, i + 1, 3.0 + 2.5 * (i % 10), 3.0 + 4.0 * (i // 10))) for i in range(20)]
    times = {i: [] for i in range(20)}
    for _ in range(50):
        for i, a in enumerate(agents):
            times[i].append(int(a.measures().get("Time")))
            a.actions(0.05, 0.05)
    s = sv.finish()
    assert all(t == list(range(1, 51)) for t in times.values())
    assert s["robots"] == 20 and s["registrations"] == 20 and s["lockstep_timeouts"] == 0


@pytest.mark.parametrize("keep", [False, True])
def test_a_vanished_agent_is_dropped_and_its_robot_removed_or_kept(root, keep):
    sv = Server(root, "--lockstep", "--agents", 2, "--autostart", "--cycles", 40, "--no-noise",
                "--vanish-ms", 300, "--agent-timeout-ms", 5000, *(["--keep-vanished"] if keep else []))
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    b = iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    times = []
    for n in range(40):
        times.append(int(a.measures().get("Time")))
        a.actions(0, 0)
        if n < 10:  # b answers ten cycles, then goes silent
            b.measures()
            b.actions(0.1, 0.1)
    s = sv.finish()
    assert times == list(range(1, 41))  # the silent agent held the lockstep only until it vanished
    assert s["vanished"] == 1 and s["lockstep_timeouts"] == 0
    assert s["robots"] == (2 if keep else 1)


def test_a_silent_agent_vanishes_in_real_time_too(root):
    sv = Server(root, "--autostart", "--no-noise", "--cycle-ms", 10, "--vanish-ms", 200)
    v = iwclient.Agent.viewer(sv.addr)
    iwclient.Agent.robot(sv.addr, CIBER.format(id=1))  # registers, then never says a word
    v.sock.settimeout(2.0)  # statuses stop once robot 1 is removed
    with pytest.raises(socket.timeout):
        while True:
            v.receive_root("Robot")
    s = sv.finish(stop=True)
    assert s["vanished"] == 1 and s["robots"] == 0


def test_a_viewer_adds_a_body_that_sensors_see_and_removes_it(root):
    """The seed's future work: a viewer inserts a box in front of a robot at run time; the robot's
    front sensor sees it; the viewer removes it; a body without a pose is refused with the reason."""
    sv = Server(root, "--lockstep", "--autostart", "--no-noise", "--agent-timeout-ms", 20000)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))  # grid position 1: (2.4, 12.8) facing -90
    v = iwclient.Agent.viewer(sv.addr)

    def front(cycles=3):
        for _ in range(cycles):
            m = a.measures()
            a.actions(0, 0)
        return iwclient.ir_values(m)[0]

    clear = front()
    v.send('<AddBody><Robot Name="box" Width="0.6" Height="0.6" X="2.4" Y="11.0" DIR="0"/></AddBody>')
    added = v.receive_root("BodyAdded")
    body = int(added.get("Id"))
    assert body == 2  # the first free Id
    seen = front()
    # Ciber-Rato's 1/d: the box's near face is 1.8 - 0.3 m from the centre, the sensor on the rim.
    assert seen == 1.0 and clear < 0.5
    status = v.receive_root("Robot")
    while status.get("Id") != str(body):
        status = v.receive_root("Robot")
    assert status.get("Name") == "box"
    v.send('<Robot Id="%d" Removed="Yes"/>' % body)
    assert front() == clear
    v.send('<AddBody><Robot Name="table" Width="1" Height="1"/></AddBody>')
    assert "needs its pose" in v.receive_root("BodyRefused").get("Reason")
    s = sv.finish(stop=True)
    assert s["bodies_added"] == 1 and s["robots"] == 1 and s["refused"] == 1


def test_the_benchmark_runs_iwsimd_and_its_floor_side_by_side(root):
    """tools/iwsimd_bench.py, briefly (its figures are not judged here: a benchmark, not a test)."""
    floor = os.path.join(os.path.dirname(os.environ["IWSIMD"]), "iwsimd-floor")
    p = subprocess.run([sys.executable, str(root / "tools/iwsimd_bench.py"), "--iwsimd", os.environ["IWSIMD"],
                        "--floor", floor, "--agents", "1,3", "--cycles-ms", "10", "--seconds", "0.3",
                        "--json"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    rows = [json.loads(line) for line in p.stdout.splitlines()]
    runs, fit = rows[:2], rows[2]
    assert [r["agents"] for r in runs] == [1, 3]
    for r in runs:
        # Both servers ran and were answered; the floor's datagrams had the Measures' size.
        assert r["cpu_us_per_robot_cycle"] > 0 and r["floor_us_per_robot_cycle"] > 0
        assert r["answers"] >= r["agents"] * 20 and 200 < r["measures_bytes"] < 1000
    assert set(fit) >= {"iwsimd_fixed_us_per_cycle", "iwsimd_us_per_robot_per_cycle",
                        "floor_fixed_us_per_cycle", "floor_us_per_robot_per_cycle"}
