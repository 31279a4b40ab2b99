# SPDX-License-Identifier: MIT
"""A run's scenario file: the base scenario with the run's seed and varied values applied (and its
random boxes added), written with ElementTree (which escapes), numbers in their shortest exact
form."""
import os
import xml.etree.ElementTree as ET

from . import boxes as boxmod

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


def map_path(base_path):
    """The map a scenario names, as a path."""
    root = ET.parse(base_path).getroot()
    return os.path.join(os.path.dirname(os.path.abspath(base_path)), root.get("Map", ""))


def _reverse(root, chair):
    """The course driven the other way: checkpoints in reverse order, the chair starting where its
    route ended (its last waypoint, else the last checkpoint) and turned round, the route back."""
    cps = root.findall("Checkpoint")
    if not cps:
        raise VariantError("course.reverse: the base scenario has no checkpoints")
    slots = [list(root).index(c) for c in cps]
    for c in cps:
        root.remove(c)
    for at, c in zip(slots, reversed(cps)):
        root.insert(at, c)
    wps = chair.findall("Waypoint")
    route = [(chair.get("X"), chair.get("Y"))] + [(w.get("X"), w.get("Y")) for w in wps]
    if not wps:
        route.append((cps[-1].get("X"), cps[-1].get("Y")))
    route.reverse()
    chair.set("X", route[0][0]), chair.set("Y", route[0][1])
    d = float(chair.get("DIR", "0")) + 180.0
    chair.set("DIR", _num(d - 360.0 if d > 180.0 else d))
    for w, (x, y) in zip(wps, route[1:]):
        w.set("X", x), w.set("Y", y)


def _add_boxes(root, chair, spec, stream):
    if spec["replace_obstacles"]:
        for o in root.findall("Obstacle"):
            root.remove(o)
    cps = root.findall("Checkpoint")
    if len(cps) < 2:
        raise VariantError("[boxes]: the scenario needs a first and a last checkpoint")
    try:
        drawn = boxmod.draw(spec, stream, float(cps[0].get("X")), float(cps[-1].get("X")),
                            float(chair.get("Height", "1")))
    except boxmod.BoxError as e:
        raise VariantError(f"[boxes]: {e}") from None
    at = list(root).index(cps[0])
    for k, (x0, y0, x1, y1) in enumerate(drawn):
        el = ET.Element("Obstacle", {"Name": f"box{k + 1}", "X0": _num(x0), "Y0": _num(y0), "X1": _num(x1),
                                     "Y1": _num(y1), "Height": _num(spec["height"])})
        root.insert(at + k, el)
    return drawn


def build(base_path, robot, seed, values, boxes=None, box_stream=None):
    """(the scenario's XML text (bytes), the boxes added [(x0, y0, x1, y1)]). Applied in this
    order: obstacles moved, the start, chair, firmware parameters, faults, NoiseScale; then the
    course shifted, then reversed; then the boxes (between the checkpoints as driven)."""
    tree = ET.parse(base_path)
    root = tree.getroot()
    root.set("Map", os.path.join(os.path.dirname(os.path.abspath(base_path)), root.get("Map", "")))
    root.set("Seed", str(seed))
    obstacles = root.findall("Obstacle")
    chair = _robot(root, robot)
    shift, reverse = 0.0, False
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
        elif key == "course.shift":
            shift = v
        elif key == "course.reverse":
            reverse = v == 1
        elif key == "noise.scale":
            if not 0 <= v <= 1000:
                raise VariantError(f"noise.scale {v}: must be in [0, 1000]")
            root.set("NoiseScale", _num(v))
    if shift:  # everything that makes the course, along x
        for o in obstacles:
            _add(o, "X0", shift), _add(o, "X1", shift)
        for c in root.findall("Checkpoint"):
            _add(c, "X", shift)
        for r in root.findall("Robot"):
            _add(r, "X", shift)
            for w in r.findall("Waypoint"):
                _add(w, "X", shift)
    if reverse:
        _reverse(root, chair)
    drawn = _add_boxes(root, chair, boxes, box_stream) if boxes else []
    return ET.tostring(root, encoding="utf-8", xml_declaration=True), drawn
