#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes maps/generated/crowd_world.xml: a large lab for the crowd benchmarks.

A 200 m x 200 m hall: square pillars on a 10 m lattice, long partition walls with doorways, and
L-shaped (concave) alcoves. Deterministic (its own seed), so the committed file is reproducible:
    tools/gen_world.py > maps/generated/crowd_world.xml
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import random
import sys

import iwversion

SIZE = 200.0


def box(x0, y0, x1, y1, h=2.5):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)], h


def main():
    rnd = random.Random(20081)
    walls = []
    for i in range(1, 20):
        for j in range(1, 20):
            if (i + j) % 3 == 0:
                continue
            cx, cy = i * 10.0, j * 10.0
            walls.append(box(cx - 0.3, cy - 0.3, cx + 0.3, cy + 0.3))
    # Partitions: horizontal and vertical runs with 3 m doorways every 12 m.
    for k in range(1, 4):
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
            if not any(abs(y + run / 2 - (m * 50.0 + 5.0)) < run / 2 + 0.5 for m in range(1, 4)):
                walls.append(box(x - 0.1, y, x + 0.1, y + run))
            y += run + 3.0
    # Concave L alcoves at random spots.
    for _ in range(60):
        x = rnd.uniform(5, SIZE - 10)
        y = rnd.uniform(5, SIZE - 10)
        a, b = rnd.uniform(2, 4), rnd.uniform(2, 4)
        t = 0.2
        walls.append(([(x, y), (x + a, y), (x + a, y + t), (x + t, y + t), (x + t, y + b),
                       (x, y + b)], 1.0))
    out = sys.stdout
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    out.write(f'<Lab Name="crowd_world" Width="{SIZE:g}" Height="{SIZE:g}">\n')
    for corners, h in walls:
        out.write(f'  <Wall Height="{h:g}">\n')
        for x, y in corners:
            out.write(f'    <Corner X="{x:.4f}" Y="{y:.4f}"/>\n')
        out.write('  </Wall>\n')
    out.write('</Lab>\n')


if __name__ == "__main__":
    ap = argparse.ArgumentParser(prog="gen_world.py", description=__doc__.split("\n\n")[0])
    iwversion.add_version(ap, "gen_world.py")
    ap.parse_args()
    main()
