# SPDX-License-Identifier: MIT
"""tools/campaign on a local Ray: the table against `iwsim run` made one by one (same hashes), the
same table with 1 worker or 2, a resume after an interruption runs only what is missing, Wilson
intervals, and bad SPECs refused."""
import csv
import itertools
import json
import math
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import pytest

SPEC = "maps/campaigns/slalom_small.toml"


def campaign(root, *args, check=0):
    p = subprocess.run([str(root / "tools/campaign"), *map(str, args), "--iwsim", os.environ["IWSIM"]],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == check, p.stderr
    return p


def table(out):
    with open(out / "results.csv") as f:
        return list(csv.DictReader(f))


def wilson(k, n, z=1.959963984540054):  # written again here, from the formula
    p = k / n
    return ((p + z * z / (2 * n) - z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))) / (1 + z * z / n),
            (p + z * z / (2 * n) + z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))) / (1 + z * z / n))


def test_a_campaign_is_its_runs_one_by_one_with_any_number_of_workers(root, tmp_path):
    two, one = tmp_path / "two", tmp_path / "one"
    campaign(root, root / SPEC, "--out", two, "--workers", 2)
    rows = table(two)
    assert [int(r["run"]) for r in rows] == list(range(24))
    for col in ("run", "reached", "collisions", "hash", "command", "v.obstacle.1.dx", "v.start.dir_deg"):
        assert col in rows[0]
    # Every row's command makes the run again, alone, with the same hash.
    for r in rows:
        cmd = r["command"].split()
        out = json.loads(subprocess.run(cmd + ["--json", "--quiet"], capture_output=True, text=True).stdout)
        assert out["hash"] == r["hash"] and out["seed"] == int(r["seed"])
    # The varied values differ from run to run, and the outcome with them (the slalom is fragile).
    assert len({r["v.obstacle.1.dx"] for r in rows}) == 24
    passed = sum(r["passed"] == "True" for r in rows)
    assert 0 < passed < 24
    # One worker: the same table but for the wall times.
    campaign(root, root / SPEC, "--out", one, "--workers", 1)
    where = ("wall_time", "check_time", "command", "scenario", "witness", "trace")  # paths and clocks
    strip = lambda rs: [{k: v for k, v in r.items() if k not in where} for r in rs]
    assert strip(table(one)) == strip(rows)
    # The summary's interval is Wilson's.
    lo, hi = wilson(passed, 24)
    text = (two / "summary.md").read_text()
    assert f"{passed} of 24" in text and f"{100 * lo:.1f}-{100 * hi:.1f}%" in text
    assert (two / "results.parquet").stat().st_size > 0 and (two / "plots/pass_start_dir_deg.png").exists()


def test_resume_runs_only_what_is_missing(root, tmp_path):
    out = tmp_path / "c"
    first = campaign(root, root / SPEC, "--out", out, "--workers", 2, "--limit", 10)
    assert "10 runs (0 done before)" in first.stderr and len(table(out)) == 10
    # An interruption cut the last line short: that run is made again, the others are kept.
    lines = (out / "rows.jsonl").read_text().splitlines()
    (out / "rows.jsonl").write_text("\n".join(lines[:-1]) + "\n" + lines[-1][:20])
    second = campaign(root, root / SPEC, "--out", out, "--workers", 2, "--resume")
    assert "15 runs (9 done before)" in second.stderr
    rows = table(out)
    assert [int(r["run"]) for r in rows] == list(range(24))
    fresh = tmp_path / "fresh"
    campaign(root, root / SPEC, "--out", fresh, "--workers", 2)
    assert [r["hash"] for r in table(fresh)] == [r["hash"] for r in rows]


