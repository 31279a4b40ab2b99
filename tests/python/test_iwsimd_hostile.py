# SPDX-License-Identifier: MIT
"""iwsimd against hostile agents and files (issue 11): every bad value is refused with its reason,
and the server stays responsive to every other agent and to signals."""
import socket

import pytest

from iwsimd_harness import CIBER, Server, iwclient

HUGE_BODIES = [
    ('<Robot Name="w" Id="2" Width="1e308"/>', "Width"),
    ('<Robot Name="h" Id="2" Height="1e308"/>', "Height"),
    ('<Robot Name="w" Id="2" Width="1e200"/>', "Width"),
    ('<Robot Name="s" Id="2"><IRSensor Id="0" X="1e308" Y="0" Angle="0"/></Robot>', "X"),
    ('<Robot Name="r" Id="2"><IRSensor Id="0" X="0" Y="0" Angle="0" MaxRange="1e300"/></Robot>',
     "MaxRange"),
]


@pytest.mark.parametrize("xml,why", HUGE_BODIES)
def test_a_huge_body_or_sensor_is_refused_and_the_server_goes_on(root, xml, why):
    sv = Server(root, "--autostart")
    with pytest.raises(iwclient.Refused, match=why):
        iwclient.Agent.robot(sv.addr, xml)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))  # the server still answers
    for _ in range(3):
        a.measures()
        a.actions(0.1, 0.1)
    s = sv.finish(stop=True)  # and SIGTERM still ends it
    assert s["registrations"] == 1 and s["refused"] == 1


def test_trace_refuses_a_huge_robot_file_with_its_position(iwsim, root, tmp_path):
    robot = tmp_path / "huge.xml"
    robot.write_text('<Robot Name="h" Id="1"\n       Width="1e308"/>\n')
    p = iwsim("trace", "--map", root / "maps/IW_LIACC.xml", "--robot", robot, "--pose", "10,6,0",
              "--actions", "-", stdin="0.1 0.1 5\n", check=2)
    assert p.stderr.startswith(f"{robot}:2:8: ") and "Width=1e308" in p.stderr


def test_a_removed_robots_agent_is_unbound_and_never_drives_its_successor(root):
    sv = Server(root, "--autostart", "--no-noise", "--cycle-ms", 20)
    old = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    old.measures()
    v = iwclient.Agent.viewer(sv.addr)
    v.send('<Robot Id="1" Removed="Yes"/>')
    import time
    time.sleep(0.2)
    new = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))  # Id 1 is free again
    start = new.latest_measures().find("Sensors/GPS")
    old.drain()
    old.sock.settimeout(0.5)
    with pytest.raises(socket.timeout):  # before the fix it got the new robot's Measures
        old.measures()
    for _ in range(10):  # and its Actions (to its old socket) drove the new robot
        try:
            old.actions(0.15, 0.15)
        except OSError:
            pass  # the socket is gone: the kernel may say so
        time.sleep(0.02)
    m = new.latest_measures()
    assert m.find("Sensors").get("Collision") != "Yes"
    s = sv.finish(stop=True)
    assert s["registrations"] == 3 and s["robots"] == 1 and s["agents"] == 2


def test_a_spoofing_flood_on_an_agents_port_cannot_crowd_out_its_actions(root):
    import time
    # Real time: between cycles the server sleeps, and the flood fills what the socket holds just
    # before each of the agent's Actions.
    sv = Server(root, "--autostart", "--no-noise", "--cycle-ms", 50)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    spoof = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    junk = b'<Actions LeftMotor="0" RightMotor="0"/>'  # the agent's own size: no room left for it
    sent = answered = 0
    for _ in range(40):  # two seconds of cycles
        a.latest_measures()
        for _ in range(3000):  # more than any socket buffer here holds
            spoof.sendto(junk, a.peer)
            sent += 1
        a.actions(0, 0)
        answered += 1
        time.sleep(0.005)
    spoof.close()
    time.sleep(0.1)
    s = sv.finish(stop=True)
    # Every Action counted, none of the flood's (the kernel drops datagrams from other sources);
    # before the fix most Actions found the socket full.
    assert s["actions"] == answered and s["spoofed"] == 0


@pytest.mark.parametrize("attr", ['ObstacleLatency="100000000"', 'CycleTime="2147483647"',
                                  'CycleTime="0"', 'SimTime="-1"', 'CompassNoise="1e300"'])
def test_out_of_range_parameters_are_refused_at_their_position(root, tmp_path, iwsim, attr):
    import os
    import subprocess
    from iwsimd_harness import GRID, LAB, free_port
    params = tmp_path / "params.xml"
    params.write_text(f'<Parameters KeyTime="100"\n  {attr}/>\n')
    name = attr.split("=")[0]
    check = iwsim("map", "check", params)
    assert check.returncode == 1 and f"{params}:2:3: " in check.stdout + check.stderr
    r = subprocess.run([os.environ["IWSIMD"], "--lab", root / LAB, "--grid", root / GRID,
                        "--param", params, "--port", str(free_port())], capture_output=True, text=True,
                       timeout=10)
    assert r.returncode == 2
    assert r.stderr.startswith(f"{params}:2:3: ") and f"{name}=" in r.stderr and "outside" in r.stderr


