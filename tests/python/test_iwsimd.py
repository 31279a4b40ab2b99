# SPDX-License-Identifier: MIT
"""iwsimd over real UDP on loopback, driven by tools/iwclient.py (a Ciber-Rato-style client written
from the protocol description)."""
import json
import math
import os
import signal
import socket
import subprocess
import sys

import pytest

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


_running = []  # servers not finished yet: a failing test's server is stopped after it


@pytest.fixture(autouse=True)
def no_server_outlives_its_test():
    yield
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
    def __init__(self, root, *extra):
        self.port = free_port()
        self.p = spawn([os.environ["IWSIMD"], "--lab", root / LAB, "--grid", root / GRID,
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
    assert s["spoofed"] == 29 and s["oversize"] == 29 and s["malformed"] == 58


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


def test_the_simple_agent_drives_with_its_keys_and_logs_all_traffic(root, tmp_path):
    sv = Server(root, "--autostart", "--no-noise", "--cycle-ms", 10)
    log = tmp_path / "traffic.log"
    script = "wait 3\n" + "f\nwait 2\n" * 10 + "l\nwait 2\n" + '<Actions LeftMotor="0" RightMotor="0"/>\nwait 2\nquit\n'
    r = subprocess.run([sys.executable, str(root / "tools/simple_agent.py"), "--server",
                        "127.0.0.1:%d" % sv.port, "--robot", str(root / "tests/data/robots/prototype.xml"),
                        "--log", str(log)], input=script, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    sv.finish(stop=True)
    lines = log.read_text().splitlines()
    sent = [ln.split(" > ", 1)[1] for ln in lines if " > " in ln]
    got = [ln.split(" < ", 1)[1] for ln in lines if " < " in ln]
    assert '<Robot Name="WheelChair1"' in sent[0]
    assert sent[1:] == ['<Actions LeftMotor="0.1" RightMotor="0.1"></Actions>'] * 10 + \
        ['<Actions LeftMotor="-0.1" RightMotor="0.1"></Actions>',
         '<Actions LeftMotor="0" RightMotor="0"/>']
    assert got[0].startswith('<Reply Status="Ok" Id="1">')
    ys = [float(g.split("<GPS ")[1].split(' Y="')[1].split('"')[0]) for g in got if "<GPS" in g]
    assert len(ys) >= 20 and ys[-1] < ys[0] - 0.03  # it went forward (it faces -y; 20 cycles at least: 0.067 m seen)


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


CHAIR = ('<Robot Name="WheelChair1" Id="2" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" '
         'MaxSpeed="0.5" AccelerationCurve="0.2"><IRSensor Id="0" X="0.72" Y="0" Angle="0" Cone="60" '
         'Model="srf08"/></Robot>')


def test_a_door_agent_opens_for_a_chair_agent_and_closes_after_it(root, tmp_path):
    """The seed's 7.4 over the network: tools/door_agent.py (a normal door, Fig 5.5) and a chair
    agent driving straight at the doorway, in lockstep, with the poses logged on LCM."""
    lcm_mod, types = lcm_types()
    log = tmp_path / "poses.lcmlog"
    port = free_port()
    sv = spawn([os.environ["IWSIMD"], "--lab", str(root / "maps/door_hall.xml"),
         "--grid", str(root / "tests/data/server/door_grid.xml"), "--port", str(port), "--lockstep",
         "--agents", "2", "--autostart", "--cycles", "420", "--cycle-ms", "100", "--seed", "1",
         "--agent-timeout-ms", "20000",
         "--lcm", "file://%s?mode=w" % log, "--json"])
    assert "listening" in sv.stderr.readline()
    door = spawn([sys.executable, str(root / "tools/door_agent.py"), "--server", "127.0.0.1:%d" % port,
         "--id", "1", "--x", "5.08", "--y", "4.0", "--dir", "0", "--detect", "1.6", "--hold", "8"])
    chair = iwclient.Agent.robot(("127.0.0.1", port), CHAIR)
    try:
        for n in range(420):
            chair.measures()
            chair.actions(0.09, 0.09) if n < 180 else chair.actions(0, 0)
    except socket.timeout:
        pass
    summary = json.loads(sv.communicate(timeout=30)[0])
    door_out, door_err = door.communicate(timeout=30)
    assert door.returncode == 0, door_err
    states = [line.split("door: ")[1] for line in door_out.splitlines()]
    assert states == ["opening", "open", "closing", "closed"], door_out
    assert summary["cycles"] == 420 and summary["lockstep_timeouts"] == 0
    poses = {1: [], 2: []}
    for e in lcm_mod.EventLog(str(log), "r"):
        p = types.pose_t.decode(e.data)
        poses[p.robot].append(p)
    door_poses, chair_poses = poses[1], poses[2]
    assert chair_poses[-1].y > 6.0 and chair_poses[-1].collisions == 0  # through the doorway
    assert door_poses[-1].collisions == 0
    opened = max(d.dir for d in door_poses)
    assert abs(opened - 3.14159 / 2) < 0.1  # a quarter turn open
    assert abs(door_poses[-1].dir) < 0.05   # and closed again after the chair had gone
    # The door was open while the chair crossed the doorway's line (y = 4).
    crossing = next(k for k, c in enumerate(chair_poses) if c.y > 4.0)
    assert door_poses[crossing].dir > 1.4


def test_the_wheelchair_agent_drives_several_chairs_with_a_live_readout(root, tmp_path):
    """tools/wheelchair_agent.py: two chairs from one program (the second placed by @X,Y,DIR), each
    driven by its own keys, each Measures answered, a readout line per chair every 5 cycles."""
    # A generous agent timeout: on a loaded machine a late answer must not let a step go by.
    sv = Server(root, "--lockstep", "--agents", 2, "--autostart", "--no-noise", "--agent-timeout-ms", 20000)
    chair = root / "tests/data/robots/prototype.xml"
    p = subprocess.run(
        [sys.executable, str(root / "tools/wheelchair_agent.py"), "--server", "127.0.0.1:%d" % sv.port,
         "--chair", str(chair), "--chair", "%s@1.0,10.0,0" % chair, "--readout-every", "5",
         "--log", str(tmp_path / "traffic.log")],
        input="1 f\n2 l\nwait 30\nall s\nwait 30\nquit\n", capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    summary = sv.finish(stop=True)
    traffic = (tmp_path / "traffic.log").read_text().splitlines()
    assert sum(line.startswith("> <Robot ") for line in traffic) == 2
    assert sum(line.startswith("< <Measures ") for line in traffic) >= 120  # 2 chairs x 60 cycles
    assert sum(line.startswith("> <Actions ") for line in traffic) >= 120
    rows = {1: [], 2: []}
    for line in p.stdout.splitlines():
        w = line.split()  # chair N id I t T pos X Y DIR ir ... enc L R collision C
        assert w[0] == "chair" and w[2] == "id" and w[4] == "t" and w[6] == "pos" and w[10] == "ir"
        assert w[-2] == "collision" and w[-5] == "enc"
        rows[int(w[1])].append({"id": int(w[3]), "t": int(w[5]), "x": float(w[7]), "y": float(w[8]),
                                "dir": float(w[9]), "enc": (int(w[-4]), int(w[-3])),
                                "ir": w[11:-5], "collision": w[-1]})
    one, two = rows[1], rows[2]
    assert len(one) == len(two) == 12
    assert one[0]["id"] == 1 and two[0]["id"] == 2  # the server's Ids, from its Reply
    assert len(one[0]["ir"]) == 8 and all(r["collision"] == "No" for r in one + two)
    # Chair 1 (grid position 1, facing -90 degrees) drove forward: down the lab, x unchanged, both
    # wheels' encoders counting up.
    assert one[0]["y"] - one[-1]["y"] > 0.3 and abs(one[-1]["x"] - one[0]["x"]) < 0.01
    assert one[-1]["enc"][0] > one[0]["enc"][0] and one[-1]["enc"][1] > one[0]["enc"][1]
    # Chair 2 (placed at 1.0, 10.0 facing 0) turned left on the spot.
    assert abs(two[-1]["x"] - 1.0) < 0.3 and abs(two[-1]["y"] - 10.0) < 0.3
    assert two[-1]["dir"] - two[0]["dir"] > 20
    # Stopped (30 cycles ago): the last two readouts are five cycles apart and nothing moved.
    assert one[-1]["t"] - one[-2]["t"] == 5
    assert (one[-1]["x"], one[-1]["y"]) == (one[-2]["x"], one[-2]["y"])
    assert summary["robots"] == 2 and summary["registrations"] == 2
    assert summary["lockstep_timeouts"] == 0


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


def test_a_scenario_served_by_the_server_runs_as_it_does_in_process(root):
    """iwsimd --scenario runs the scenario's firmware robots (the 7.4 door and its joystick chair)
    inside the server: in real time at twenty times the cycle rate, with no agents, its world
    ends with the hash of `iwsim run` on the same scenario."""
    scenario = root / "maps/scenarios/door.xml"
    inproc = json.loads(subprocess.run([os.environ["IWSIM"], "run", str(scenario), "--json"],
                                       capture_output=True, text=True, check=True).stdout)
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--scenario", scenario, "--autostart", "--speed", 20,
               "--cycles", inproc["cycles"], "--port", port, "--json"])
    out, err = p.communicate(timeout=60)
    assert p.returncode == 0, err
    served = json.loads(out)
    assert served["cycles"] == inproc["cycles"] == 173 and served["robots"] == 2
    assert served["hash"] == inproc["hash"]
    assert inproc["robots"][0]["final"]["dir"] > 80  # the door did open for the chair


def test_the_viewer_status_carries_ciber_ratos_progress_fields(root):
    """<Robot> status lines carry ArrivalTime, ReturningTime and VisitedMask (a digit per lab
    target) besides the seed's fields: a robot placed on the first target has visited it from its
    first cycle; one on the grid has visited none."""
    sv = Server(root, "--autostart", "--cycle-ms", 10, "--no-noise")
    on_target = iwclient.Agent.robot(sv.addr, '<Robot Name="t" Id="2" Width="0.6" Height="0.6" '
                                              'X="7.5" Y="12" DIR="0"/>')
    iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    v = iwclient.Agent.viewer(sv.addr)
    seen = {}
    while len(seen) < 2 or int(seen["2"].get("Time")) < 3:
        r = v.receive_root("Robot")
        seen[r.get("Id")] = r
    assert on_target.id == 2
    assert seen["2"].get("VisitedMask") == "10" and int(seen["2"].get("ArrivalTime")) >= 1
    assert seen["1"].get("VisitedMask") == "00" and seen["1"].get("ArrivalTime") == "0"
    assert seen["1"].get("ReturningTime") == "0" and seen["1"].get("Score") == "0"
    sv.finish(stop=True)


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
