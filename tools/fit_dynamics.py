#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Recovers a chair's MaxSpeed and AccelerationCurve from a full-power run from rest (the
thesis's 7.2 dynamic test), and prints the 10-90% rise time.

    tools/fit_dynamics.py LOG [--robot ID]

LOG is an `iwsim run --log` CSV or a seed Annex C log (`V=[` ... `]`). Speed is taken from
successive positions (as from 100 ms odometry); the model is the motor filter of eq 4.4 under a
step input, v_n = MaxSpeed * (1 - c^n). The curve c is found by golden-section search on the
least-squares error, MaxSpeed in closed form for each c.
"""
import project_env  # noqa: F401  (first: the project's venv, whatever python3 started this)
import argparse
import csv
import math
import sys

import iwversion


def read_positions(path, robot):
    with open(path) as f:
        text = f.read()
    if text.lstrip().startswith("V=["):
        rows = []
        for line in text.splitlines():
            line = line.strip()
            if not line or line in ("V=[", "]"):
                continue
            cols = line.split(",")
            rows.append((float(cols[0]), float(cols[8]), float(cols[9])))
        return rows
    rows = []
    for row in csv.DictReader(text.splitlines()):
        if robot is None or int(row["robot"]) == robot:
            rows.append((float(row["t"]), float(row["x"]), float(row["y"])))
    return rows


def speeds(rows):
    """(n, v) for each interval after the start, n counted in steps from the first row."""
    out = []
    dt = rows[1][0] - rows[0][0]
    for i in range(1, len(rows)):
        (t0, x0, y0), (t1, x1, y1) = rows[i - 1], rows[i]
        out.append((round((t1 - rows[0][0]) / dt), math.hypot(x1 - x0, y1 - y0) / (t1 - t0)))
    return dt, out


def fit(samples):
    def vmax_for(c):
        basis = [1 - c ** n for n, _ in samples]
        num = sum(b * v for b, (_, v) in zip(basis, samples))
        den = sum(b * b for b in basis)
        return num / den, sum((v - num / den * b) ** 2 for b, (_, v) in zip(basis, samples))

    lo, hi = 0.0, 0.999
    g = (math.sqrt(5) - 1) / 2
    a, b = hi - g * (hi - lo), lo + g * (hi - lo)
    for _ in range(200):
        if vmax_for(a)[1] < vmax_for(b)[1]:
            hi = b
        else:
            lo = a
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
    c = (lo + hi) / 2
    return vmax_for(c)[0], c


def rise_time(samples, vmax, dt):
    """10-90% of vmax, by linear interpolation between the samples, s."""
    def crossing(level):
        prev_n, prev_v = 0, 0.0
        for n, v in samples:
            if v >= level:
                return dt * (prev_n + (level - prev_v) / (v - prev_v) * (n - prev_n))
            prev_n, prev_v = n, v
        return float("nan")
    return crossing(0.9 * vmax) - crossing(0.1 * vmax)


def main(argv):
    ap = argparse.ArgumentParser(prog="fit_dynamics.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("log", help="an `iwsim run --log` CSV or a seed Annex C log")
    ap.add_argument("--robot", type=int, help="the robot id in a CSV log (default: the first)")
    iwversion.add_version(ap, "fit_dynamics.py")
    parsed = ap.parse_args(argv[1:])
    args, robot = [parsed.log], parsed.robot
    rows = read_positions(args[0], robot)
    if len(rows) < 5:
        sys.stderr.write(f"{args[0]}: too few samples ({len(rows)})\n")
        return 1
    dt, samples = speeds(rows)
    # The model is a step from rest: a log without one has nothing to fit (it used to print a fit
    # of 0 for a chair that never moved).
    fastest = max(v for _, v in samples)
    if not fastest > 1e-6:
        sys.stderr.write(f"{args[0]}: the chair never moves: no step input to fit\n")
        return 1
    if samples[0][1] > 0.5 * fastest:
        sys.stderr.write(f"{args[0]}: the run does not start from rest (its first speed is "
                         f"{samples[0][1]:.3f} of at most {fastest:.3f} m/s): no step input to fit\n")
        return 1
    vmax, curve = fit(samples)
    print(f"MaxSpeed {vmax:.4f} m/s  AccelerationCurve {curve:.4f}  "
          f"rise time (10-90%) {rise_time(samples, vmax, dt):.3f} s  ({len(samples)} samples, dt {dt:.3f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
