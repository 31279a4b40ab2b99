# SPDX-License-Identifier: MIT
"""The viewer's 3D models: a wheelchair and a door leaf, each at two levels of detail, made here
from boxes and cylinders and written as binary STL; and the check a user's STL passes before it is
served.

Model frame (what the page assumes of every model, a user's too): x forward, y left, z up, the
body spanning x in [0, 1] (rear to front) and y in [-0.5, 0.5]; the page scales x to the robot's
Width and y to its Height, places the centre of movement at the robot's pose, and keeps z in
metres (a user's model: z scaled by the mean of the two factors).

    python3 -m viewer_lib.models DIR      # (from tools/) writes the shipped models into DIR
"""
import math
import os
import struct
import sys

MAX_STL_BYTES = 64 << 20
MAX_TRIANGLES = 2_000_000


class BadModel(ValueError):
    pass


def box(x0, y0, z0, x1, y1, z1):
    p = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return [(p[a], p[b], p[c]) for a, b, c, d in quads for a, b, c in ((a, b, c), (a, c, d))]


def cylinder_y(cx, cy, cz, r, half_width, segments):
    """A wheel: a cylinder whose axis is along y."""
    tris = []
    ring = [(cx + r * math.cos(2 * math.pi * k / segments), cz + r * math.sin(2 * math.pi * k / segments))
            for k in range(segments)]
    y0, y1 = cy - half_width, cy + half_width
    for k in range(segments):
        (xa, za), (xb, zb) = ring[k], ring[(k + 1) % segments]
        tris += [((xa, y0, za), (xb, y0, zb), (xb, y1, zb)), ((xa, y0, za), (xb, y1, zb), (xa, y1, za)),
                 ((cx, y0, cz), (xb, y0, zb), (xa, y0, za)), ((cx, y1, cz), (xa, y1, za), (xb, y1, zb))]
    return tris


def cylinder_z(cx, cy, z0, z1, r, segments):
    """A post: a cylinder whose axis is vertical."""
    tris = []
    ring = [(cx + r * math.cos(2 * math.pi * k / segments), cy + r * math.sin(2 * math.pi * k / segments))
            for k in range(segments)]
    for k in range(segments):
        (xa, ya), (xb, yb) = ring[k], ring[(k + 1) % segments]
        tris += [((xa, ya, z0), (xb, yb, z0), (xb, yb, z1)), ((xa, ya, z0), (xb, yb, z1), (xa, ya, z1)),
                 ((cx, cy, z0), (xb, yb, z0), (xa, ya, z0)), ((cx, cy, z1), (xa, ya, z1), (xb, yb, z1))]
    return tris


