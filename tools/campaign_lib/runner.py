# SPDX-License-Identifier: MIT
"""Running a batch of a campaign's scenario files with `iwsim run --json`, one process each, and
turning each answer into a table row. A batch is one Ray task: scheduling costs little next to a
batch of runs of a few milliseconds each."""
import json
import subprocess
import time


def run_one(iwsim, index, path, meta):
    t0 = time.monotonic()
    p = subprocess.run([iwsim, "run", path, "--json", "--quiet"], capture_output=True, text=True,
                       timeout=3600)
    wall = time.monotonic() - t0
    row = {"run": index, "seed": meta["seed"], **{"v." + k: v for k, v in meta["values"].items()},
           "exit": p.returncode, "wall_time": wall, "command": f"{iwsim} run {path}"}
    if p.returncode not in (0, 1):
        row.update(error=(p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1][:500],
                   reached=False, passed=False, collisions=None, hash=None)
        return row
    out = json.loads(p.stdout)
    chair = next((r for r in out["robots"] if r["id"] == meta["robot"]), out["robots"][0])
    row.update(error="", reached=bool(chair["reached_all"]), passed=bool(chair["passed"]),
               reason=chair["reason"], collisions=chair["collisions"],
               checkpoint_times=json.dumps(chair["checkpoints"]), path_length=chair["path_length"],
               final_x=chair["final"]["x"], final_y=chair["final"]["y"], final_dir=chair["final"]["dir"],
               sim_time=out["time"], hash=out["hash"])
    return row


def run_batch(iwsim, items):
    """items: [(index, path, meta)] -> rows, in the same order."""
    return [run_one(iwsim, i, p, m) for i, p, m in items]
