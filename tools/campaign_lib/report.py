# SPDX-License-Identifier: MIT
"""A campaign's outputs: results.csv and results.parquet (one row per run, in run order), and
summary.md: the pass rate over the feasible courses with a 95% Wilson interval, overall and per
varied value, the infeasible courses apart, and the worst runs with the commands that make them
again; plots of the pass rate against each varied value and of the failing runs' trajectories."""
import csv
import json
import math
import os

Z = 1.959963984540054  # the normal quantile of 97.5%


def wilson(k, n):
    """The 95% Wilson score interval of k successes in n trials: (low, high)."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + Z * Z / n
    centre = (p + Z * Z / (2 * n)) / d
    half = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / d
    return (max(0.0, centre - half), min(1.0, centre + half))


COLUMNS_FIRST = ["run", "seed", "reached", "passed", "collisions", "checkpoint_times", "min_clearance",
                 "path_length", "final_x", "final_y", "final_dir", "sim_time", "hash", "exit", "error",
                 "reason", "feasible", "feasibility", "witness", "trace", "boxes", "passage", "robot", "wall_time",
                 "check_time", "scenario", "command"]


def columns(rows):
    varied = sorted({k for r in rows for k in r if k.startswith("v.")})
    return COLUMNS_FIRST[:2] + varied + COLUMNS_FIRST[2:]


def write_tables(out_dir, rows):
    cols = columns(rows)
    with open(os.path.join(out_dir, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: r.get(c, "") for c in cols})
    import pyarrow as pa
    import pyarrow.parquet as pq
    table = pa.table({c: [r.get(c) for r in rows] for c in cols})
    pq.write_table(table, os.path.join(out_dir, "results.parquet"))


def _bins(rows, key):
    """(label, rows) groups of one varied key: each value, or five equal-count bins of a range."""
    vals = sorted({r[key] for r in rows}, key=lambda v: (isinstance(v, str), v))
    if len(vals) <= 8:
        return [(repr(v) if isinstance(v, str) else f"{v:g}", [r for r in rows if r[key] == v]) for v in vals]
    ordered = sorted(rows, key=lambda r: r[key])
    groups = []
    for b in range(5):
        part = ordered[len(ordered) * b // 5: len(ordered) * (b + 1) // 5]
        if part:
            groups.append((f"{part[0][key]:.3g} .. {part[-1][key]:.3g}", part))
    return groups


PASSAGE_BIN = 0.05  # m: the summary's and the plot's bins of passage width


def _passage_bins(rows):
    """(label, rows) groups by passage width (random boxes only), PASSAGE_BIN m a bin."""
    if not any(r.get("passage") is not None for r in rows):
        return []
    keyed = {}
    for r in rows:
        if r.get("passage") is not None:
            keyed.setdefault(math.floor(r["passage"] / PASSAGE_BIN), []).append(r)
    return [(f"{b * PASSAGE_BIN:.2f} .. {(b + 1) * PASSAGE_BIN:.2f} m", keyed[b]) for b in sorted(keyed)]


def _groups(rows):
    """(title, [(label, rows)]) of every varied key, then of the passage width."""
    out = [(f"`{key[2:]}`", _bins(rows, key))
           for key in sorted({c for r in rows for c in r if c.startswith("v.")})]
    passage = _passage_bins(rows)
    if passage:
        out.append(("passage width (the widest disc that passes between the boxes)", passage))
    return out


def counted(rows):
    """The runs that count against the firmware: all but the courses shown to have no way through
    (an undecided search counts against it)."""
    return [r for r in rows if r.get("feasible") is not False or r["passed"]]


def summary(spec, rows, out_dir):
    everything = rows
    infeasible = [r for r in rows if r.get("feasible") is False and not r["passed"]]
    failed = [r for r in rows if not r["passed"] and r.get("feasible") is None and r["exit"] in (0, 1)]
    undecided = [r for r in failed if r.get("feasibility")]      # searched, no answer
    unsearched = [r for r in failed if not r.get("feasibility")]  # --feasibility none
    rows = counted(rows)
    n = len(rows)
    k = sum(1 for r in rows if r["passed"])
    lo, hi = wilson(k, n)
    clear = [r["min_clearance"] for r in rows if r.get("min_clearance") is not None]
    lines = [f"# Campaign {os.path.basename(spec['path'])}", "",
             f"Base scenario `{spec['base']}`, campaign seed {spec['seed']}, {spec['mode']}, "
             f"{len(everything)} runs.", "",
             f"**Pass rate over the feasible courses: {k} of {n} = {100 * k / max(n, 1):.1f}% (95% Wilson "
             f"interval {100 * lo:.1f}-{100 * hi:.1f}%).**", "",
             f"Infeasible courses (no way through for the chair's footprint, `iwsim feasible`), left out: "
             f"{len(infeasible)}; failures whose search was undecided, counted as failures: {len(undecided)}"
             + (f"; failures not searched (--feasibility none), counted as failures: {len(unsearched)}"
                if unsearched else "") + ".", "",
             f"Reached every checkpoint: {sum(1 for r in rows if r['reached'])}; runs with a collision: "
             f"{sum(1 for r in rows if (r.get('collisions') or 0) > 0)}; errors (bad input): "
             f"{sum(1 for r in rows if r['exit'] not in (0, 1))}"
             + (f"; minimum clearance: lowest {min(clear):.3f} m, median {sorted(clear)[len(clear) // 2]:.3f} m"
                if clear else "") + ".", ""]
    for title, groups in _groups(rows):
        lines += [f"## By {title}", "", "| value | runs | passed | rate | 95% interval |",
                  "| --- | --- | --- | --- | --- |"]
        for label, group in groups:
            gk = sum(1 for r in group if r["passed"])
            glo, ghi = wilson(gk, len(group))
            lines.append(f"| {label} | {len(group)} | {gk} | {100 * gk / len(group):.1f}% | "
                         f"{100 * glo:.1f}-{100 * ghi:.1f}% |")
        lines.append("")
    worst = sorted((r for r in rows if not r["passed"]),
                   key=lambda r: (-(r.get("collisions") or 0), len(json.loads(r.get("checkpoint_times") or "[]")),
                                  r["run"]))[:10]
    lines += ["## The worst runs", "", "| run | collisions | reason | witness | command |",
              "| --- | --- | --- | --- | --- |"]
    for r in worst:
        why = (r.get("reason") or r.get("error") or "").replace("|", "/")
        lines.append(f"| {r['run']} | {r.get('collisions')} | {why} | {r.get('witness') or r.get('feasibility') or ''} "
                     f"| `{r['command']}` |")
    if not worst:
        lines.append("| (none failed) | | | | |")
    lines += ["", "## Infeasible courses", "", "| run | search | command |", "| --- | --- | --- |"]
    for r in infeasible[:50]:
        lines.append(f"| {r['run']} | {r.get('feasibility')} | `{r['command']}` |")
    if not infeasible:
        lines.append("| (none) | | |")
    with open(os.path.join(out_dir, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return k, n, lo, hi


def _plot_names(rows):
    """The file names of _groups' plots, in the same order."""
    names = ["pass_" + key[2:].replace(".", "_") + ".png"
             for key in sorted({c for r in rows for c in r if c.startswith("v.")})]
    return names + (["pass_passage.png"] if _passage_bins(rows) else [])


