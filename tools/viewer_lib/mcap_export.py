# SPDX-License-Identifier: MIT
"""A recorded run (replay.load: an `iwsim run --log` CSV or a bridge capture) as MCAP with
Foxglove's well-known schemas, for Foxglove and the other MCAP viewers:

- /map            foxglove.SceneUpdate once: the walls extruded to their Height, the lab's floor
                  outline, the checkpoints (frame "world", z up, metres)
- /robots         foxglove.SceneUpdate per logged step: each robot's body as a cube of its
                  Width x Height (1 m tall; a disc as a cylinder) at its true place, with its name
- /robot/N/pose   foxglove.PoseInFrame: the centre of movement, heading as a rotation about z
- /robot/N/sensors  JSON {"t", "s<id>": value, "d<id>": distance (m, -1 none)}: plot them
- /robot/N/motors   JSON {"t", "left", "right", "v", "collisions"}

Log times are the simulation's (t seconds as nanoseconds), so the same log gives the same file's
messages."""
import math

import foxglove
from foxglove.channels import PoseInFrameChannel, SceneUpdateChannel
from foxglove.messages import (Color, CubePrimitive, CylinderPrimitive, LinePrimitive, LinePrimitiveLineType,
                               Point3, Pose, PoseInFrame, Quaternion, SceneEntity, SceneUpdate, TextPrimitive,
                               Timestamp, TriangleListPrimitive, Vector3)

WORLD = "world"


def _stamp(t):
    ns = int(round(t * 1e9))
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000), ns


def _yaw(a):
    return Quaternion(x=0.0, y=0.0, z=math.sin(a / 2), w=math.cos(a / 2))


def _triangulate(pts):
    """Ear clipping of a simple polygon (either winding): index triples."""
    area = sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts)))
    idx = list(range(len(pts))) if area > 0 else list(range(len(pts)))[::-1]
    out, guard = [], 0
    cross = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    while len(idx) > 3 and guard < 10 * len(pts):
        guard += 1
        for k in range(len(idx)):
            i, j, l = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            a, b, c = pts[i], pts[j], pts[l]
            if cross(a, b, c) <= 0:
                continue
            if any(cross(a, b, pts[m]) >= 0 and cross(b, c, pts[m]) >= 0 and cross(c, a, pts[m]) >= 0
                   for m in idx if m not in (i, j, l)):
                continue
            out.append((i, j, l))
            del idx[k]
            break
        else:
            break  # degenerate: what is left is not drawn
    if len(idx) == 3:
        out.append(tuple(idx))
    return out


def wall_triangles(wall):
    pts, h = wall["corners"], wall["height"]
    tris = []
    for k in range(len(pts)):
        (x0, y0), (x1, y1) = pts[k], pts[(k + 1) % len(pts)]
        tris += [(x0, y0, 0), (x1, y1, 0), (x1, y1, h), (x0, y0, 0), (x1, y1, h), (x0, y0, h)]
    for i, j, l in _triangulate(pts):
        tris += [(pts[i][0], pts[i][1], h), (pts[j][0], pts[j][1], h), (pts[l][0], pts[l][1], h)]
    return [Point3(x=float(x), y=float(y), z=float(z)) for x, y, z in tris]


def map_update(scenario):
    lab = scenario["map"]
    stamp, _ = _stamp(0.0)
    grey = Color(r=0.44, g=0.44, b=0.5, a=1.0)
    walls = SceneEntity(timestamp=stamp, frame_id=WORLD, id="walls",
                        triangles=[TriangleListPrimitive(pose=Pose(position=Vector3(x=0, y=0, z=0), orientation=_yaw(0)),
                                                         points=wall_triangles(w), color=grey) for w in lab["walls"]])
    w, h = lab["width"], lab["height"]
    outline = [Point3(x=x, y=y, z=0.0) for x, y in ((0, 0), (w, 0), (w, h), (0, h), (0, 0))]
    floor = SceneEntity(timestamp=stamp, frame_id=WORLD, id="lab",
                        lines=[LinePrimitive(type=LinePrimitiveLineType.LineStrip, thickness=0.05, scale_invariant=False,
                                             points=outline, color=Color(r=0.2, g=0.2, b=0.2, a=1.0))])
    green = Color(r=0.1, g=0.63, b=0.35, a=0.5)
    checkpoints = SceneEntity(timestamp=stamp, frame_id=WORLD, id="checkpoints",
                              cylinders=[CylinderPrimitive(pose=Pose(position=Vector3(x=c["x"], y=c["y"], z=0.01), orientation=_yaw(0)),
                                                           size=Vector3(x=2 * c["radius"], y=2 * c["radius"], z=0.02),
                                                           bottom_scale=1.0, top_scale=1.0, color=green)
                                         for c in scenario.get("checkpoints", [])],
                              texts=[TextPrimitive(pose=Pose(position=Vector3(x=c["x"], y=c["y"], z=0.3), orientation=_yaw(0)),
                                                   billboard=True, font_size=14, scale_invariant=True,
                                                   color=Color(r=0.1, g=0.5, b=0.3, a=1), text="checkpoint %d" % (i + 1))
                                     for i, c in enumerate(scenario.get("checkpoints", []))])
    return SceneUpdate(entities=[walls, floor, checkpoints])


