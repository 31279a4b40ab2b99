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
    # From then on it holds still: the pose does not change after the motors have run down.
    after = [(float(r["x"]), float(r["y"]), float(r["dir_deg"])) for r in rows if float(r["t"]) >= stop + 2]
    assert after and all(a == after[0] for a in after)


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
