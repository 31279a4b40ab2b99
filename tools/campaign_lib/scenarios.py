# SPDX-License-Identifier: MIT
"""A run's scenario file: the base scenario with the run's seed and varied values applied, written
with ElementTree (which escapes), numbers in their shortest exact form."""
import os
import xml.etree.ElementTree as ET

FAULT_ATTRS = {"kind": "Kind", "robot": "Robot", "channel": "Channel", "wheel": "Wheel",
               "value": "Value", "from": "From", "to": "To"}


class VariantError(ValueError):
    pass


def _num(v):
    return repr(float(v)) if v != int(v) or abs(v) >= 1e15 else str(int(v))


def _add(el, attr, d):
    if el.get(attr) is not None:
        el.set(attr, _num(float(el.get(attr)) + d))


def _robot(root, robot):
    for r in root.findall("Robot"):
        if int(r.get("Id", "0") or 0) == robot:
            return r
    robots = root.findall("Robot")
    if robot == 1 and robots and not robots[0].get("Id"):
        return robots[0]
    raise VariantError(f"the base scenario has no robot {robot}")


def build(base_path, robot, seed, values):
    """The scenario's XML text (bytes)."""
    tree = ET.parse(base_path)
    root = tree.getroot()
    root.set("Map", os.path.join(os.path.dirname(os.path.abspath(base_path)), root.get("Map", "")))
    root.set("Seed", str(seed))
    obstacles = root.findall("Obstacle")
    chair = _robot(root, robot)
    shift = 0.0
    for key, v in values.items():
        parts = key.split(".")
        if parts[0] == "obstacle":
            n = int(parts[1])
            if n > len(obstacles):
                raise VariantError(f"{key}: the base scenario has {len(obstacles)} obstacles")
            o = obstacles[n - 1]
            if parts[2] == "dx":
                _add(o, "X0", v), _add(o, "X1", v)
            elif parts[2] == "dy":
                _add(o, "Y0", v), _add(o, "Y1", v)
            else:  # scale about the centre
                if not v > 0:
                    raise VariantError(f"{key}: a scale must be > 0")
                for a, b in (("X0", "X1"), ("Y0", "Y1")):
                    lo, hi = float(o.get(a)), float(o.get(b))
                    c, h = (lo + hi) / 2, (hi - lo) / 2 * v
                    o.set(a, _num(c - h)), o.set(b, _num(c + h))
        elif parts[0] == "start":
            attr = {"dx": "X", "dy": "Y", "dir_deg": "DIR"}[parts[1]]
            if chair.get(attr) is None and attr == "DIR":
                chair.set("DIR", "0")
            _add(chair, attr, v)
        elif parts[0] == "chair":
            chair.set(parts[1], _num(v))
        elif parts[0] == "param":
            for p in chair.findall("Param"):
                if p.get("Name") == parts[1]:
                    chair.remove(p)
            ET.SubElement(chair, "Param", {"Name": parts[1], "Value": _num(v)})
        elif parts[0] == "fault":
            if v:
                attrs = {}
                for item in v.split(","):
                    k, _, val = item.partition("=")
                    if k not in FAULT_ATTRS:
                        raise VariantError(f"fault {v!r}: unknown key {k!r}")
                    attrs[FAULT_ATTRS[k]] = val
                ET.SubElement(root, "Fault", attrs)
        elif parts[0] == "course":
            shift = v
    if shift:  # everything that makes the course, along x
        for o in obstacles:
            _add(o, "X0", shift), _add(o, "X1", shift)
        for c in root.findall("Checkpoint"):
            _add(c, "X", shift)
        for r in root.findall("Robot"):
            _add(r, "X", shift)
            for w in r.findall("Waypoint"):
                _add(w, "X", shift)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True)
