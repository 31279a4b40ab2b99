# SPDX-License-Identifier: MIT
"""Running a batch of a campaign's scenario files with `iwsim run --json`, one process each, and
turning each answer into a table row. A batch is one Ray task: scheduling costs little next to a
batch of runs of a few milliseconds each.

A run that fails is looked at twice more: `iwsim feasible` searches its course for a way of the
chair's footprint (so an impossible course is not counted against the firmware; the witness path
goes to DIR/witness/), and the run is made again with `--log` into DIR/traces/ for the plot of
its trajectory (the same run: it is deterministic). A run that reached every checkpoint without
touching anything is its own witness."""
import json
import os
import subprocess
import time


RUN_TIMEOUT = 3600  # s of wall time for one run (a simulated hour at 100x is 36 s)
SEARCH_TIMEOUT = 600


def _feasible(iwsim, path, witness):
    """True, False, or None (undecided or the search failed), and what it said."""
    try:
        p = subprocess.run([iwsim, "feasible", path, "--json", "--witness", witness], capture_output=True,
                           text=True, timeout=SEARCH_TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, f"feasibility search: no answer in {SEARCH_TIMEOUT} s"
    if p.returncode not in (0, 1, 3):
        return None, "feasibility search: " + (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
    out = json.loads(p.stdout)
    return out["feasible"], out["result"]


def run_one(iwsim, index, path, meta, out_dir=None):
    t0 = time.monotonic()
    row = {"run": index, "seed": meta["seed"], **{"v." + k: v for k, v in meta["values"].items()},
           "robot": meta["robot"], "scenario": path, "command": f"{iwsim} run {path}"}
    if "boxes" in meta:
        row["boxes"] = json.dumps(meta["boxes"])
        row["passage"] = meta["passage"]

    def failed(code, why):
        row.update(exit=code, wall_time=time.monotonic() - t0, error=why[:500], reached=False,
                   passed=False, collisions=None, hash=None, feasible=None)
        return row
    try:
        p = subprocess.run([iwsim, "run", path, "--json", "--quiet"], capture_output=True, text=True,
                           timeout=RUN_TIMEOUT)
    except subprocess.TimeoutExpired:
        return failed(-1, f"no answer in {RUN_TIMEOUT} s")
    row.update(exit=p.returncode, wall_time=time.monotonic() - t0)
    if p.returncode not in (0, 1):
        return failed(p.returncode, (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1])
    try:
        out = json.loads(p.stdout)
    except json.JSONDecodeError:
        return failed(3, "iwsim run wrote no JSON")
    chair = next((r for r in out["robots"] if r["id"] == meta["robot"]), out["robots"][0])
    row.update(error="", reached=bool(chair["reached_all"]), passed=bool(chair["passed"]),
               reason=chair["reason"], collisions=chair["collisions"],
               checkpoint_times=json.dumps(chair["checkpoints"]), path_length=chair["path_length"],
               min_clearance=chair["min_clearance"],
               final_x=chair["final"]["x"], final_y=chair["final"]["y"], final_dir=chair["final"]["dir"],
               sim_time=out["time"], hash=out["hash"], feasible=None, feasibility="", witness="", trace="")
    if row["reached"] and row["collisions"] == 0:
        row.update(feasible=True, feasibility="the run itself")
    elif out_dir:
        witness = os.path.join(out_dir, "witness", f"run_{index:06d}.csv")
        row["feasible"], row["feasibility"] = _feasible(iwsim, path, witness)
        if row["feasible"]:
            row["witness"] = witness
        trace = os.path.join(out_dir, "traces", f"run_{index:06d}.csv")
        subprocess.run([iwsim, "run", path, "--quiet", "--log", trace], capture_output=True,
                       timeout=RUN_TIMEOUT)
        row["trace"] = trace
    row["check_time"] = time.monotonic() - t0 - row["wall_time"]
    return row


def run_batch(iwsim, items, out_dir=None):
    """items: [(index, path, meta)] -> rows, in the same order. With out_dir, failed runs get a
    feasibility search and a trace."""
    if out_dir:
        for sub in ("witness", "traces"):
            os.makedirs(os.path.join(out_dir, sub), exist_ok=True)
    return [run_one(iwsim, i, p, m, out_dir) for i, p, m in items]
