// SPDX-License-Identifier: MIT
// Plane geometry for bodies, walls and sensors. Everything closed: touching counts as contact.
// Eigen's fixed-size Vector2d holds points; all operations are plain IEEE double arithmetic
// (the build forbids FMA contraction), so results are identical across compilers and -O levels.
#pragma once
#include <Eigen/Core>
#include <cmath>

namespace iws {

using Vec = Eigen::Vector2d;

// cos and sin of one angle. glibc's sincos gives exactly its cos and sin, in one call; GCC makes
// that merge itself at -O2 but not always at -O3, and the step pays for it once per robot.
inline void cos_sin(double a, double* c, double* s) {
#if defined(__GLIBC__)
  ::sincos(a, s, c);
#else
  *c = std::cos(a);
  *s = std::sin(a);
#endif
}

inline double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
inline double dot(const Vec& a, const Vec& b) { return a.x() * b.x() + a.y() * b.y(); }

struct Aabb {
  double x0, y0, x1, y1;
  static Aabb of_segment(const Vec& a, const Vec& b) {
    return Aabb{a.x() < b.x() ? a.x() : b.x(), a.y() < b.y() ? a.y() : b.y(),
                a.x() > b.x() ? a.x() : b.x(), a.y() > b.y() ? a.y() : b.y()};
  }
  // Branchless (& not &&): the sensor scan calls this on boxes that overlap at random, where
  // short-circuit branches mispredict.
  bool overlaps(const Aabb& o) const {
    return (x0 <= o.x1) & (o.x0 <= x1) & (y0 <= o.y1) & (o.y0 <= y1);
  }
  bool contains(const Vec& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
};

// A robot body: the rectangle of seed Table 4.1 at a pose, or (radius > 0) a disc, held with the
// square around it (its corners and box serve the broad phase; the exact tests use the radius).
struct Obb {
  Vec centre;        // centre of the rectangle (not the centre of movement)
  Vec u, v;          // unit axes: u along the heading, v to the left
  double hx, hy;     // half extents along u and v
  Vec corner[4];     // Table 4.1 order: front-left, front-right, rear-left, rear-right
  Aabb box;
  double radius = 0;  // > 0: a disc of this radius about `centre`

  // A disc of diameter `diameter` centred on the centre of movement (x, y). Its axes follow the
  // heading (the step reads u as (cos dir, sin dir)); its square is the axis-aligned one, so the
  // box is tight.
  static Obb disc(double x, double y, double dir, double diameter) {
    Obb o;
    const double r = diameter * 0.5;
    double c, s;
    cos_sin(dir, &c, &s);
    o.u = Vec(c, s);
    o.v = Vec(-o.u.y(), o.u.x());
    o.centre = Vec(x, y);
    o.hx = o.hy = r;
    o.radius = r;
    o.corner[0] = Vec(x + r, y + r);
    o.corner[1] = Vec(x + r, y - r);
    o.corner[2] = Vec(x - r, y + r);
    o.corner[3] = Vec(x - r, y - r);
    o.box = Aabb{x - r, y - r, x + r, y + r};
    return o;
  }

