# SPDX-License-Identifier: MIT
"""Running a batch of a campaign's scenario files with `iwsim run --json`, one process each, and
turning each answer into a table row. A batch is one Ray task: scheduling costs little next to a
batch of runs of a few milliseconds each."""
import json
import subprocess
import time


RUN_TIMEOUT = 3600  # s of wall time for one run (a simulated hour at 100x is 36 s)


def run_one(iwsim, index, path, meta):
    t0 = time.monotonic()
    row = {"run": index, "seed": meta["seed"], **{"v." + k: v for k, v in meta["values"].items()},
           "command": f"{iwsim} run {path}"}

    def failed(code, why):
        row.update(exit=code, wall_time=time.monotonic() - t0, error=why[:500], reached=False,
                   passed=False, collisions=None, hash=None)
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
               final_x=chair["final"]["x"], final_y=chair["final"]["y"], final_dir=chair["final"]["dir"],
               sim_time=out["time"], hash=out["hash"])
    return row


def run_batch(iwsim, items):
    """items: [(index, path, meta)] -> rows, in the same order."""
    return [run_one(iwsim, i, p, m) for i, p, m in items]
