# SPDX-License-Identifier: MIT
"""iwsim feasible: the thesis's slalom is open, a gap one centimetre narrower than the chair is
closed and one five centimetres wider is open, and every witness pose is checked here again with
a rectangle test written independently of the library (the chair's corners against the boxes)."""
import json
import math
import re

SLALOM = "maps/scenarios/liacc_slalom.xml"
# The prototype chair: Width 1.04 m along its heading, Height 0.66 m across, COM 0.81 (the centre
# of movement is 0.81 of the length behind the front edge: robot.h).
LENGTH, WIDTH, COM = 1.04, 0.66, 0.81


def with_gap(root, tmp_path, gap):
    """The slalom with box B replaced by a wall from the corridor's bottom (y 5.1304) up to
    leave `gap` m below the top wall (y 6.91) at x 19.0-19.3."""
    text = (root / SLALOM).read_text()
    text = text.replace('Map="../IW_LIACC.xml"', f'Map="{root}/maps/IW_LIACC.xml"')
    text = re.sub(r'<Obstacle Name="B"[^>]*/>',
                  f'<Obstacle Name="B" X0="19.0" Y0="5.0" X1="19.3" Y1="{6.91 - gap!r}" Height="1"/>', text)
    p = tmp_path / f"gap_{gap}.xml"
    p.write_text(text)
    return p


def corners(x, y, d):
    c, s = math.cos(d), math.sin(d)
    back, front, half = -(1 - COM) * LENGTH, COM * LENGTH, WIDTH / 2
    return [(x + c * a - s * b, y + s * a + c * b) for a, b in
            ((back, -half), (front, -half), (front, half), (back, half))]


def separated(poly_a, poly_b):
    """Separating-axis test of two convex polygons (corner lists)."""
    for poly in (poly_a, poly_b):
        for i in range(len(poly)):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
            nx, ny = y1 - y0, x0 - x1
            pa = [nx * px + ny * py for px, py in poly_a]
            pb = [nx * px + ny * py for px, py in poly_b]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return True
    return False


def boxes(path):
    text = path.read_text()
    for m in re.finditer(r'<Obstacle [^>]*X0="([-\d.e]+)" Y0="([-\d.e]+)" X1="([-\d.e]+)" Y1="([-\d.e]+)"', text):
        x0, y0, x1, y1 = map(float, m.groups())
        yield [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def check_witness(path, out):
    poses = out["path"]
    assert poses[0] == [10.0, 6.1, 0.0]  # the robot's start
    assert math.hypot(poses[-1][0] - 20.0, poses[-1][1] - 6.1) <= 0.5  # in the last checkpoint
    # The scenario's boxes and the corridor's walls near the course (IW_LIACC.xml).
    obstacles = list(boxes(path)) + [
        [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] for x0, y0, x1, y1 in
        ((10.4159, 4.9903, 32.84, 5.1304), (13.52, 6.91, 32.84, 7.21), (10.91, 7.21, 13.52, 10.6))]
    for (x0, y0, d0), (x1, y1, d1) in zip(poses, poses[1:]):
        assert math.hypot(x1 - x0, y1 - y0) <= 0.1 + 1e-9  # one short move apart
        for b in obstacles:
            assert separated(corners(x1, y1, d1), b), (x1, y1, d1)
    assert out["length"] > 9.5


def test_the_thesis_slalom_is_feasible_and_its_witness_is_collision_free(iwsim, root, tmp_path):
    csv = tmp_path / "witness.csv"
    p = iwsim("feasible", root / SLALOM, "--json", "--witness", csv, check=0)
    out = json.loads(p.stdout)
    assert out["feasible"] is True and out["result"] == "found"
    check_witness(root / SLALOM, out)
    rows = csv.read_text().splitlines()
    assert rows[0] == "x,y,dir" and len(rows) == len(out["path"]) + 1


def test_a_gap_narrower_than_the_chair_is_infeasible_and_a_wider_one_is_not(iwsim, root, tmp_path):
    closed = iwsim("feasible", with_gap(root, tmp_path, WIDTH - 0.01), "--json", check=1)
    assert json.loads(closed.stdout)["feasible"] is False
    assert json.loads(closed.stdout)["path"] == []
    path = with_gap(root, tmp_path, WIDTH + 0.05)
    open_ = json.loads(iwsim("feasible", path, "--json", check=0).stdout)
    check_witness(path, open_)
    # The witness goes through the gap: near x 19.15 the chair's centre is within it.
    near = [p for p in open_["path"] if 18.9 < p[0] < 19.4]
    assert near and all(p[1] > 6.91 - (WIDTH + 0.05) for p in near)


def test_a_search_past_its_limit_is_undecided_and_bad_options_are_refused(iwsim, root, tmp_path):
    p = iwsim("feasible", with_gap(root, tmp_path, WIDTH - 0.01), "--max-expansions", "100", "--json",
              check=3)
    assert json.loads(p.stdout)["feasible"] is None
    for bad in (["--resolution", "0"], ["--headings", "4"], ["--robot", "9"], ["--margin", "x"]):
        r = iwsim("feasible", root / SLALOM, *bad, check=2)
        assert r.stderr.strip()
