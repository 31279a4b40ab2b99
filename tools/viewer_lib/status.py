# SPDX-License-Identifier: MIT
"""What iwsimd sends a viewer, read as hostile input: the Lab, the Grid and the per-cycle Robot
status (with iwsim's detailed children when the viewer asked for them). Every number is checked
finite and within bounds, every count bounded; anything else raises BadMessage with what is wrong.
The results are plain dicts, ready to go to the page as JSON."""
import math
import xml.etree.ElementTree as ET

MAX_DATAGRAM = 65536
MAX_WALLS = 100000          # a generated 200 m world has a few thousand
MAX_CORNERS = 4096          # per wall
MAX_SENSORS = 64            # per robot (the library's IWS_MAX_SENSORS is 16)
MAX_COORD = 1e7             # m: iwsimd refuses poses beyond it
MAX_SIZE = 1000.0           # m: IWS_MAX_BODY_SIZE
MAX_NAME = 64


class BadMessage(ValueError):
    pass


def parse_xml(data, what):
    """The root element of a datagram (its trailing NUL stripped). No DTD: an entity is never
    expanded, however the datagram was made."""
    if len(data) > MAX_DATAGRAM:
        raise BadMessage("%s: %d bytes, more than %d" % (what, len(data), MAX_DATAGRAM))
    data = data.rstrip(b"\0")
    if b"<!" in data:
        raise BadMessage("%s: a DOCTYPE or ENTITY declaration is not accepted" % what)
    try:
        return ET.fromstring(data)
    except ET.ParseError as e:
        raise BadMessage("%s: not XML (%s)" % (what, e)) from None


def number(el, name, lo, hi, default=None):
    text = el.get(name)
    if text is None:
        if default is not None:
            return default
        raise BadMessage("<%s> has no %s" % (el.tag, name))
    try:
        v = float(text)
    except ValueError:
        raise BadMessage("<%s %s=%r>: not a number" % (el.tag, name, text[:40])) from None
    if not math.isfinite(v) or v < lo or v > hi:
        raise BadMessage("<%s %s=%r>: outside [%g, %g]" % (el.tag, name, text[:40], lo, hi))
    return v


def integer(el, name, lo, hi, default=None):
    v = number(el, name, lo, hi, default)
    if v != int(v):
        raise BadMessage("<%s %s=%r>: not a whole number" % (el.tag, name, el.get(name)))
    return int(v)


def name_of(el, attr="Name"):
    n = el.get(attr, "")
    return n[:MAX_NAME]


def lab(root):
    """{"name", "width", "height", "walls": [{"height", "corners": [[x, y], ...]}], "beacons",
    "targets"} from a <Lab>."""
    if root.tag != "Lab":
        raise BadMessage("expected <Lab>, got <%s>" % root.tag)
    out = {"name": name_of(root), "width": number(root, "Width", 0, MAX_COORD),
           "height": number(root, "Height", 0, MAX_COORD), "walls": [], "beacons": [], "targets": []}
    for el in root:
        if el.tag == "Wall":
            if len(out["walls"]) >= MAX_WALLS:
                raise BadMessage("<Lab>: more than %d walls" % MAX_WALLS)
            corners = [c for c in el if c.tag == "Corner"]
            if len(corners) < 3 or len(corners) > MAX_CORNERS:
                raise BadMessage("<Wall>: %d corners (3 to %d)" % (len(corners), MAX_CORNERS))
            out["walls"].append({
                "height": number(el, "Height", 0, MAX_SIZE, 1.0),
                "corners": [[number(c, "X", -MAX_COORD, MAX_COORD), number(c, "Y", -MAX_COORD, MAX_COORD)]
                            for c in corners]})
        elif el.tag == "Beacon":
            out["beacons"].append({"x": number(el, "X", -MAX_COORD, MAX_COORD),
                                   "y": number(el, "Y", -MAX_COORD, MAX_COORD),
                                   "height": number(el, "Height", 0, MAX_SIZE, 0.0)})
        elif el.tag == "Target":
            out["targets"].append({"x": number(el, "X", -MAX_COORD, MAX_COORD),
                                   "y": number(el, "Y", -MAX_COORD, MAX_COORD),
                                   "radius": number(el, "Radius", 0, MAX_SIZE, 0.0)})
    return out