def plots(rows, out_dir, walls=None):
    """walls: [[(x, y), ...]] of the map, for the failing runs' trajectories (none: not drawn)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(os.path.join(out_dir, "plots"), exist_ok=True)
    rows = counted(rows)
    written = []
    for (title, groups), name in zip(_groups(rows), _plot_names(rows)):
        rates = [sum(1 for r in g if r["passed"]) / len(g) for _, g in groups]
        errs = [wilson(sum(1 for r in g if r["passed"]), len(g)) for _, g in groups]
        fig, ax = plt.subplots(figsize=(7, 4))
        x = range(len(groups))
        ax.bar(x, rates, color="tab:blue")
        ax.errorbar(x, rates, yerr=[[max(0.0, r - e[0]) for r, e in zip(rates, errs)],
                                    [max(0.0, e[1] - r) for r, e in zip(rates, errs)]],
                    fmt="none", ecolor="black", capsize=3)
        ax.set_xticks(list(x), [label for label, _ in groups], rotation=20, fontsize=8)
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("pass rate (95% Wilson)")
        ax.set_title(title.replace("`", ""))
        fig.tight_layout()
        name = os.path.join(out_dir, "plots", name)
        fig.savefig(name, dpi=80)
        plt.close(fig)
        written.append(name)
    failing = [r for r in rows if not r["passed"] and r.get("trace")][:12]
    if failing and walls is not None:
        from . import trajectories
        written.append(trajectories.plot(plt, failing, walls, os.path.join(out_dir, "plots", "failing_runs.png")))
    return written