def write(data, path):
    """Writes the replay `data` (replay.load) to `path`; returns the number of messages."""
    defs = {r["id"]: r for r in data["scenario"]["robots"]}
    sensor_ids = data["sensor_ids"]
    n = 0
    with foxglove.open_mcap(path, allow_overwrite=True):
        scene_map = SceneUpdateChannel("/map")
        robots = SceneUpdateChannel("/robots")
        poses, sensors, motors = {}, {}, {}
        scene_map.log(map_update(data["scenario"]), log_time=0)
        n += 1
        blue = Color(r=0.18, g=0.49, b=0.88, a=1.0)
        red = Color(r=0.88, g=0.13, b=0.13, a=1.0)
        for t, rows in data["frames"]:
            stamp, ns = _stamp(t)
            entities = []
            for rid, x, y, dir_deg, v, ml, mr, collision, collisions, values, dists in rows:
                d = defs.get(rid, {"name": "#%d" % rid, "width": 1.0, "height": 1.0, "com": 0.5, "shape": "Rectangle"})
                a = math.radians(dir_deg)
                off = (d["com"] - 0.5) * d["width"]  # the body's centre is ahead of the centre of movement
                centre = Vector3(x=x + math.cos(a) * off, y=y + math.sin(a) * off, z=0.5)
                body = dict(pose=Pose(position=centre, orientation=_yaw(a)),
                            size=Vector3(x=d["width"], y=d["height"] if d["shape"] != "Disc" else d["width"], z=1.0),
                            color=red if collision else blue)
                entities.append(SceneEntity(
                    timestamp=stamp, frame_id=WORLD, id="robot/%d" % rid,
                    cubes=[CubePrimitive(**body)] if d["shape"] != "Disc" else [],
                    cylinders=[CylinderPrimitive(bottom_scale=1.0, top_scale=1.0, **body)] if d["shape"] == "Disc" else [],
                    texts=[TextPrimitive(pose=Pose(position=Vector3(x=x, y=y, z=1.3), orientation=_yaw(0)), billboard=True,
                                         font_size=14, scale_invariant=True, color=Color(r=1, g=1, b=1, a=1), text=d["name"])]))
                if rid not in poses:
                    poses[rid] = PoseInFrameChannel("/robot/%d/pose" % rid)
                    props = {"t": {"type": "number"}}
                    for k in sensor_ids:
                        props["s%d" % k] = {"type": ["number", "null"]}
                        props["d%d" % k] = {"type": "number"}
                    sensors[rid] = foxglove.Channel("/robot/%d/sensors" % rid, message_encoding="json",
                                                    schema={"type": "object", "properties": props})
                    motors[rid] = foxglove.Channel("/robot/%d/motors" % rid, message_encoding="json", schema={
                        "type": "object", "properties": {k: {"type": "number"} for k in ("t", "left", "right", "v", "collisions")}})
                poses[rid].log(PoseInFrame(timestamp=stamp, frame_id=WORLD,
                                           pose=Pose(position=Vector3(x=x, y=y, z=0.0), orientation=_yaw(a))), log_time=ns)
                reading = {"t": t}
                for k, val, dist in zip(sensor_ids, values, dists):
                    reading["s%d" % k] = val
                    reading["d%d" % k] = -1.0 if dist is None else dist
                sensors[rid].log(reading, log_time=ns)
                motors[rid].log({"t": t, "left": ml, "right": mr, "v": v, "collisions": collisions}, log_time=ns)
                n += 3
            robots.log(SceneUpdate(entities=entities), log_time=ns)
            n += 1
    return n
