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
