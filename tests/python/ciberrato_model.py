# SPDX-License-Identifier: MIT
"""The real Ciber-Rato server's robot, worked out independently from its documented algorithm
(../shared/CIBERRATO-PROTOCOL.md, sections 6 and 7), to check iwsimd against: the lab with its
border wall and counter-clockwise walls, the noise-free motion, and the IR, compass and beacon
readings. Written here from the description; nothing of the server's code is in it."""
import math
import xml.etree.ElementTree as ET

RADIUS = 0.5          # the robot is a disc of diameter 1
HALF_CONE = math.pi / 6
DEFAULT_IR = (0.0, 60.0, -60.0, 180.0)  # degrees, on the rim


def wrap_once(a):
    if a > math.pi:
        return a - 2 * math.pi
    if a < -math.pi:
        return a + 2 * math.pi
    return a


class Wall:
    def __init__(self, corners, height):
        self.corners = corners
        self.height = height


class Lab:
    """Walls (the outer border first, as the server keeps it), beacons and targets."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.width = float(root.get("Width", "16"))
        self.height = float(root.get("Height", "16"))
        w, h = self.width, self.height
        self.walls = [Wall([(0.0, 0.0), (0.0, h), (w, h), (w, 0.0)], 4.0)]
        for e in root.iter("Wall"):
            pts = [(float(c.get("X")), float(c.get("Y"))) for c in e.iter("Corner")]
            if signed_area(pts) < 0:
                pts.reverse()  # the server turns clockwise walls counter-clockwise
            self.walls.append(Wall(pts, float(e.get("Height", "4"))))
        self.beacons = [(float(b.get("X")), float(b.get("Y")), float(b.get("Height", "0")))
                        for b in root.iter("Beacon")]
        self.targets = [(float(t.get("X")), float(t.get("Y")), float(t.get("Radius", "2")))
                        for t in root.iter("Target")]

    def ray(self, p, theta, min_height=None):
        """The distance along the ray from p at angle theta to the nearest wall face, or None."""
        best = None
        dx, dy = math.cos(theta), math.sin(theta)
        for wall in self.walls:
            if min_height is not None and wall.height < min_height:
                continue
            c = wall.corners
            for i in range(len(c)):
                d = ray_hits_segment(p, dx, dy, c[i - 1], c[i])
                if d is not None and (best is None or d < best):
                    best = d
        return best

    def corner(self, p, theta, margin):
        """The nearest wall corner whose bearing from p is within margin of theta, or None."""
        best = None
        for wall in self.walls:
            for (x, y) in wall.corners:
                delta = abs(math.atan2(y - p[1], x - p[0]) - theta)
                if delta > math.pi:
                    delta = 2 * math.pi - delta
                if delta > margin:
                    continue
                d = math.hypot(x - p[0], y - p[1])
                if best is None or d < best:
                    best = d
        return best


def signed_area(pts):
    return 0.5 * sum(pts[i - 1][0] * pts[i][1] - pts[i][0] * pts[i - 1][1] for i in range(len(pts)))


def ray_hits_segment(p, dx, dy, a, b):
    ex, ey = b[0] - a[0], b[1] - a[1]
    den = dx * ey - dy * ex
    if abs(den) < 1e-15:
        return None  # parallel (a face seen edge on is met by its corners' faces)
    wx, wy = a[0] - p[0], a[1] - p[1]
    t = (wx * ey - wy * ex) / den   # along the ray
    s = (wx * dy - wy * dx) / den   # along the face
    if t < 0 or s < 0 or s > 1:
        return None
    return t


class Robot:
    def __init__(self, x, y, dir_deg, ir_angles=DEFAULT_IR):
        self.x, self.y, self.dir = x, y, math.radians(dir_deg)
        self.ir = [math.radians(a) for a in ir_angles]
        self.out = [0.0, 0.0]

    def step(self, left, right):
        """One running step with these commands (noise-free, and the caller checks it is free)."""
        self.out = [0.5 * min(max(c, -0.15), 0.15) + 0.5 * o for c, o in zip((left, right), self.out)]
        v = (self.out[0] + self.out[1]) / 2
        x, y = self.x + v * math.cos(self.dir), self.y + v * math.sin(self.dir)
        self.dir = wrap_once(self.dir + self.out[1] - self.out[0])
        return x, y

    def ir_distances(self, lab, others):
        out = []
        for a in self.ir:
            p = (self.x + RADIUS * math.cos(a + self.dir), self.y + RADIUS * math.sin(a + self.dir))
            theta = wrap_once(self.dir + a)
            seen = [lab.ray(p, theta), lab.ray(p, theta + HALF_CONE), lab.ray(p, theta - HALF_CONE),
                    lab.corner(p, theta, HALF_CONE)]
            for o in others:
                seen.append(disc_in_cone(p, theta, (o.x, o.y)))
            seen = [d for d in seen if d is not None]
            out.append(min(seen) if seen else None)
        return out

    def ir_values(self, lab, others=()):
        return [ir_value(d) for d in self.ir_distances(lab, others)]

    def compass(self):
        return math.floor(math.degrees(self.dir) + 0.5)

    def beacon(self, lab, i, aperture=math.pi):
        """Integer degrees off the heading, or None when a wall at least as tall hides it."""
        bx, by, bh = lab.beacons[i]
        bearing = math.atan2(by - self.y, bx - self.x)
        shadow = lab.ray((self.x, self.y), bearing, min_height=bh)
        if shadow is not None and shadow < math.hypot(bx - self.x, by - self.y):
            return None
        delta = wrap_once(bearing - self.dir)
        return math.floor(math.degrees(delta) + 0.5) if abs(delta) <= aperture else None


def disc_in_cone(p, theta, c):
    """The distance from the sensor at p (looking along theta) to another robot's disc at c, if
    any of it is inside the sensor's cone."""
    phi = math.atan2(c[1] - p[1], c[0] - p[0])
    delta = abs(theta - phi)
    if delta > math.pi:
        delta = 2 * math.pi - delta
    d = math.hypot(c[0] - p[0], c[1] - p[1])
    margin = math.asin(min(1.0, RADIUS / d))
    if delta > HALF_CONE + margin:
        return None
    if delta <= HALF_CONE:
        return d - RADIUS
    psi = delta - HALF_CONE
    off = d * math.sin(psi)
    return d * math.cos(psi) - math.sqrt(RADIUS * RADIUS - off * off)


def ir_value(d):
    """The IR sensor's noise-free output: 1/d (100 when nothing or nearer than 0.01), to 0.1."""
    ideal = 1.0 / d if d is not None and d > 0.01 else 100.0
    return math.floor(10.0 * ideal + 0.5) / 10.0


def wall_distance(lab, p):
    """The nearest distance from p to any wall face (the collision test's)."""
    best = math.inf
    for wall in lab.walls:
        c = wall.corners
        for i in range(len(c)):
            a, b = c[i - 1], c[i]
            ex, ey = b[0] - a[0], b[1] - a[1]
            t = max(0.0, min(1.0, ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / (ex * ex + ey * ey)))
            best = min(best, math.hypot(p[0] - a[0] - t * ex, p[1] - a[1] - t * ey))
    return best