def test_a_labreq_for_a_lab_over_one_datagram_is_refused_with_the_reason(root, tmp_path):
    import os
    import subprocess
    from iwsimd_harness import GRID, free_port, spawn
    walls = "".join(
        f'<Wall Height="1"><Corner X="{x + 0.123:.3f}" Y="{y + 0.123:.3f}"/>'
        f'<Corner X="{x + 0.623:.3f}" Y="{y + 0.123:.3f}"/><Corner X="{x + 0.623:.3f}" Y="{y + 0.623:.3f}"/>'
        f'</Wall>\n' for x in range(2, 100, 2) for y in range(2, 40, 2))  # 931 walls
    lab = tmp_path / "big.xml"
    lab.write_text(f'<Lab Name="big" Width="100" Height="50">\n{walls}</Lab>\n')
    port = free_port()
    p = spawn([os.environ["IWSIMD"], "--lab", lab, "--grid", root / GRID, "--port", port, "--json"])
    assert "listening" in p.stderr.readline()
    v = iwclient.Agent.viewer(("127.0.0.1", port))
    v.send("<LabReq/>")
    refused = v.receive_root("LabRefused")
    assert "over one datagram's 65507" in refused.get("Reason")
    p.send_signal(15)
    out, err = p.communicate(timeout=20)
    assert "LabReq not answered" in err
    import json
    assert json.loads(out)["unsendable"] == 1


def test_nan_or_far_actions_are_malformed_and_move_nothing(root):
    sv = Server(root, "--lockstep", "--autostart", "--cycles", 8, "--no-noise")
    real = iwclient.Agent.robot(sv.addr, '<Robot Name="chair" Id="2" Type="Real" X="20" Y="2"/>')
    for actions in ('<Actions X="1e308" Y="2" DIR="0"/>', '<Actions X="nan" Y="2" DIR="0"/>',
                    '<Actions LeftMotor="nan" RightMotor="0.1"/>', '<Actions LeftMotor="inf" RightMotor="0"/>'):
        m = real.measures()
        real.send(actions)
        real.actions(0, 0)
    real.measures()
    real.actions(0, 0)
    s = sv.finish()
    assert s["malformed"] == 4 and s["actions"] == 5


def test_the_soak_tool_runs_briefly_and_the_server_stays_whole(root):
    """tools/soak.py for a few seconds (its figures are not judged here: a soak, not a test): the
    server survives the hostile agent, every registration and viewer is answered, viewers that
    leave are forgotten and abandoned robots dropped."""
    import json
    import os
    import subprocess
    import sys
    r = subprocess.run([sys.executable, str(root / "tools/soak.py"), "--iwsimd", os.environ["IWSIMD"],
                        "--seconds", "8", "--agents", "10", "--sample-s", "2", "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-3000:]
    report = json.loads(r.stdout)
    assert report["server_alive"] and report["client"]["answers"] > 200
    assert report["client"]["hostile_datagrams"] > 100 and report["server"]["malformed"] > 10
    assert report["client"]["viewers_joined"] >= 2 and report["server"]["bodies_added"] >= 1
    assert report["server"]["viewers_gone"] >= 1 or report["client"]["viewers_left"] == 0
    assert len(report["samples"]) >= 3 and all(s["rss_kb"] > 0 for s in report["samples"])


def test_hostile_names_and_messages_never_break_what_others_receive(root):
    sv = Server(root, "--lockstep", "--autostart", "--cycles", 12, "--no-noise")
    v = iwclient.Agent.viewer(sv.addr)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1).replace('Name="c1"', 'Name="a&quot;b&lt;c&amp;&#9;d&#10;"'))
    b = iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    heard = []
    for n in range(11):
        a.measures()  # each parses: ET.fromstring inside iwclient
        if n == 3:  # the text x]]><Evil/>y, escaped as XML allows
            a.send('<Actions LeftMotor="0" RightMotor="0"><Say>x]]&gt;&lt;Evil/&gt;y</Say></Actions>')
        else:
            a.actions(0, 0)
        mb = b.measures()
        heard += [e.text for e in mb.iter("Message")]
        b.actions(0, 0)
    names = set()
    for _ in range(6):  # the viewer's status of every robot is well-formed XML
        names.add(v.receive_root("Robot").get("Name"))
    s = sv.finish()
    assert heard == ["x]]><Evil/>y"]  # the same text, not markup
    assert 'a"b<c&\td\n' in names  # a tab and a line end too (attribute normalisation keeps them)


def test_lockstep_starting_waits_for_an_answer_to_a_measures_sent_before_the_start(root):
    """The cause of the door test's lockstep timeout on a busy machine: the first agent's answer to
    a Measures sent before the last agent came was given a cycle's period, not the agent timeout."""
    import time
    sv = Server(root, "--lockstep", "--agents", 2, "--autostart", "--cycles", 10, "--no-noise",
                "--cycle-ms", 50, "--agent-timeout-ms", 20000)
    a = iwclient.Agent.robot(sv.addr, CIBER.format(id=1))
    assert a.measures().get("Time") == "0"  # not started: Measures at the cycle's period
    b = iwclient.Agent.robot(sv.addr, CIBER.format(id=2))
    time.sleep(0.5)  # a busy machine: the first agent answers late
    a.drain()
    a.actions(0, 0)
    b.actions(0, 0)
    for _ in range(9):
        a.latest_measures()
        a.actions(0, 0)
        b.latest_measures()
        b.actions(0, 0)
    s = sv.finish()
    assert s["cycles"] == 10 and s["lockstep_timeouts"] == 0
