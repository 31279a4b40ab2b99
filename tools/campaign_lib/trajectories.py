# SPDX-License-Identifier: MIT
"""The failing runs' trajectories over the map: one panel a run, with the map's walls, the run's
obstacles and checkpoints (from its scenario file), the path the chair drove (its --log trace),
where it ended, and the feasibility search's witness path when there is one."""
import csv
import json
import math
import xml.etree.ElementTree as ET


def _trace(path, robot):
    xs, ys = [], []
    with open(path) as f:
        for r in csv.DictReader(f):
            if int(r["robot"]) == robot:
                xs.append(float(r["x"])), ys.append(float(r["y"]))
    return xs, ys


def _witness(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["x"]) for r in rows], [float(r["y"]) for r in rows]


def plot(plt, rows, walls, name):
    from matplotlib.patches import Circle, Polygon, Rectangle
    cols = min(3, len(rows))
    lines = math.ceil(len(rows) / cols)
    fig, axes = plt.subplots(lines, cols, figsize=(6 * cols, 2.6 * lines), squeeze=False)
    for ax in axes.flat[len(rows):]:
        ax.axis("off")
    for ax, r in zip(axes.flat, rows):
        root = ET.parse(r["scenario"]).getroot()
        xs, ys = _trace(r["trace"], r["robot"])
        cps = [(float(c.get("X")), float(c.get("Y")), float(c.get("Radius", "0.5")))
               for c in root.findall("Checkpoint")]
        px = xs + [c[0] for c in cps]
        py = ys + [c[1] for c in cps]
        x0, x1, y0, y1 = min(px) - 1.5, max(px) + 1.5, min(py) - 1.2, max(py) + 1.2
        for w in walls:
            ax.add_patch(Polygon(w, closed=True, color="0.35"))
        for o in root.findall("Obstacle"):
            a, b, c, d = (float(o.get(k)) for k in ("X0", "Y0", "X1", "Y1"))
            ax.add_patch(Rectangle((min(a, c), min(b, d)), abs(c - a), abs(d - b), color="tab:orange"))
        for k, (cx, cy, cr) in enumerate(cps):
            ax.add_patch(Circle((cx, cy), cr, fill=False, color="tab:green"))
            ax.text(cx, cy, str(k + 1), ha="center", va="center", fontsize=7, color="tab:green")
        if r.get("witness"):
            wx, wy = _witness(r["witness"])
            ax.plot(wx, wy, "--", color="tab:green", lw=1, label="a way through (search)")
        ax.plot(xs, ys, color="tab:red", lw=1.2, label="driven")
        if xs:
            ax.plot(xs[-1], ys[-1], "x", color="tab:red")
        ax.set_xlim(x0, x1), ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        why = (r.get("reason") or r.get("error") or "")[:60]
        ax.set_title(f"run {r['run']}: {r.get('collisions')} collision(s); {why}", fontsize=8)
        ax.tick_params(labelsize=6)
    axes.flat[0].legend(fontsize=6, loc="upper left")
    fig.tight_layout()
    fig.savefig(name, dpi=80)
    plt.close(fig)
    return name


def map_walls(iwsim, map_path):
    """The map's walls as corner lists, from `iwsim map info --json`."""
    import subprocess
    p = subprocess.run([iwsim, "map", "info", map_path, "--json"], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        return None
    return [w["corners"] for w in json.loads(p.stdout).get("walls", [])]
