# SPDX-License-Identifier: MIT
"""Files from outside, as a careless or hostile user writes them (issue 11): scenario limits,
duplicate attributes in every file kind, FIFOs, and files the tools must never destroy."""
import os
import subprocess

import pytest

LIACC = "maps/IW_LIACC.xml"


def scenario(root, tmp_path, head='', body='', robot_extra=''):
    p = tmp_path / "s.xml"
    p.write_text(f'<Scenario Map="{root / LIACC}" {head}>\n'
                 f'  <Robot Id="1" X="10" Y="6.1" {robot_extra}/>\n{body}</Scenario>\n')
    return p


@pytest.mark.parametrize("head,why", [
    ('TimeLimit="1e308"', "TimeLimit=1e+308 is outside"),
    ('TimeLimit="1e12"', "TimeLimit=1e+12 is outside"),
    ('CycleTime="1e300"', "CycleTime=1e+300 ms is outside"),
    ('CycleTime="1e-300"', "ms is outside [0.1, 60000]"),
    ('TimeLimit="900000" CycleTime="0.1"', "cycles, over"),
])
def test_scenario_time_limits_are_refused_at_their_attribute(iwsim, root, tmp_path, head, why):
    p = scenario(root, tmp_path, head=head)
    r = iwsim("run", p, check=2)
    assert r.stderr.startswith(f"{p}:1:") and why in r.stderr


def test_joystick_outside_its_range_a_long_param_name_and_an_unknown_firmware(iwsim, root, tmp_path):
    p = scenario(root, tmp_path, body='  <Joystick Robot="1" Time="1" X="5"/>\n')
    r = iwsim("run", p, check=2)
    assert r.stderr.startswith(f"{p}:3:") and "X=5 is outside [-1, 1]" in r.stderr
    p = tmp_path / "p.xml"
    p.write_text(f'<Scenario Map="{root / LIACC}">\n  <Robot Id="1" X="10" Y="6.1">\n'
                 f'    <Param Name="{"n" * 100000}" Value="1"/>\n  </Robot>\n</Scenario>\n')
    r = iwsim("run", p, check=2)
    assert r.stderr.startswith(f"{p}:3:") and "longer than 64" in r.stderr
    p = scenario(root, tmp_path, robot_extra='Firmware="nosuch"')
    r = iwsim("run", p, check=2)
    assert r.stderr.startswith(f"{p}:2:") and 'no firmware named "nosuch"' in r.stderr


@pytest.mark.parametrize("kind,text", [
    ("lab", '<Lab Name="l" Width="28" Width="50" Height="14"/>'),
    ("grid", '<Grid><Position X="1" Y="1" X="2" Dir="0"/></Grid>'),
    ("params", '<Parameters CycleTime="50" CycleTime="10"/>'),
])
def test_a_duplicate_attribute_is_refused_in_every_file_kind(iwsim, tmp_path, kind, text):
    p = tmp_path / f"{kind}.xml"
    p.write_text(text)
    r = iwsim("map", "check", p)
    assert r.returncode == 1 and "more than once" in r.stdout + r.stderr
    assert f"{p}:1:" in r.stdout + r.stderr


def test_a_duplicate_attribute_in_a_robot_or_scenario_is_refused(iwsim, root, tmp_path):
    robot = tmp_path / "r.xml"
    robot.write_text('<Robot Id="1" Width="1" Width="2"/>')
    r = iwsim("trace", "--map", root / LIACC, "--robot", robot, "--pose", "10,6,0", "--actions", "-",
              stdin="", check=2)
    assert "has the attribute Width more than once" in r.stderr
    p = scenario(root, tmp_path, head='Seed="1" Seed="2"')
    r = iwsim("run", p, check=2)
    assert r.stderr.startswith(f"{p}:1:") and "Seed more than once" in r.stderr


def test_a_map_that_is_a_fifo_is_refused_not_waited_for(iwsim, root, tmp_path):
    fifo = tmp_path / "lab.xml"
    os.mkfifo(fifo)
    r = iwsim("map", "check", fifo)
    assert r.returncode == 1 and "is not a regular file" in r.stdout + r.stderr
    p = tmp_path / "s.xml"
    p.write_text(f'<Scenario Map="{fifo}"><Robot Id="1" X="1" Y="1"/></Scenario>')
    r = iwsim("run", p, check=2)
    assert "is not a regular file" in r.stderr


def test_the_bridge_never_destroys_a_file_it_did_not_make(root, tmp_path):
    bridge = os.environ["IWBRIDGE"]
    world = root / "maps/scenarios/liacc_slalom.xml"
    precious = tmp_path / "precious.txt"
    precious.write_text("keep me")
    r = subprocess.run([bridge, "--mode", "virtual", "--world", world, "--pty", precious,
                        "--lockstep"], capture_output=True, text=True, timeout=30)
    assert r.returncode != 0 and "not a link to a pty: refusing to replace it" in r.stderr
    assert precious.read_text() == "keep me"
    copy = tmp_path / "world.xml"
    copy.write_text(world.read_text().replace('"../IW_LIACC.xml"', f'"{root / LIACC}"'))
    r = subprocess.run([bridge, "--mode", "virtual", "--world", copy, "--pty", tmp_path / "b",
                        "--lockstep", "--capture", copy], capture_output=True, text=True, timeout=30)
    assert r.returncode != 0 and "not an LCM capture: refusing to overwrite it" in r.stderr
    assert "<Scenario" in copy.read_text()
