#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Campaigns on Ray: thousands of variants of a scenario (seeds, obstacles, start pose, the course
along the corridor, chair parameters, firmware parameters, faults), run with `iwsim run`, into one
table with pass rates and 95% Wilson intervals.

    tools/campaign SPEC --out DIR [--limit N] [--address ADDR] [--workers N] [--resume]
                   [--batch N] [--feasibility failed|none] [--iwsim PATH]

SPEC is TOML or YAML (tools/campaign_lib/spec.py, maps/campaigns/). Every run is reproducible on its own:
its scenario file is written to DIR/scenarios/, its seed comes from the campaign seed and its
index, and its row carries the command that runs it again. The same SPEC gives the same table,
hashes included, with any number of workers. Results are appended to DIR/rows.jsonl as batches
finish: Ctrl-C keeps them, and --resume runs only what is missing. Ray starts on this machine
(ray.init()) unless --address (or RAY_ADDRESS) names a cluster.
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import json
import os
import pathlib
import sys
import time

import iwversion
from campaign_lib import boxes as boxmod, report, runner, scenarios, spec as specmod, trajectories, variants

ROOT = pathlib.Path(__file__).resolve().parent.parent


def positive(text):
    v = int(text)
    if v < 1:
        raise argparse.ArgumentTypeError(f"{v} is not >= 1")
    return v


def load_rows(path):
    """The rows already in rows.jsonl (a line cut short by an interruption is dropped)."""
    rows = {}
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue
            # Anything else that is not a row this tool wrote is dropped too: its run is made again.
            if isinstance(r, dict) and isinstance(r.get("run"), int) and "exit" in r and "passed" in r:
                rows[r["run"]] = r
    return rows


def progress(done, total, t0, started_with, last=[-1]):
    """The bar with the rate and the time left: redrawn on a terminal, a line every tenth else."""
    tenth = 10 * done // max(total, 1)
    if not sys.stderr.isatty() and tenth == last[0] and done != total:
        return
    last[0] = tenth
    rate = (done - started_with) / max(time.monotonic() - t0, 1e-9)
    left = (total - done) / rate if rate > 0 else float("inf")
    bar = "#" * int(30 * done / max(total, 1))
    end = "" if sys.stderr.isatty() else "\n"
    sys.stderr.write(f"\r[{bar:<30}] {done}/{total}  {rate:.1f} runs/s  {left:.0f} s left {end}")
    sys.stderr.flush()


