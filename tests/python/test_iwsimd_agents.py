# SPDX-License-Identifier: MIT
"""The seed's agents in tools/ against iwsimd (Simple, Wheelchair, Door: the 7.4 door over the
network), and a scenario served by the server."""
import json
import os
import socket
import subprocess
import sys

from iwsimd_harness import Server, free_port, iwclient, lcm_types, spawn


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


CHAIR = ('<Robot Name="WheelChair1" Id="2" Type="Simulated" Height="0.66" Width="1.04" COM="0.81" '
         'MaxSpeed="0.5" AccelerationCurve="0.2"><IRSensor Id="0" X="0.72" Y="0" Angle="0" Cone="60" '
         'Model="srf08"/></Robot>')


def test_the_simple_agent_readme_example_moves_and_says_why_when_it_cannot(root, tmp_path):
    """bridge/server/README.md's example: a Ciber-Rato-style robot from the grid, on a server with
    --autostart, turns (its compass changes); on a server without it, the agent says that the
    simulation has not started instead of seeming to ignore its keys."""
    lab = "tests/data/ciberrato-labs/CiberRato2008/Ciber2008_FinalLab.xml"
    grid = "tests/data/ciberrato-labs/CiberRato2008/Ciber2008_FinalGrid.xml"
    for autostart in (True, False):
        sv = Server(root, *(["--autostart"] if autostart else []), lab=lab, grid=grid)
        log = tmp_path / ("traffic%d.log" % autostart)
        r = subprocess.run([sys.executable, str(root / "tools/simple_agent.py"), "--server",
                            "127.0.0.1:%d" % sv.port, "--name", "me", "--id", "1", "--log", str(log)],
                           input="f\nwait 20\nl\nwait 20\nquit\n", capture_output=True, text=True,
                           timeout=60)
        sv.finish(stop=True)
        assert r.returncode == 0, r.stderr
        compass = [int(ln.split('Compass="')[1].split('"')[0]) for ln in log.read_text().splitlines()
                   if "<Measures" in ln]
        assert len(compass) >= 40
        if autostart:
            assert len(set(compass)) > 5 and "has not started" not in r.stderr
        else:
            assert len(set(compass)) == 1 and "the simulation has not started" in r.stderr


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
        # By the simulation's time, not by Measures counted: before the door agent registers (later
        # on a busy machine) the chair gets Measures at Time 0, and a loop of 420 Measures then
        # stopped answering before the server's last cycle, which waited out the agent timeout
        # (the lockstep timeout this test saw under load). The newest Measures is answered once
        # (bridge/server/README.md, Time).
        t = 0
        while t < 419:
            t = int(chair.latest_measures().get("Time"))
            chair.actions(0.09, 0.09) if t < 180 else chair.actions(0, 0)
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
