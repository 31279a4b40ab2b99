#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes a large lab for the crowd benchmarks (maps/generated/).

A square hall (200 m by default): square pillars on a 10 m lattice, long partition walls with
doorways every 50 m, and L-shaped (concave) alcoves, as many per area at every size (the same wall
density). Deterministic (its own seed), so the committed files are reproducible:
    tools/gen_world.py > maps/generated/crowd_world.xml
    tools/gen_world.py --size 640 > maps/generated/crowd_world_640.xml
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import random
import sys

import iwversion

def box(x0, y0, x1, y1, h=2.5):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)], h


def main(size):
    SIZE = float(size)
    lattice = int(SIZE // 10)      # pillars at 10 m
    bands = int(SIZE // 50)        # partitions at 50 m
    rnd = random.Random(20081)
    walls = []
    for i in range(1, lattice):
        for j in range(1, lattice):
            if (i + j) % 3 == 0:
                continue
            cx, cy = i * 10.0, j * 10.0
            walls.append(box(cx - 0.3, cy - 0.3, cx + 0.3, cy + 0.3))
    # Partitions: horizontal and vertical runs with 3 m doorways every 12 m.
    for k in range(1, bands):
        y = k * 50.0 + 5.0
        x = 2.0
        while x < SIZE - 2.0:
            run = min(9.0, SIZE - 2.0 - x)
            walls.append(box(x, y - 0.1, x + run, y + 0.1))
            x += run + 3.0
        x = k * 50.0 + 5.0
        y = 2.0
        while y < SIZE - 2.0:
            run = min(9.0, SIZE - 2.0 - y)
            if not any(abs(y + run / 2 - (m * 50.0 + 5.0)) < run / 2 + 0.5 for m in range(1, bands)):
                walls.append(box(x - 0.1, y, x + 0.1, y + run))
            y += run + 3.0
    # Concave L alcoves at random spots.
    for _ in range(round(60 * (SIZE / 200.0) ** 2)):
        x = rnd.uniform(5, SIZE - 10)
        y = rnd.uniform(5, SIZE - 10)
        a, b = rnd.uniform(2, 4), rnd.uniform(2, 4)
        t = 0.2
        walls.append(([(x, y), (x + a, y), (x + a, y + t), (x + t, y + t), (x + t, y + b),
                       (x, y + b)], 1.0))
    out = sys.stdout
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    name = "crowd_world" if size == 200 else f"crowd_world_{size}"
    out.write(f'<Lab Name="{name}" Width="{SIZE:g}" Height="{SIZE:g}">\n')
    for corners, h in walls:
        out.write(f'  <Wall Height="{h:g}">\n')
        for x, y in corners:
            out.write(f'    <Corner X="{x:.4f}" Y="{y:.4f}"/>\n')
        out.write('  </Wall>\n')
    out.write('</Lab>\n')


if __name__ == "__main__":
    ap = argparse.ArgumentParser(prog="gen_world.py", description=__doc__.split("\n\n")[0])
    def side(text):
        v = int(text)
        if not 100 <= v <= 2000:
            raise argparse.ArgumentTypeError(f"{v} is outside [100, 2000] m")
        return v
    ap.add_argument("--size", type=side, default=200, metavar="M", help="the hall's side, m (100-2000; default 200)")
    iwversion.add_version(ap, "gen_world.py")
    main(ap.parse_args().size)