def test_bad_specs_are_refused_naming_what_is_wrong(root, tmp_path):
    cases = (("[campaign]\nbase = 'nope.xml'\nruns = 3\n", "no such file"),
             ("[campaign]\nbase = '%s'\nruns = 0\n" % (root / "maps/scenarios/liacc_slalom.xml"), "runs must be"),
             ("[campaign]\nbase = '%s'\nruns = 3\n[vary]\n'obstacle.1.dx' = {min = 1, max = 0}\n"
              % (root / "maps/scenarios/liacc_slalom.xml"), "min 1.0 is above max 0.0"),
             ("[campaign]\nbase = '%s'\nruns = 3\n[vary]\n'wheels.colour' = {values = [1]}\n"
              % (root / "maps/scenarios/liacc_slalom.xml"), "not a key this tool varies"),
             ("[campaign]\nbase = '%s'\nruns = 3\n[vary]\n'start.dx' = {min = 0, max = nan}\n"
              % (root / "maps/scenarios/liacc_slalom.xml"), "not a finite number"),
             ("[campaign]\nbase = '%s'\nruns = 3\n[boxes]\ncount = [0]\n"
              % (root / "maps/scenarios/liacc_slalom.xml"), "count: a list of box counts"),
             ("[campaign]\nbase = '%s'\nruns = 3\n[boxes]\ncount = [2]\nsize = {min = 0.3, max = 0.8}\n"
              "band = {min = 5, max = 7}\nmin_gap = 1\ngap_over_chair = 0.2\n"
              % (root / "maps/scenarios/liacc_slalom.xml"), "one of them"),
             ("[campaign]\nbase = '%s'\nruns = 3\n[vary]\n'course.reverse' = {values = [2]}\n"
              % (root / "maps/scenarios/liacc_slalom.xml"), "0 (as given) or 1"),
             ("[campaign\n", "Expected"))
    for text, says in cases:
        spec = tmp_path / "s.toml"
        spec.write_text(text)
        p = campaign(root, spec, "--out", tmp_path / "o", check=2)
        assert str(spec) in p.stderr and says in p.stderr, (text, p.stderr)


def spec_file(tmp_path, root, body, name="s.toml"):
    p = tmp_path / name
    p.write_text(f"[campaign]\nbase = '{root / 'maps/scenarios/liacc_slalom.xml'}'\n" + body)
    return p


def test_random_boxes_reversed_courses_and_noise_scales_are_what_the_spec_says(root, tmp_path):
    spec = spec_file(tmp_path, root, """seed = 3
runs = 12
[vary]
"course.shift" = {min = 0, max = 11.5}
"course.reverse" = {values = [0, 1]}
"noise.scale" = {values = [0.5, 2]}
[boxes]
count = [2, 3]
size = {min = 0.3, max = 0.8}
band = {min = 5.1304, max = 6.91}
clear_start = 1.2
clear_end = 0.6
gap_over_chair = 0.2
replace_obstacles = true
""")
    out = tmp_path / "c"
    campaign(root, spec, "--out", out, "--workers", 2)
    rows = table(out)
    assert {float(r["v.course.reverse"]) for r in rows} == {0.0, 1.0}
    for r in rows:
        sc = ET.parse(r["scenario"]).getroot()
        chair = sc.find("Robot")
        cps = [(float(c.get("X")), float(c.get("Y"))) for c in sc.findall("Checkpoint")]
        shift, reverse = float(r["v.course.shift"]), float(r["v.course.reverse"]) == 1
        first, last = (20 + shift, 10 + shift) if reverse else (10 + shift, 20 + shift)
        assert cps == [(first, 6.1), (last, 6.1)]
        assert (float(chair.get("X")), float(chair.get("DIR"))) == (first, 180.0 if reverse else 0.0)
        assert float(chair.find("Waypoint").get("X")) == last
        assert float(sc.get("NoiseScale")) == float(r["v.noise.scale"])
        # The thesis's boxes are gone; the drawn ones are in the band, between the checkpoints with
        # the clearances asked, apart, and leave a gap of the chair's width + 0.2 m at every x.
        boxes = [tuple(float(o.get(k)) for k in ("X0", "Y0", "X1", "Y1")) for o in sc.findall("Obstacle")]
        assert json.loads(r["boxes"]) == [list(b) for b in boxes]
        assert len(boxes) in (2, 3) and int(r["v.boxes.count"]) == len(boxes)
        lo, hi = (last + 0.6, first - 1.2) if reverse else (first + 1.2, last - 0.6)
        for x0, y0, x1, y1 in boxes:
            assert 0.3 <= x1 - x0 <= 0.8 and 0.3 <= y1 - y0 <= 0.8
            assert lo <= x0 and x1 <= hi and 5.1304 <= y0 and y1 <= 6.91
        for x in [b[0] + (b[2] - b[0]) * k / 20 for b in boxes for k in range(21)]:
            spans = sorted((b[1], b[3]) for b in boxes if b[0] <= x <= b[2])
            edges = [5.1304] + [v for s in spans for v in s] + [6.91]
            assert max(edges[i + 1] - edges[i] for i in range(0, len(edges), 2)) >= 0.66 + 0.2 - 1e-9
        # Gaps between boxes count too: every chain of boxes from one wall to the other has a gap
        # of at least the chair's width + 0.2 m, and the row's passage is the least such gap.
        assert float(r["passage"]) == pytest.approx(chain_passage(boxes, 5.1304, 6.91), abs=1e-12)
        assert float(r["passage"]) >= 0.66 + 0.2 - 1e-9
    summary = (out / "summary.md").read_text()
    assert "## By passage width" in summary and (out / "plots" / "pass_passage.png").exists()


