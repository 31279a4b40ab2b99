#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""What Ray costs a campaign: N slalom runs (maps/campaigns/slalom_small.toml's variants without
its stuck sonar, N of them) made three ways over the same scenario files, in one sitting so that
the machine's load is the same for all: a plain loop of `iwsim run` one after another,
tools/campaign with 1 worker and with 2 (no feasibility searches, which only failed runs get and
which are not Ray's cost). Prints runs per second for each and Ray's start-up time. A benchmark,
not a test.

    tools/campaign_bench.py [--runs 10000] [--out DIR] [--iwsim PATH]
"""
import project_env  # noqa: F401  (first: the project's venv)
import argparse
import json
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import iwversion

ROOT = pathlib.Path(__file__).resolve().parent.parent


def campaign(spec, out, workers, iwsim):
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, str(ROOT / "tools/campaign.py"), str(spec), "--out", str(out),
                        "--workers", str(workers), "--feasibility", "none", "--iwsim", iwsim],
                       capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode not in (0, 2):
        sys.exit(f"campaign_bench: campaign failed: {p.stderr[-2000:]}")
    m = re.search(r"Ray started in ([0-9.]+) s", p.stderr)
    return wall, float(m.group(1)) if m else float("nan")


def main(argv):
    ap = argparse.ArgumentParser(prog="campaign_bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=10000)
    ap.add_argument("--out", help="where the campaigns go (default: a temporary folder)")
    ap.add_argument("--iwsim", default=str(ROOT / "build/bin/iwsim"))
    iwversion.add_version(ap, "campaign_bench")
    a = ap.parse_args(argv[1:])
    if not 1 <= a.runs <= 1_000_000:
        ap.error("--runs must be in [1, 1000000]")
    out = pathlib.Path(a.out or tempfile.mkdtemp(prefix="campaign_bench_"))
    out.mkdir(parents=True, exist_ok=True)
    base = (ROOT / "maps/campaigns/slalom_small.toml").read_text()
    spec = out / "bench.toml"
    # Its variants without its stuck sonar: the benchmark's runs are the slalom's, as measured.
    base = re.sub(r'(?m)^"fault" = .*\n', "", base)
    spec.write_text(re.sub(r"(?m)^runs = .*$", f"runs = {a.runs}", base)
                    .replace('"../scenarios/', f'"{ROOT}/maps/scenarios/'))
    figures = {}
    figures["ray_1_s"], start1 = campaign(spec, out / "one", 1, a.iwsim)
    figures["ray_2_s"], start2 = campaign(spec, out / "two", 2, a.iwsim)
    files = sorted((out / "one/scenarios").glob("run_*.xml"))
    t0 = time.monotonic()
    for f in files:
        subprocess.run([a.iwsim, "run", str(f), "--json", "--quiet"], capture_output=True)
    figures["loop_s"] = time.monotonic() - t0
    n = len(files)
    print(f"{n} slalom runs (cpu count of this machine: {len(__import__('os').sched_getaffinity(0))})")
    print(f"  plain loop of iwsim run : {figures['loop_s']:8.1f} s  {n / figures['loop_s']:8.1f} runs/s")
    print(f"  campaign, 1 Ray worker  : {figures['ray_1_s']:8.1f} s  {n / figures['ray_1_s']:8.1f} runs/s"
          f"  (Ray start-up {start1:.1f} s)")
    print(f"  campaign, 2 Ray workers : {figures['ray_2_s']:8.1f} s  {n / figures['ray_2_s']:8.1f} runs/s"
          f"  (Ray start-up {start2:.1f} s)")
    print(json.dumps({"runs": n, **figures, "ray_startup_1_s": start1, "ray_startup_2_s": start2}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
