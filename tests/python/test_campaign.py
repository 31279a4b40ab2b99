# SPDX-License-Identifier: MIT
"""tools/campaign on a local Ray: the table against `iwsim run` made one by one (same hashes), the
same table with 1 worker or 2, a resume after an interruption runs only what is missing, Wilson
intervals, and bad SPECs refused."""
import csv
import json
import math
import os
import subprocess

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
    strip = lambda rs: [{k: v for k, v in r.items() if k not in ("wall_time", "command")} for r in rs]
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
             ("[campaign\n", "Expected"))
    for text, says in cases:
        spec = tmp_path / "s.toml"
        spec.write_text(text)
        p = campaign(root, spec, "--out", tmp_path / "o", check=2)
        assert str(spec) in p.stderr and says in p.stderr, (text, p.stderr)