def chain_passage(boxes, low, high):
    """The widest disc that passes between the boxes along the band (low, high), by brute force:
    the least, over every chain wall - boxes in some order - wall, of its widest gap."""
    def apart(a, b):
        return math.hypot(max(0.0, b[0] - a[2], a[0] - b[2]), max(0.0, b[1] - a[3], a[1] - b[3]))
    best = high - low  # the walls alone
    for n in range(1, len(boxes) + 1):
        for chain in itertools.permutations(boxes, n):
            gaps = [chain[0][1] - low, high - chain[-1][3]] + [apart(a, b) for a, b in zip(chain, chain[1:])]
            best = min(best, max(gaps))
    return max(0.0, best)


def test_infeasible_courses_are_counted_apart_and_failures_get_a_witness_and_a_trace(root, tmp_path):
    # Box 1 grown eightfold about its centre (17.3, 6.25): y 5.05-7.45, across the whole corridor.
    spec = spec_file(tmp_path, root, """runs = 3
[vary]
"obstacle.1.scale" = {values = [8]}
""", "blocked.toml")
    out = tmp_path / "blocked"
    campaign(root, spec, "--out", out, "--workers", 1)
    rows = table(out)
    assert all(r["feasible"] == "False" and r["passed"] == "False" for r in rows)
    text = (out / "summary.md").read_text()
    assert "over the feasible courses: 0 of 0" in text and "left out: 3" in text
    # The slalom with box 2 moved: avoid fails some; each failure has a way through found for it.
    out2 = tmp_path / "open"
    campaign(root, root / SPEC, "--out", out2, "--workers", 2, "--limit", 12)
    failed = [r for r in table(out2) if r["passed"] == "False"]
    assert failed, "the old avoid fails some of these"
    for r in failed:
        if r["feasible"] == "True":
            witness = (out2 / "witness" / f"run_{int(r['run']):06d}.csv").read_text().splitlines()
            assert witness[0] == "x,y,dir" and len(witness) > 50 and r["witness"]
        assert pathlib.Path(r["trace"]).read_text().startswith("t,robot,x,y")
    assert (out2 / "plots/failing_runs.png").stat().st_size > 10000
    for r in table(out2):
        assert 0 <= float(r["min_clearance"]) <= 5


def test_a_yaml_spec_is_the_toml_one_and_anchors_are_refused(root, tmp_path):
    base = root / "maps/scenarios/liacc_slalom.xml"
    yaml_spec = tmp_path / "s.yaml"
    yaml_spec.write_text(f"""campaign:
  base: {base}
  seed: 7
  runs: 6
vary:
  obstacle.1.dx: {{min: -0.15, max: 0.15}}
  start.dir_deg: {{min: -8, max: 8}}
""")
    toml_spec = tmp_path / "s.toml"
    toml_spec.write_text(f"""[campaign]
base = "{base}"
seed = 7
runs = 6
[vary]
"obstacle.1.dx" = {{min = -0.15, max = 0.15}}
"start.dir_deg" = {{min = -8, max = 8}}
""")
    campaign(root, yaml_spec, "--out", tmp_path / "y", "--workers", 1, "--feasibility", "none")
    campaign(root, toml_spec, "--out", tmp_path / "t", "--workers", 1, "--feasibility", "none")
    assert [r["hash"] for r in table(tmp_path / "y")] == [r["hash"] for r in table(tmp_path / "t")]
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text("a: &x [1, 2]\nb: [*x, *x]\n")
    p = campaign(root, bomb, "--out", tmp_path / "b", check=2)
    assert f"{bomb}:1:4: anchors and aliases are not accepted" in p.stderr
