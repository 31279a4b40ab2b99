#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Plots an `iwsim run --log` CSV: the map, the scenario's obstacles and checkpoints, and each
robot's trajectory (as the thesis's Fig 7.6), and speed over time (as Figs 7.3/7.4), to PNG.

    tools/plot.py SCENARIO.xml LOG.csv OUT.png
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import csv
import os
import sys
import xml.etree.ElementTree as ET

import iwversion
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402


def load_scenario(path):
    root = ET.parse(path).getroot()
    lab_path = os.path.join(os.path.dirname(os.path.abspath(path)), root.get("Map"))
    lab = ET.parse(lab_path).getroot()
    walls = [[(float(c.get("X")), float(c.get("Y"))) for c in w.findall("Corner")]
             for w in lab.findall("Wall")]
    obstacles = [tuple(float(o.get(k)) for k in ("X0", "Y0", "X1", "Y1")) for o in root.findall("Obstacle")]
    checkpoints = [(float(c.get("X")), float(c.get("Y")), float(c.get("Radius", "0.5")))
                   for c in root.findall("Checkpoint")]
    return root.get("Name", ""), float(lab.get("Width")), float(lab.get("Height")), walls, obstacles, checkpoints


def load_log(path):
    robots = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            r = robots.setdefault(int(row["robot"]), {"t": [], "x": [], "y": [], "v": []})
            for key in ("t", "x", "y", "v"):
                r[key].append(float(row[key]))
    return robots


def main(argv):
    ap = argparse.ArgumentParser(prog="plot.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", help="the scenario the log is of (SCENARIO.xml)")
    ap.add_argument("log", help="an `iwsim run --log` CSV")
    ap.add_argument("out", help="the PNG to write")
    iwversion.add_version(ap, "plot.py")
    args = ap.parse_args(argv[1:])
    argv = [argv[0], args.scenario, args.log, args.out]
    name, width, height, walls, obstacles, checkpoints = load_scenario(argv[1])
    robots = load_log(argv[2])
    fig, (ax, sp) = plt.subplots(2, 1, figsize=(11, 8), gridspec_kw={"height_ratios": [2, 1]})
    for w in walls:
        ax.add_patch(Polygon(w, closed=True, color="0.55"))
    for x0, y0, x1, y1 in obstacles:
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color="tab:red", alpha=0.8))
    for i, (x, y, r) in enumerate(checkpoints):
        ax.add_patch(Circle((x, y), r, fill=False, color="tab:green", lw=1.5))
        ax.annotate(f"checkpoint {i + 1}", (x, y + r), ha="center", va="bottom", fontsize=8)
    xs = [x for r in robots.values() for x in r["x"]] + [c[0] for c in checkpoints]
    ys = [y for r in robots.values() for y in r["y"]] + [c[1] for c in checkpoints]
    for rid, r in robots.items():
        ax.plot(r["x"], r["y"], lw=1.5, label=f"robot {rid}")
        sp.plot(r["t"], r["v"], lw=1.2, label=f"robot {rid}")
    pad = 2.0
    ax.set_xlim(max(0, min(xs) - pad), min(width, max(xs) + pad))
    ax.set_ylim(max(0, min(ys) - pad), min(height, max(ys) + pad))
    ax.set_aspect("equal")
    ax.set_title(f"{name}: trajectories")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper right", fontsize=8)
    sp.set_xlabel("time (s)")
    sp.set_ylabel("speed (m/s)")
    sp.set_title("speed over time")
    sp.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(argv[3], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