def grid(root):
    """[{"x", "y", "dir"}] from a <Grid> (degrees)."""
    if root.tag != "Grid":
        raise BadMessage("expected <Grid>, got <%s>" % root.tag)
    out = []
    for el in root:
        if el.tag == "Position" and len(out) < 65536:
            out.append({"x": number(el, "X", -MAX_COORD, MAX_COORD), "y": number(el, "Y", -MAX_COORD, MAX_COORD),
                        "dir": number(el, "Dir", -1e6, 1e6, 0.0)})
    return out


TYPES = ("Simulated", "Real", "Door")


def robot(root):
    """A viewer's per-cycle <Robot> status as a dict: id, name, type, shape, width, height, com,
    time (cycles), x, y, dir (degrees), collision, collisions, state, score; with the detailed
    children also v, omega, path, motors {in_left, in_right, left, right} and sensors
    [{id, x, y, angle, cone, max_range, value, distance, status}]. An unknown Type is kept as
    "Unknown" and drawn as a plain body (the page says so)."""
    if root.tag != "Robot":
        raise BadMessage("expected <Robot>, got <%s>" % root.tag)
    pos = root.find("Position")
    if pos is None:
        raise BadMessage("<Robot Id=%r> has no <Position>" % root.get("Id"))
    t = root.get("Type", "Simulated")
    r = {
        "id": integer(root, "Id", 1, 2**31 - 1),
        "name": name_of(root),
        "type": t if t in TYPES else "Unknown",
        "declared_type": t[:MAX_NAME],
        "width": number(root, "Width", 1e-6, MAX_SIZE, 1.0),
        "height": number(root, "Height", 1e-6, MAX_SIZE, 1.0),
        "com": number(root, "CenterOfMovement", 0, 1, 0.5),
        "time": integer(root, "Time", 0, 2**53, 0),
        "x": number(pos, "X", -MAX_COORD, MAX_COORD),
        "y": number(pos, "Y", -MAX_COORD, MAX_COORD),
        "dir": number(pos, "Dir", -1e6, 1e6, 0.0),
        "collision": root.get("Collision") == "True",
        "collisions": integer(root, "Collisions", 0, 2**53, 0),
        "state": root.get("State", "")[:MAX_NAME],
        "score": integer(root, "Score", -2**53, 2**53, 0),
        "shape": "Rectangle",
    }
    motion = root.find("Motion")
    if motion is not None:
        r["v"] = number(motion, "V", -1e4, 1e4, 0.0)
        r["omega"] = number(motion, "Omega", -1e6, 1e6, 0.0)
        r["path"] = number(motion, "Path", 0, 1e12, 0.0)
        r["shape"] = "Disc" if motion.get("Shape") == "Disc" else "Rectangle"
    motors = root.find("Motors")
    if motors is not None:
        r["motors"] = {k: number(motors, a, -1, 1, 0.0)
                       for k, a in (("in_left", "InLeft"), ("in_right", "InRight"), ("left", "Left"), ("right", "Right"))}
    sensors = root.findall("IRSensor")
    if len(sensors) > MAX_SENSORS:
        raise BadMessage("<Robot Id=%r>: %d sensors, more than %d" % (root.get("Id"), len(sensors), MAX_SENSORS))
    if sensors:
        r["sensors"] = [{
            "id": integer(s, "Id", 0, 2**31 - 1),
            "x": number(s, "X", -MAX_SIZE, MAX_SIZE, 0.0), "y": number(s, "Y", -MAX_SIZE, MAX_SIZE, 0.0),
            "angle": number(s, "Angle", -1e6, 1e6, 0.0), "cone": number(s, "Cone", 0, 360, 60.0),
            "max_range": number(s, "MaxRange", 0, 1e4, 0.0),
            "value": number(s, "Value", -1e12, 1e12, 0.0),
            "distance": number(s, "Distance", -1, 1e12, -1.0),
            "status": integer(s, "Status", 0, 16, 0)} for s in sensors]
    return r
