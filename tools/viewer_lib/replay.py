# SPDX-License-Identifier: MIT
"""Recorded runs for the viewer's timeline: an `iwsim run --log` CSV, or the bridge's LCM capture
(pose_t on IWSIM/<id>/POSE, motor_cmd_t on IWSIM/<id>/MOTORS, proximity_t on
IWSIM/<id>/PROXIMITY), with the scenario read by `iwsim scenario info --json` (the library's own
parser) for the map, checkpoints and robot bodies.

Files are hostile input: sizes and counts are bounded, every number checked; a bad line is an
error naming FILE:LINE (the replay is refused, nothing half-loaded is shown)."""
import csv
import json
import math
import os
import subprocess

MAX_FILE_BYTES = 1 << 30      # 1 GiB
MAX_ROWS = 2_000_000          # robot-steps in one replay (about 200 MB in the page at most)
MAX_ROBOTS = 10000
MAX_FIELD = 64                # characters in one CSV number


class ReplayError(ValueError):
    pass


def scenario_info(iwsim, path):
    """The scenario as `iwsim scenario info --json` gives it."""
    try:
        p = subprocess.run([iwsim, "scenario", "info", path, "--json"], capture_output=True, text=True,
                           timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise ReplayError("%s: cannot run %s: %s" % (path, iwsim, e)) from None
    if p.returncode != 0:
        raise ReplayError(p.stderr.strip() or "%s: iwsim scenario info failed" % path)
    return json.loads(p.stdout)


def _num(text, where, lo=-1e12, hi=1e12):
    if len(text) > MAX_FIELD:
        raise ReplayError("%s: a number of %d characters" % (where, len(text)))
    try:
        v = float(text)
    except ValueError:
        raise ReplayError("%s: %r is not a number" % (where, text[:40])) from None
    if not math.isfinite(v) or v < lo or v > hi:
        raise ReplayError("%s: %r is outside [%g, %g]" % (where, text, lo, hi))
    return v


def _check_size(path):
    try:
        size = os.path.getsize(path)
    except OSError as e:
        raise ReplayError("%s: %s" % (path, e.strerror)) from None
    if size > MAX_FILE_BYTES:
        raise ReplayError("%s: %d bytes, more than %d" % (path, size, MAX_FILE_BYTES))


REQUIRED = ("t", "robot", "x", "y", "dir_deg")


def load_csv(path):
    """Frames from an `iwsim run --log` CSV: [[t, [row, ...]], ...] in time order, each row
    [id, x, y, dir_deg, v, motor_left, motor_right, collision, collisions, values, distances]
    (values and distances: per sensor, None where the log has no reading)."""
    _check_size(path)
    try:
        return _load_csv(path)
    except csv.Error as e:  # a NUL byte, a field beyond csv's limit, a broken quote
        raise ReplayError("%s: not a CSV file (%s)" % (path, e)) from None
    except UnicodeDecodeError:
        raise ReplayError("%s: not text" % path) from None


def _load_csv(path):
    frames, rows = [], 0
    with open(path, newline="", errors="replace") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise ReplayError("%s: empty" % path) from None
        missing = [c for c in REQUIRED if c not in header]
        if missing:
            raise ReplayError("%s:1: not an iwsim run --log CSV (no column %s)" % (path, ", ".join(missing)))
        col = {name: i for i, name in enumerate(header)}
        sensors = sorted({int(h[1:].split("_")[0]) for h in header
                          if h.startswith("s") and h.endswith("_value") and h[1:].split("_")[0].isdigit()})
        if len(sensors) > 64:
            raise ReplayError("%s:1: %d sensor columns, more than 64" % (path, len(sensors)))
        opt = lambda row, name, where: _num(row[col[name]], where) if name in col and row[col[name]] != "" else 0.0
        last_t = -math.inf
        for row in reader:
            where = "%s:%d" % (path, reader.line_num)
            if len(row) != len(header):
                raise ReplayError("%s: %d fields, the header has %d" % (where, len(row), len(header)))
            rows += 1
            if rows > MAX_ROWS:
                raise ReplayError("%s: more than %d rows" % (where, MAX_ROWS))
            t = _num(row[col["t"]], where, 0, 1e9)
            if t < last_t:
                raise ReplayError("%s: time %g goes back (after %g)" % (where, t, last_t))
            rid = int(_num(row[col["robot"]], where, 1, 2**31 - 1))
            values, dists = [], []
            for k in sensors:
                v, d = row[col["s%d_value" % k]], row[col.get("s%d_distance" % k, col["s%d_value" % k])]
                values.append(_num(v, where) if v != "" else None)
                dists.append(_num(d, where) if d != "" else None)
            rec = [rid, _num(row[col["x"]], where, -1e7, 1e7), _num(row[col["y"]], where, -1e7, 1e7),
                   _num(row[col["dir_deg"]], where, -1e6, 1e6), opt(row, "v", where),
                   opt(row, "motor_left", where), opt(row, "motor_right", where),
                   bool(opt(row, "collision", where)), int(opt(row, "collisions", where)), values, dists]
            if t != last_t:
                frames.append([t, []])
                last_t = t
            if len(frames[-1][1]) >= MAX_ROBOTS:
                raise ReplayError("%s: more than %d robots at t=%g" % (where, MAX_ROBOTS, t))
            frames[-1][1].append(rec)
    if not frames:
        raise ReplayError("%s: no rows" % path)
    return {"frames": frames, "sensor_ids": sensors, "source": "csv"}


def load_lcm(path):
    """Frames from the bridge's LCM capture: poses (and the motors and proximity sent with them)
    by simulation time. Messages that do not decode are counted, not fatal."""
    _check_size(path)
    import lcm
    import iwsim as types  # generated at build time (build/lcmgen/python, named by a .pth file)
    by_time, bad, motors, prox = {}, 0, {}, {}
    try:
        log = lcm.EventLog(path, "r")
    except (IOError, OSError) as e:
        raise ReplayError("%s: not an LCM log (%s)" % (path, e)) from None
    rows = 0
    for ev in log:
        parts = ev.channel.split("/")
        if len(parts) != 3 or parts[0] != "IWSIM":
            continue
        try:
            if parts[2] == "POSE":
                m = types.pose_t.decode(ev.data)
                if not all(math.isfinite(v) and abs(v) <= 1e7 for v in (m.x, m.y, m.dir, m.v)) or m.robot < 1:
                    bad += 1
                    continue
                rows += 1
                if rows > MAX_ROWS:
                    raise ReplayError("%s: more than %d poses" % (path, MAX_ROWS))
                ml, mr = motors.get(m.robot, (0.0, 0.0))
                values = prox.get(m.robot, [])
                by_time.setdefault(m.utime, {})[m.robot] = [
                    m.robot, m.x, m.y, math.degrees(m.dir), m.v, ml, mr, bool(m.collision), m.collisions,
                    values, list(values)]  # the board reports what it measured: value and distance alike
            elif parts[2] == "MOTORS":
                m = types.motor_cmd_t.decode(ev.data)
                if math.isfinite(m.left) and math.isfinite(m.right):
                    motors[m.robot] = (max(-1, min(1, m.left)) * 0.15, max(-1, min(1, m.right)) * 0.15)
            elif parts[2] == "PROXIMITY":
                m = types.proximity_t.decode(ev.data)
                if 0 <= m.count <= 64:
                    prox[m.robot] = [m.value[k] / 1000.0 if m.kind[k] == 0 and m.status[k] == 0 else None
                                     for k in range(m.count)]
        except ReplayError:
            raise
        except Exception:  # a message that does not decode as its channel's type
            bad += 1
    frames = [[t / 1e6, sorted(rs.values())] for t, rs in sorted(by_time.items())]
    if not frames:
        raise ReplayError("%s: no IWSIM/<id>/POSE messages" % path)
    n = max((len(r[9]) for _, rs in frames for r in rs), default=0)
    return {"frames": frames, "sensor_ids": list(range(n)), "source": "lcm", "undecodable": bad}


def load(log_path, scenario_path, iwsim):
    """The replay as the page takes it: the scenario's description and the frames."""
    info = scenario_info(iwsim, scenario_path)
    try:
        with open(log_path, "rb") as f:
            magic = f.read(4)
    except OSError as e:
        raise ReplayError("%s: %s" % (log_path, e.strerror)) from None
    lcm_sync = b"\xed\xa1\xda\x01"  # the first bytes of every LCM log event
    data = load_lcm(log_path) if magic == lcm_sync else load_csv(log_path)
    data["scenario"] = info
    data["log"] = os.path.basename(log_path)
    return data
