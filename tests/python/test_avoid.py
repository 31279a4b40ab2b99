# SPDX-License-Identifier: MIT
"""The avoid firmware's promises beyond passing the slalom (tests/scenario_test.cpp has that):
blocked, it backs off and gets round another way; with no way at all it stops before the time
limit, says so in its log and touches nothing."""
import csv
import json
import re

SLALOM = "maps/scenarios/liacc_slalom.xml"


def walled(root, tmp_path):
    """The slalom with box B replaced by a wall across the whole corridor at x 16.0-16.3."""
    text = (root / SLALOM).read_text().replace('Map="../IW_LIACC.xml"', f'Map="{root}/maps/IW_LIACC.xml"')
    text = re.sub(r'<Obstacle Name="B"[^>]*/>', '<Obstacle Name="wall" X0="16.0" Y0="5.0" X1="16.3" Y1="7.0"/>', text)
    p = tmp_path / "walled.xml"
    p.write_text(text)
    return p


def test_with_no_way_through_it_stops_in_time_says_so_and_touches_nothing(iwsim, root, tmp_path):
    path = walled(root, tmp_path)
    assert iwsim("feasible", path, check=1)  # there is indeed none
    log = tmp_path / "run.csv"
    p = iwsim("run", path, "--log", log, check=1)
    said = re.search(r"t=([0-9.]+) robot 1: avoid: no way through found to waypoint 0: stopped at "
                     r"\(([-0-9.]+), ([-0-9.]+)\)", p.stderr)
    assert said, p.stderr
    stop = float(said.group(1))
    assert stop < 120 - 2  # before the time limit
    rows = list(csv.DictReader(log.open()))
    assert max(int(r["collisions"]) for r in rows) == 0
    # From then on it holds still: once the motors have run down (their output decays towards the
    # zero commanded, never quite reaching it), the pose moves by less than a millimetre.
    after = [(float(r["x"]), float(r["y"]), float(r["dir_deg"])) for r in rows if float(r["t"]) >= stop + 2]
    assert len(after) > 10
    assert all(abs(a[0] - after[0][0]) < 1e-3 and abs(a[1] - after[0][1]) < 1e-3 and
               abs(a[2] - after[0][2]) < 0.05 for a in after), (after[0], after[-1])


def test_blocked_it_backs_off_and_gets_round(iwsim, root, tmp_path):
    path = root / "tests/data/avoid/backs_off.xml"
    log = tmp_path / "run.csv"
    p = iwsim("run", path, "--log", log, check=0)
    assert "backing off" in p.stderr
    rows = list(csv.DictReader(log.open()))
    backed = [float(r["t"]) for r in rows if float(r["v"]) < -0.01]
    assert backed, "it drove backwards"
    out = json.loads(iwsim("run", path, "--json", "--quiet", check=0).stdout)["robots"][0]
    assert out["reached_all"] and out["collisions"] == 0 and out["checkpoints"][-1] > max(backed)


def test_the_guard_stops_a_plan_that_would_take_it_into_a_wall(iwsim, root, tmp_path):
    """A course where a plan made from an older view turns the chair's front corner into the
    wall: with the guard (default 2 cm) it stops that plan and gets through; without it
    (guard=0), the same course, seed and noise, it touches the wall."""
    path = root / "tests/data/avoid/guard_wall.xml"
    out = json.loads(iwsim("run", path, "--json", "--quiet", check=0).stdout)["robots"][0]
    assert out["reached_all"] and out["collisions"] == 0, out
    off = tmp_path / "no_guard.xml"
    off.write_text(path.read_text().replace('Map="../../../maps/', f'Map="{root}/maps/')
                   .replace("<Encoder", '<Param Name="guard" Value="0"/><Encoder', 1))
    out = json.loads(iwsim("run", off, "--json", "--quiet", check=1).stdout)["robots"][0]
    assert out["collisions"] > 0, out


def test_parameters_that_make_no_sense_are_refused_and_it_touches_nothing(iwsim, root, tmp_path):
    text = (root / SLALOM).read_text().replace('Map="../IW_LIACC.xml"', f'Map="{root}/maps/IW_LIACC.xml"')
    # (A rear sonar's: without a side sonar the chair is blind along that flank and may brush a
    # box it passed, which is not what this test is about.)
    bad = ('<Param Name="waypoints" Value="1e30"/><Param Name="s6_cone" Value="-1"/>'
           '<Param Name="track" Value="1e30"/>')
    p = tmp_path / "bad.xml"
    p.write_text(text.replace("</Robot>", bad + "</Robot>"))
    r = iwsim("run", p)  # the firmware's log on stderr (--json keeps it quiet)
    assert r.returncode in (0, 1), r.stderr
    assert "avoid: sonar 6's layout makes no sense: not used" in r.stderr
    assert "avoid: parameter track out of [0.05, 10]: 0.66 used" in r.stderr
    assert json.loads(iwsim("run", p, "--json").stdout)["robots"][0]["collisions"] == 0
    # Wheels 1e6 times too big: the odometry leaves any sane range at once and it holds still.
    p.write_text(text.replace("</Robot>", '<Param Name="wheel_radius" Value="1e30"/></Robot>'))
    assert "avoid: odometry out of range" in iwsim("run", p).stderr
    out = json.loads(iwsim("run", p, "--json").stdout)["robots"][0]
    assert out["collisions"] == 0 and out["path_length"] < 0.1