def main(argv):
    ap = argparse.ArgumentParser(prog="campaign", description=__doc__.split("\n\n")[0])
    ap.add_argument("spec")
    ap.add_argument("--out", required=True, help="the campaign's folder")
    ap.add_argument("--limit", type=positive, help="only the first N runs of the SPEC")
    ap.add_argument("--address", default=os.environ.get("RAY_ADDRESS"), help="a Ray cluster")
    ap.add_argument("--workers", type=positive, help="CPUs of the local Ray (default: all)")
    ap.add_argument("--resume", action="store_true", help="run only the runs not yet in DIR")
    ap.add_argument("--batch", type=positive, help="runs per Ray task (default: about 8 tasks a worker)")
    ap.add_argument("--feasibility", choices=("failed", "none"), default="failed",
                    help="search each failed run's course for a way through (default), or not")
    ap.add_argument("--iwsim", default=str(ROOT / "build/bin/iwsim"))
    iwversion.add_version(ap, "campaign")
    a = ap.parse_args(argv[1:])
    try:
        spec = specmod.load(a.spec)
    except specmod.SpecError as e:
        sys.stderr.write(f"campaign: {e}\n")
        return 2
    if not os.access(a.iwsim, os.X_OK):
        sys.stderr.write(f"campaign: --iwsim {a.iwsim}: not an executable (build first: tools/test)\n")
        return 2
    spec["robot_id"] = spec["robot"]
    out = pathlib.Path(a.out)
    (out / "scenarios").mkdir(parents=True, exist_ok=True)
    rows_path = out / "rows.jsonl"
    done = load_rows(rows_path) if a.resume else {}
    if not a.resume and rows_path.exists():
        rows_path.unlink()
    total = min(spec["runs"], a.limit) if a.limit else spec["runs"]
    (out / "spec.json").write_text(json.dumps(spec, indent=1, sort_keys=True))
    # Every run's file, made from the SPEC and its index only.
    todo = []
    for i in range(total):
        if i in done:
            continue
        v = variants.run(spec, i)
        path = out / "scenarios" / f"run_{i:06d}.xml"
        try:
            text, boxes = scenarios.build(spec["base"], spec["robot"], v["seed"], v["values"],
                                          spec["boxes"], variants.box_stream(spec, i))
        except scenarios.VariantError as e:
            sys.stderr.write(f"campaign: run {i}: {e}\n")
            return 2
        if not path.exists() or path.read_bytes() != text:
            path.write_bytes(text)
        meta = {"seed": v["seed"], "values": v["values"], "robot": spec["robot"]}
        if spec["boxes"]:
            meta["values"] = {**v["values"], "boxes.count": len(boxes)}
            meta["boxes"] = boxes
            band = spec["boxes"]["band"]
            meta["passage"] = boxmod.passage(boxes, (band["min"], band["max"]))
        todo.append((i, str(path), meta))
    if todo:
        import ray
        t_ray = time.monotonic()
        if a.address:
            ray.init(address=a.address, log_to_driver=False)
        else:  # this machine, loopback only, no dashboard
            # Ray runs its workers at nice 15 by default: beside any other load on the machine they
            # would get almost no CPU, and a campaign would crawl. They run at the campaign's own
            # priority instead (a cluster keeps its own setting).
            ray.init(num_cpus=a.workers, include_dashboard=False, log_to_driver=False,
                     _node_ip_address="127.0.0.1", _system_config={"worker_niceness": 0})
        startup = time.monotonic() - t_ray
        workers = int(ray.cluster_resources().get("CPU", 1))
        batch = a.batch or max(1, min(200, len(todo) // (8 * workers) or 1))
        task = ray.remote(runner.run_batch)
        out_abs = str(out.resolve()) if a.feasibility == "failed" else None
        pending = [task.remote(a.iwsim, todo[k:k + batch], out_abs) for k in range(0, len(todo), batch)]
        sys.stderr.write(f"campaign: {len(todo)} runs ({len(done)} done before) on {workers} Ray CPUs, "
                         f"{batch} a task; Ray started in {startup:.1f} s\n")
        t0, started = time.monotonic(), len(done)
        try:
            with rows_path.open("a") as f:
                while pending:
                    ready, pending = ray.wait(pending, num_returns=1)
                    for r in ray.get(ready[0]):
                        f.write(json.dumps(r, sort_keys=True) + "\n")
                        done[r["run"]] = r
                    f.flush()
                    progress(len(done), total, t0, started)
        except KeyboardInterrupt:
            sys.stderr.write(f"\ncampaign: interrupted: {len(done)} of {total} runs are in {rows_path}; "
                             "--resume runs the rest\n")
            ray.shutdown()
            return 130
        sys.stderr.write("\n")
        ray.shutdown()
    rows = [done[i] for i in sorted(done) if i < total]
    report.write_tables(str(out), rows)
    k, n, lo, hi = report.summary(spec, rows, str(out))
    walls = trajectories.map_walls(a.iwsim, scenarios.map_path(spec["base"]))
    report.plots(rows, str(out), walls)
    print(f"campaign: {k} of {n} passed ({100 * k / max(n, 1):.1f}%, 95% Wilson {100 * lo:.1f}-{100 * hi:.1f}%); "
          f"{out / 'results.csv'}, {out / 'results.parquet'}, {out / 'summary.md'}")
    return 0 if all(r["exit"] in (0, 1) for r in rows) else 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