def chair(detail):
    """A powered wheelchair, rear at x=0, front at x=1 (the footrest), 1.1 m tall."""
    seg = 32 if detail == "hi" else 8
    t = []
    t += box(0.20, -0.32, 0.42, 0.62, 0.32, 0.50)      # seat
    t += box(0.16, -0.32, 0.50, 0.22, 0.32, 1.10)      # backrest
    t += box(0.10, -0.28, 0.12, 0.70, 0.28, 0.42)      # base with the batteries
    t += box(0.85, -0.25, 0.06, 1.00, 0.25, 0.10)      # footrest
    t += box(0.70, -0.05, 0.10, 0.88, 0.05, 0.30)      # footrest hanger
    for side in (-1, 1):
        t += cylinder_y(0.30, side * 0.42, 0.17, 0.17, 0.05, seg)      # drive wheels (axle at 0.3)
        t += cylinder_y(0.80, side * 0.26, 0.06, 0.06, 0.03, max(6, seg // 2))  # casters
    if detail == "hi":
        for side in (-1, 1):
            t += box(0.24, side * 0.36 - 0.04, 0.62, 0.60, side * 0.36 + 0.04, 0.68)  # armrests
            t += cylinder_z(0.56, side * 0.36, 0.50, 0.62, 0.02, 12)                  # armrest posts
            t += cylinder_z(0.80, side * 0.26, 0.12, 0.42, 0.015, 12)                 # caster forks
        t += box(0.55, 0.34, 0.68, 0.62, 0.40, 0.74)      # the joystick box on the right armrest
        t += cylinder_z(0.585, 0.37, 0.74, 0.80, 0.01, 12)
        t += box(0.13, -0.25, 1.00, 0.17, 0.25, 1.06)     # push handle bar
    return t


def door(detail):
    """A door leaf: the whole body (x in [0, 1], y across its thickness), 2.0 m tall, with a
    handle in the high-detail model."""
    t = box(0.0, -0.5, 0.0, 1.0, 0.5, 2.0)
    if detail == "hi":
        t += box(0.05, -0.5, 0.0, 0.95, 0.5, 0.02)   # threshold strip
        for side in (-1, 1):
            t += cylinder_z(0.90, side * 1.2, 0.95, 1.05, 0.3, 16)  # handle knobs (y is scaled by the
            # leaf's thickness: 1.2 of it stands out of the face)
    return t


def binary_stl(triangles, name):
    out = bytearray(name.encode()[:80].ljust(80, b" "))
    out += struct.pack("<I", len(triangles))
    for a, b, c in triangles:
        ux, uy, uz = (b[i] - a[i] for i in range(3))
        vx, vy, vz = (c[i] - a[i] for i in range(3))
        n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
        l = math.sqrt(sum(x * x for x in n)) or 1.0
        out += struct.pack("<12fH", *(x / l for x in n), *a, *b, *c, 0)
    return bytes(out)


SHIPPED = {"chair_hi": lambda: chair("hi"), "chair_lo": lambda: chair("lo"),
           "door_hi": lambda: door("hi"), "door_lo": lambda: door("lo")}


def shipped_bytes(name):
    return binary_stl(SHIPPED[name](), "iwsim %s (x forward in [0,1], y left, z up, m)" % name)


def check_stl(path):
    """The STL's triangle count if it is a well-formed binary or ASCII STL within the bounds, else
    BadModel saying what is wrong (path first)."""
    try:
        size = os.path.getsize(path)
        with open(path, "rb") as f:
            head = f.read(84)
            if size > MAX_STL_BYTES:
                raise BadModel("%s: %d bytes, more than %d" % (path, size, MAX_STL_BYTES))
            if len(head) == 84 and 84 + 50 * struct.unpack("<I", head[80:84])[0] == size:
                n = struct.unpack("<I", head[80:84])[0]
                if n == 0 or n > MAX_TRIANGLES:
                    raise BadModel("%s: %d triangles (1 to %d)" % (path, n, MAX_TRIANGLES))
                f.seek(84)
                for k in range(n):
                    vals = struct.unpack("<12f", f.read(50)[:48])
                    if not all(math.isfinite(v) for v in vals[3:]):
                        raise BadModel("%s: triangle %d has a coordinate that is not a finite number" % (path, k))
                return n
            f.seek(0)
            text = f.read().decode("ascii", errors="strict")
    except UnicodeDecodeError:
        raise BadModel("%s: neither a binary STL (the size does not match its triangle count) nor ASCII" % path) from None
    except OSError as e:
        raise BadModel("%s: %s" % (path, e.strerror)) from None
    if not text.lstrip().startswith("solid"):
        raise BadModel("%s: neither a binary STL (the size does not match its triangle count) nor an "
                       "ASCII STL (it does not start with 'solid')" % path)
    n = 0
    for line_no, line in enumerate(text.splitlines(), 1):
        words = line.split()
        if words[:1] == ["vertex"]:
            try:
                if len(words) != 4 or not all(math.isfinite(float(w)) for w in words[1:]):
                    raise ValueError
            except ValueError:
                raise BadModel("%s:%d: a vertex needs three finite numbers" % (path, line_no)) from None
            n += 1
    if n == 0 or n % 3 or n // 3 > MAX_TRIANGLES:
        raise BadModel("%s: %d vertices (a multiple of 3, 3 to %d)" % (path, n, 3 * MAX_TRIANGLES))
    return n // 3


if __name__ == "__main__":
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    for name in SHIPPED:
        with open(os.path.join(out_dir, name + ".stl"), "wb") as f:
            f.write(shipped_bytes(name))
        print(os.path.join(out_dir, name + ".stl"))