  // width W along the heading, height H across, centre of movement `com*W` behind the front.
  static Obb at(double x, double y, double dir, double width, double height, double com) {
    Obb o;
    double c, s;
    cos_sin(dir, &c, &s);
    o.u = Vec(c, s);
    o.v = Vec(-s, c);
    const double front = com * width, rear = -(1.0 - com) * width, half = height * 0.5;
    const Vec p(x, y);
    o.corner[0] = p + o.u * front + o.v * half;
    o.corner[1] = p + o.u * front - o.v * half;
    o.corner[2] = p + o.u * rear + o.v * half;
    o.corner[3] = p + o.u * rear - o.v * half;
    o.centre = p + o.u * ((front + rear) * 0.5);
    o.hx = width * 0.5;
    o.hy = half;
    o.box = Aabb{o.corner[0].x(), o.corner[0].y(), o.corner[0].x(), o.corner[0].y()};
    for (int k = 1; k < 4; ++k) {  // selects, not branches: the heading is random
      const double x = o.corner[k].x(), y = o.corner[k].y();
      o.box.x0 = x < o.box.x0 ? x : o.box.x0;
      o.box.x1 = x > o.box.x1 ? x : o.box.x1;
      o.box.y0 = y < o.box.y0 ? y : o.box.y0;
      o.box.y1 = y > o.box.y1 ? y : o.box.y1;
    }
    return o;
  }
  // The four edges in order around the rectangle.
  void edge(int k, Vec* a, Vec* b) const {
    static const int order[4] = {0, 1, 3, 2};
    *a = corner[order[k]];
    *b = corner[order[(k + 1) & 3]];
  }
};

// Separating-axis test between two rectangles (closed: touching overlaps).
inline bool rectangles_overlap(const Obb& a, const Obb& b) {
  if (!a.box.overlaps(b.box)) return false;
  const Vec d = b.centre - a.centre;
  const Vec* axes[4] = {&a.u, &a.v, &b.u, &b.v};
  for (const Vec* ax : axes) {
    double ra = a.hx * std::fabs(dot(a.u, *ax)) + a.hy * std::fabs(dot(a.v, *ax));
    double rb = b.hx * std::fabs(dot(b.u, *ax)) + b.hy * std::fabs(dot(b.v, *ax));
    if (std::fabs(dot(d, *ax)) > ra + rb) return false;
  }
  return true;
}

// Does the disc (centre c, radius r) touch the rectangle? (closed) The rectangle's nearest point
// to c is c clamped into it, in its own axes.
inline bool disc_touches_rectangle(const Vec& c, double r, const Obb& o) {
  const Vec d = c - o.centre;
  const double du = dot(d, o.u), dv = dot(d, o.v);
  const double eu = std::fabs(du) > o.hx ? std::fabs(du) - o.hx : 0.0;
  const double ev = std::fabs(dv) > o.hy ? std::fabs(dv) - o.hy : 0.0;
  return eu * eu + ev * ev <= r * r;
}

// Do two bodies overlap? (closed: touching overlaps) Rectangles and discs in any pairing.
inline bool obb_overlap(const Obb& a, const Obb& b) {
  if (!a.box.overlaps(b.box)) return false;
  if (a.radius > 0 && b.radius > 0) {
    const Vec d = b.centre - a.centre;
    const double s = a.radius + b.radius;
    return dot(d, d) <= s * s;
  }
  if (a.radius > 0) return disc_touches_rectangle(a.centre, a.radius, b);
  if (b.radius > 0) return disc_touches_rectangle(b.centre, b.radius, a);
  return rectangles_overlap(a, b);
}

// Does segment [p, q] touch the rectangle? (closed; covers crossing and endpoint containment)
inline bool segment_touches_obb(const Vec& p, const Vec& q, const Obb& o) {
  const Vec dp = p - o.centre, dq = q - o.centre;
  double pu = dot(dp, o.u), qu = dot(dq, o.u);
  if (std::fmin(pu, qu) > o.hx || std::fmax(pu, qu) < -o.hx) return false;
  double pv = dot(dp, o.v), qv = dot(dq, o.v);
  if (std::fmin(pv, qv) > o.hy || std::fmax(pv, qv) < -o.hy) return false;
  const Vec e = q - p;
  const Vec n(-e.y(), e.x());  // not normalised: both sides scale alike
  double r = o.hx * std::fabs(dot(o.u, n)) + o.hy * std::fabs(dot(o.v, n));
  return std::fabs(dot(dp, n)) <= r;
}

// Even-odd point-in-polygon test (concave allowed).
inline bool point_in_polygon(const Vec& p, const Vec* pts, int n) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const Vec& a = pts[i];
    const Vec& b = pts[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

// Squared distance from p to segment [a, b].
inline double point_segment_distance2(const Vec& p, const Vec& a, const Vec& b) {
  const Vec e = b - a;
  double len2 = dot(e, e);
  double t = len2 > 0 ? dot(p - a, e) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const Vec d = p - (a + e * t);
  return dot(d, d);
}

// Distance from p to segment [a, b].
inline double point_segment_distance(const Vec& p, const Vec& a, const Vec& b) {
  return std::sqrt(point_segment_distance2(p, a, b));
}

// Squared distance from p to the nearest point of a box (0 inside it): a lower bound for anything
// the box holds.
inline double box_distance2(const Vec& p, const Aabb& b) {
  auto mx = [](double a, double c) { return a > c ? a : c; };  // compiles to maxsd: no branch
  const double dx = mx(mx(b.x0 - p.x(), p.x() - b.x1), 0.0);
  const double dy = mx(mx(b.y0 - p.y(), p.y() - b.y1), 0.0);
  return dx * dx + dy * dy;
}

// A sensor's cone: apex p, boundary rays r (clockwise edge) and l (counter-clockwise edge).
// Valid for full apertures below pi, where the cone is the intersection of two half-planes.
struct Wedge {
  Vec p, r, l;
};

// Exact minimum squared distance from the apex to the part of [a, b] inside the wedge; +inf when
// the segment misses the wedge. The part inside is a sub-segment (both are convex), so this is a
// clip followed by a point-to-segment distance.
inline double wedge_segment_distance2(const Wedge& w, const Vec& a, const Vec& b) {
  const Vec da = a - w.p, db = b - w.p;
  // f1 >= 0: left of r; f2 >= 0: right of l. Both are linear along the segment.
  double f1a = cross(w.r, da), f1b = cross(w.r, db);
  double f2a = cross(da, w.l), f2b = cross(db, w.l);
  if ((f1a < 0 && f1b < 0) || (f2a < 0 && f2b < 0)) return INFINITY;
  double t0 = 0, t1 = 1;
  if (f1a < 0) t0 = std::fmax(t0, f1a / (f1a - f1b));
  else if (f1b < 0) t1 = std::fmin(t1, f1a / (f1a - f1b));
  if (f2a < 0) t0 = std::fmax(t0, f2a / (f2a - f2b));
  else if (f2b < 0) t1 = std::fmin(t1, f2a / (f2a - f2b));
  if (t0 > t1) return INFINITY;
  const Vec e = b - a;
  return point_segment_distance2(w.p, a + e * t0, a + e * t1);
}

// Does segment [p, q] touch the body, a rectangle or a disc? (closed)
inline bool segment_touches_body(const Vec& p, const Vec& q, const Obb& o) {
  if (o.radius > 0) return point_segment_distance2(o.centre, p, q) <= o.radius * o.radius;
  return segment_touches_obb(p, q, o);
}

// Exact minimum squared distance from the apex to the part of the disc (c, r) inside the wedge;
// +inf when they do not meet. If the disc's nearest point (towards its centre) is inside the
// wedge, that is it; otherwise the nearest point of the (convex) meet lies on an edge of the
// wedge, where it is the first crossing of that edge with the circle.
inline double wedge_disc_distance2(const Wedge& w, const Vec& c, double r) {
  const Vec dc = c - w.p;
  const double D2 = dot(dc, dc), r2 = r * r;
  if (D2 <= r2) return 0;  // the apex is inside the disc
  if (cross(w.r, dc) >= 0 && cross(dc, w.l) >= 0) {
    const double d = std::sqrt(D2) - r;
    return d * d;
  }
  double best = INFINITY;
  for (const Vec* e : {&w.r, &w.l}) {
    const double along = dot(dc, *e), off2 = D2 - along * along;
    if (along > 0 && off2 <= r2) {
      const double t = along - std::sqrt(r2 - off2);
      best = t * t < best ? t * t : best;
    }
  }
  return best;
}

// Distance along the unit ray (p, d) to segment [a, b]; +inf when it misses.
inline double ray_segment_distance(const Vec& p, const Vec& d, const Vec& a, const Vec& b) {
  const Vec e = b - a, ap = a - p;
  const double den = cross(d, e);
  if (den == 0) {  // parallel: only a collinear segment ahead is hit, at its nearer end
    if (cross(ap, d) != 0) return INFINITY;
    const double ta = dot(ap, d), tb = dot(b - p, d);
    if (ta < 0 && tb < 0) return INFINITY;
    if ((ta < 0) != (tb < 0)) return 0;
    return ta < tb ? ta : tb;
  }
  const double t = cross(ap, e) / den, s = cross(ap, d) / den;
  if (t < 0 || s < 0 || s > 1) return INFINITY;
  return t;
}

// Ciber-Rato's IR geometry for a segment (CIBERRATO-PROTOCOL.md, the IRSensor row): the nearest of
// the three rays' hits (the cone's axis and its two edges) and of the segment's ends that lie
// inside the cone; squared, +inf when none. A segment crossing the cone only between the rays,
// with both ends outside, is not seen: that is Ciber-Rato's behaviour, kept on purpose.
inline double ciberrato_segment_distance2(const Wedge& w, const Vec& axis, const Vec& a, const Vec& b) {
  double best = INFINITY;
  for (const Vec* d : {&w.r, &axis, &w.l}) {
    const double t = ray_segment_distance(w.p, *d, a, b);
    best = t * t < best ? t * t : best;
  }
  for (const Vec* q : {&a, &b}) {
    const Vec dq = *q - w.p;
    if (cross(w.r, dq) >= 0 && cross(dq, w.l) >= 0) {
      const double d2 = dot(dq, dq);
      best = d2 < best ? d2 : best;
    }
  }
  return best;
}

// Do the closed segments [a, b] and [c, d] touch?
inline bool segments_touch(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  auto orient = [](const Vec& p, const Vec& q, const Vec& r) {
    double v = cross(q - p, r - p);
    return (v > 0) - (v < 0);
  };
  auto on_seg = [](const Vec& p, const Vec& q, const Vec& r) {  // r on [p,q], given collinear
    return std::fmin(p.x(), q.x()) <= r.x() && r.x() <= std::fmax(p.x(), q.x()) &&
           std::fmin(p.y(), q.y()) <= r.y() && r.y() <= std::fmax(p.y(), q.y());
  };
  int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_seg(a, b, c)) return true;
  if (o2 == 0 && on_seg(a, b, d)) return true;
  if (o3 == 0 && on_seg(c, d, a)) return true;
  if (o4 == 0 && on_seg(c, d, b)) return true;
  return false;
}

inline double normalize_angle(double a) {  // into ]-pi, pi]
  const double pi = 3.14159265358979323846, two_pi = 6.28318530717958647692;
  if (!(std::fabs(a) < 1e6)) return std::isfinite(a) ? std::remainder(a, two_pi) : 0.0;
  while (a > pi) a -= two_pi;
  while (a <= -pi) a += two_pi;
  return a;
}

}  // namespace iws
