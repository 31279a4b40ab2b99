// SPDX-License-Identifier: MIT
// The proximity scan (see sensor_scan.hpp). For each robot: place its sensors' apexes, cones and
// sector boxes at the pose; gather what lies near it once; test every gathered box against every
// sector, listing each sensor's candidates; then take the candidates' exact distances. The passes
// themselves are in scan_kernels.hpp (plain here, AVX2 and AVX-512 in scan_avx2.cpp and
// scan_avx512.cpp); this file gathers and runs them.
#include "sensor_scan.hpp"

#include <cmath>
#include <utility>

#include "scan_kernels.hpp"
#include "world_impl.hpp"

namespace iws {
namespace {

using namespace scan;

// m: added to a sensor's last reading for its reach in the first pass (bodies move a few cm a
// step; a little more keeps a sensor whose nearest thing moved off from needing another pass).
constexpr double kPredictionMargin = 0.35;
// The most, as a share of the area the pass over the whole reach would gather over, that the
// first pass (each sensor cut at its predicted reach) may gather over to be made at all.
constexpr double kCutShare = 0.6;

// Gathers the wall edges and the edges of other bodies that any sensor of robot i could see:
// everything whose box meets the square of side 2 * radius around its centre, and `within` (the
// sensors' sectors). Appends without branches (write slot n, then n += keep), since whether a
// box meets the square is unpredictable.
void gather_near(const iws_world& w, ThreadScratch& ts, size_t i, const Vec& centre, double radius,
                 const Aabb& within) {
  NearSet& ns = ts.near;
  const Aabb box{max2(centre.x() - radius, within.x0), max2(centre.y() - radius, within.y0),
                 min2(centre.x() + radius, within.x1), min2(centre.y() + radius, within.y1)};
  size_t n = 0, nd = 0;
  // Raw column pointers: the compiler would otherwise reload each vector's data every store.
  double *x0 = ns.x0.data(), *y0 = ns.y0.data(), *x1 = ns.x1.data(), *y1 = ns.y1.data();
  Vec *pa = ns.a.data(), *pb = ns.b.data();
  auto put = [&](const Vec& a, const Vec& b, const Aabb& eb) {
    x0[n] = eb.x0;
    y0[n] = eb.y0;
    x1[n] = eb.x1;
    y1[n] = eb.y1;
    pa[n] = a;
    pb[n] = b;
  };
  // Walls: the one list of the cell that holds the centre, in the index of the nearest reach
  // that covers the radius.
  const SenseIndex& si = radius <= w.near_sensing.reach ? w.near_sensing : w.sensing;
  int cx, cy, cx1, cy1;
  si.shape.range(Aabb{centre.x(), centre.y(), centre.x(), centre.y()}, &cx, &cy, &cx1, &cy1);
  const int cell = cy * si.shape.nx + cx;
  const StaticIndex& st = w.statics;
  for (const int32_t* e = si.cells.begin(cell); e != si.cells.end(cell); ++e) {
    const Aabb& eb = st.edge_boxes[(size_t)*e];
    put(st.edges[(size_t)*e].a, st.edges[(size_t)*e].b, eb);
    n += eb.overlaps(box);
  }
  // Bodies: at most 2 x 2 cells of the dynamic index in a first pass (refit_indexes), more in a
  // second over a long reach; the stamps take each body once.
  int ix0, iy0, ix1, iy1;
  w.bodies.shape().range(box, &ix0, &iy0, &ix1, &iy1);
  ts.robot_seen.next();
  // The bodies whose entry passed go through a small queue: their views are fetched from memory
  // while the entries after them are still being read (the views are read at random). Taken in
  // the order they came, so the gathered set and its order are as without the queue.
  constexpr int kQueue = 16;
  int32_t queue[kQueue];
  int queued = 0;
  auto take = [&](int32_t r) {
    const BodyView& body = w.views[(size_t)r];
    if (!body.box.overlaps(box)) return;
    if (body.radius > 0) {
      ns.disc_c[nd] = body.centre;
      ns.disc_r[nd] = body.radius;
      ns.disc_box[nd] = body.box;
      ++nd;
      return;
    }
    for (int k = 0; k < 4; ++k) {
      const Vec& a = body.ring[k];
      const Vec& b = body.ring[(k + 1) & 3];
      put(a, b, Aabb::of_segment(a, b));
      ++n;
    }
  };
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int c = iy * w.bodies.shape().nx + ix;
      // An entry's box holds the body's (its step's union, or one of two), so one that misses
      // the query box cannot have a body that meets it: skipped before anything else is read.
      const Aabb* eb = w.bodies.boxes(c);
      for (const int32_t* r = w.bodies.begin(c); r != w.bodies.end(c); ++r, ++eb) {
        if (!eb->overlaps(box)) continue;
        if ((size_t)*r == i || !ts.robot_seen.first_visit(*r)) continue;
        __builtin_prefetch(&w.views[(size_t)*r]);
        if (queued == kQueue) {
          for (int q = 0; q < kQueue; ++q) take(queue[q]);
          queued = 0;
        }
        queue[queued++] = *r;
      }
    }
  for (int q = 0; q < queued; ++q) take(queue[q]);
  ns.count = n;
  ns.disc_count = nd;
}

}  // namespace

// The plain forms of the passes (scan_kernels.hpp), the reference for the wide ones.
namespace scan {

Aabb sector_box(const Wedge& wg, double R) {
  Aabb b{wg.p.x(), wg.p.y(), wg.p.x(), wg.p.y()};
  auto grow = [&](const Vec& q) {
    b.x0 = min2(b.x0, q.x());
    b.y0 = min2(b.y0, q.y());
    b.x1 = max2(b.x1, q.x());
    b.y1 = max2(b.y1, q.y());
  };
  grow(wg.p + wg.r * R);
  grow(wg.p + wg.l * R);
  // The arc's extreme points that lie inside the cone: direction c is inside when
  // cross(r, c) >= 0 and cross(c, l) >= 0, which for the four axes reduces to signs.
  // Without branches (the cone's direction is random from step to step): R * 0 leaves the box
  // as it is, since the box already holds the apex.
  const double px = R * (double)((int)(wg.r.y() <= 0) & (int)(wg.l.y() >= 0));  // +x
  const double py = R * (double)((int)(wg.r.x() >= 0) & (int)(wg.l.x() <= 0));  // +y
  const double nx = R * (double)((int)(wg.r.y() >= 0) & (int)(wg.l.y() <= 0));  // -x
  const double ny = R * (double)((int)(wg.r.x() <= 0) & (int)(wg.l.x() >= 0));  // -y
  b.x1 = max2(b.x1, wg.p.x() + px);
  b.y1 = max2(b.y1, wg.p.y() + py);
  b.x0 = min2(b.x0, wg.p.x() - nx);
  b.y0 = min2(b.y0, wg.p.y() - ny);
  return b;
}

// The wide forms compute, lane by lane, exactly what this one writes out (Eigen's u * x + v * y is
// u.x * x + v.x * y per coordinate, and min2(a, b) is minpd(b, a)), so the wedges handed to the
// exact distances are the same bits either way.
void place_plain(const RobotModel& m, const Vec& pos, const Vec& u, const Vec& v,
                 SensorColumns* c) {
  const SensorLanes& s = *m.lanes;
  auto to_world = [&](double x, double y) { return Vec(u * x + v * y); };
  for (int k = 0; k < m.sensor_count; ++k) {
    const Vec p = pos + to_world(s.at(SensorLanes::kMx, k), s.at(SensorLanes::kMy, k));
    const Vec r = to_world(s.at(SensorLanes::kRx, k), s.at(SensorLanes::kRy, k));
    const Vec l = to_world(s.at(SensorLanes::kLx, k), s.at(SensorLanes::kLy, k));
    const double range = s.at(SensorLanes::kRange, k);
    const Aabb box = sector_box(Wedge{p, r, l}, range);
    c->px[k] = p.x(), c->py[k] = p.y();
    c->rx[k] = r.x(), c->ry[k] = r.y();
    c->lx[k] = l.x(), c->ly[k] = l.y();
    c->x0[k] = box.x0, c->y0[k] = box.y0, c->x1[k] = box.x1, c->y1[k] = box.y1;
    c->range2[k] = range * range;
  }
}

// Each candidate with its bound, the squared distance from the apex to its box. The wide forms
// perform the same IEEE operations (maxpd(a, b) is a > b ? a : b, as in box_distance2); they also
// drop boxes wholly outside a cone edge, which only ever have +inf exact distances. Either way the
// bounds only choose which exact distances are taken, never what those are.
void list_plain(NearSet& ns, SensorColumns& c) {
  for (int k = 0; k < c.groups * kLanes; ++k) {
    const Aabb reach = c.reach(k);
    const Vec p(c.px[k], c.py[k]);
    int32_t* cj = &ns.cand[ns.list_at(k)];
    double* cb = &ns.cand_bound[ns.list_at(k)];
    int32_t n = 0;
    for (size_t j = 0; j < ns.count; ++j) {
      const Aabb box{ns.x0[j], ns.y0[j], ns.x1[j], ns.y1[j]};
      const double d2 = box_distance2(p, box);
      cj[n] = (int32_t)j;
      cb[n] = d2;
      n += box.overlaps(reach) & (d2 <= c.range2[k]);
    }
    c.count[k] = n;
  }
}

}  // namespace scan

namespace {

void place(const RobotModel& m, NearSet::Width width, const Vec& pos, const Vec& u, const Vec& v,
           SensorColumns* c) {
  c->groups = (m.sensor_count + kLanes - 1) / kLanes;
#if IWS_X86_SIMD
  if (width == NearSet::kWide8) place_avx512(m, pos, u, v, c);
  else if (width == NearSet::kWide4) place_avx2(m, pos, u, v, c);
  else place_plain(m, pos, u, v, c);
#else
  (void)width;
  place_plain(m, pos, u, v, c);
#endif
  const int padded = (m.sensor_count + 7) / 8 * 8;  // the eight-lane pass reads this far
  for (int k = m.sensor_count; k < padded; ++k) c->empty_lane(k);
}

// Sensor k's squared distance to the nearest of its candidate segments (+inf: none), one exact
// distance at a time. A box's distance bounds its segment's from below (and Ciber-Rato's rays
// are longer still): the candidate with the nearest box first, then only those whose box is
// nearer than the best so far. Skipping one whose bound is not below the best cannot change the
// minimum. Squared distances throughout, the root taken by the caller (sqrt is monotonic and
// correctly rounded, so that equals the minimum of the roots bit for bit).
double nearest_segment2(const NearSet& ns, const SensorColumns& c, int k, const SensorLanes& g,
                        const Vec& u, const Vec& v) {
  const int32_t n = c.count[k];
  if (n == 0) return INFINITY;
  const Wedge wedge = c.wedge(k);
  const bool ciberrato = g.geometry[k] == IWS_GEOMETRY_CIBERRATO;
  const Vec axis = ciberrato ? Vec(u * g.at(SensorLanes::kAx, k) + v * g.at(SensorLanes::kAy, k))
                             : Vec(0, 0);
  auto exact = [&](int32_t j) {
    return ciberrato ? ciberrato_segment_distance2(wedge, axis, ns.a[(size_t)j], ns.b[(size_t)j])
                     : wedge_segment_distance2(wedge, ns.a[(size_t)j], ns.b[(size_t)j]);
  };
  const int32_t* cj = &ns.cand[ns.list_at(k)];
  const double* cb = &ns.cand_bound[ns.list_at(k)];
  int32_t first = 0;
  for (int32_t q = 1; q < n; ++q) first = cb[q] < cb[first] ? q : first;
  double best2 = exact(cj[first]);
  for (int32_t q = 0; q < n; ++q)
    if (cb[q] < best2 && q != first) best2 = min2(best2, exact(cj[q]));
  return best2;
}

// Sensor k's squared distance to the nearest disc body inside its sector and range, or best2 if
// that is nearer: exactly, in both geometries (Ciber-Rato's own formula is this one). A disc's box
// is no farther than the disc, so one whose box is not nearer than the best cannot change it.
double nearest_disc2(const NearSet& ns, const SensorColumns& c, int k, double best2) {
  const Wedge wedge = c.wedge(k);
  const Aabb reach = c.reach(k);
  for (size_t d = 0; d < ns.disc_count; ++d) {
    const Aabb& box = ns.disc_box[d];
    const double bound2 = box_distance2(wedge.p, box);
    if (box.overlaps(reach) && bound2 <= c.range2[k] && bound2 < best2)
      best2 = min2(best2, wedge_disc_distance2(wedge, ns.disc_c[d], ns.disc_r[d]));
  }
  return best2;
}

#if IWS_X86_SIMD

// The cone sensors' exact distances, in batches of eight (one AVX-512 pass or two AVX2 ones),
// folded into best2: first each sensor's candidate with the nearest box, then only the candidates
// whose box is nearer than that sensor's best so far (a box's distance bounds its segment's from
// below, so a candidate whose box is not nearer cannot lower the minimum). The same minimum as
// nearest_segment2's, bit for bit.
void cone_segments_wide(const NearSet& ns, const SensorColumns& c, const SensorLanes& g, int count,
                        const bool* skip, NearSet::Width width, double* best2) {
  PairBatch b;
  auto flush = [&] {
    alignas(64) double out[PairBatch::kSize];
    if (width == NearSet::kWide8) {
      exact8(b, out);
    } else {
      exact4(b, 0, out);
      if (b.n > 4) exact4(b, 4, out + 4);
    }
    for (int lane = 0; lane < b.n; ++lane) {
      double& best = best2[b.sensor[lane]];
      best = min2(best, out[lane]);
    }
    b.n = 0;
  };
  auto push = [&](int k, int32_t j) {
    const Vec& a = ns.a[(size_t)j];
    const Vec& e = ns.b[(size_t)j];
    const int lane = b.n++;
    b.px[lane] = c.px[k], b.py[lane] = c.py[k], b.rx[lane] = c.rx[k], b.ry[lane] = c.ry[k];
    b.lx[lane] = c.lx[k], b.ly[lane] = c.ly[k];
    b.ax[lane] = a.x(), b.ay[lane] = a.y(), b.bx[lane] = e.x(), b.by[lane] = e.y();
    b.sensor[lane] = k;
    if (b.n == PairBatch::kSize) flush();
  };
  int32_t first[IWS_MAX_SENSORS];
  for (int k = 0; k < count; ++k) {
    first[k] = -1;
    if ((skip && skip[k]) || g.geometry[k] != IWS_GEOMETRY_CONE || c.count[k] == 0) continue;
    const double* cb = &ns.cand_bound[ns.list_at(k)];
    int32_t f = 0;
    for (int32_t q = 1; q < c.count[k]; ++q) f = cb[q] < cb[f] ? q : f;
    first[k] = f;
    push(k, ns.cand[ns.list_at(k) + (size_t)f]);
  }
  if (b.n > 0) flush();
  for (int k = 0; k < count; ++k) {
    if (first[k] < 0) continue;
    const int32_t* cj = &ns.cand[ns.list_at(k)];
    const double* cb = &ns.cand_bound[ns.list_at(k)];
    const double bound = best2[k];  // the first candidate's exact distance
    for (int32_t q = 0; q < c.count[k]; ++q)
      if (q != first[k] && cb[q] < bound) push(k, cj[q]);
  }
  if (b.n > 0) flush();
}
#endif

// Every sensor's squared distance over what gather_near last gathered, except those `skip` marks
// (nullptr: none).
void scan_all(NearSet& ns, const RobotModel& m, SensorColumns& c, const Vec& u, const Vec& v,
              const bool* skip, double* dist2) {
  const int count = m.sensor_count;
  double best2[IWS_MAX_SENSORS];
  bool wide = false;
#if IWS_X86_SIMD
  wide = ns.width != NearSet::kPlain;
  if (ns.width == NearSet::kWide8) list_avx512(ns, c);
  else if (wide) list_avx2(ns, c);
  else list_plain(ns, c);
  if (wide) {
    for (int k = 0; k < count; ++k) best2[k] = INFINITY;
    cone_segments_wide(ns, c, *m.lanes, count, skip, ns.width, best2);
  }
#else
  list_plain(ns, c);
#endif
  for (int k = 0; k < count; ++k) {
    if (skip && skip[k]) continue;
    // The wide pass did the cone sensors' segments; Ciber-Rato's rays are done here.
    if (!wide || m.lanes->geometry[k] != IWS_GEOMETRY_CONE)
      best2[k] = nearest_segment2(ns, c, k, *m.lanes, u, v);
    dist2[k] = ns.disc_count > 0 ? nearest_disc2(ns, c, k, best2[k]) : best2[k];
  }
}

}  // namespace

NearSet::Width NearSet::widest() {
#if IWS_X86_SIMD
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2")) return kWide8;
  if (__builtin_cpu_supports("avx2")) return kWide4;
#endif
  return kPlain;
}

void NearSet::reserve(size_t segments, size_t discs) {
  for (std::vector<double>* col : {&x0, &y0, &x1, &y1}) col->resize(segments);
  a.resize(segments);
  b.resize(segments);
  list_stride = segments;
  cand.resize(segments * IWS_MAX_SENSORS);
  cand_bound.resize(segments * IWS_MAX_SENSORS);
  disc_c.resize(discs);
  disc_r.resize(discs);
  disc_box.resize(discs);
}

// The first pass's cut: each sensor's sector cut at a reach predicted from its last reading (where
// its nearest thing was a step ago, plus what a step can move; its whole range when it saw
// nothing), never beyond the robot's first gathering radius.
struct CutPass {
  double reach[IWS_MAX_SENSORS];  // m from the apex; +inf: the sensor's whole range
  double box[5][IWS_MAX_SENSORS];  // the cut sectors' x0, y0, x1, y1 and squared reach
  double radius;                   // m from the centre: the farthest reach

  // Whether the pass is worth making for robot m, whose sensors c holds at their whole ranges
  // and `last` read a step ago: only when it gathers over clearly less than the pass after it
  // would. Where many sensors saw nothing (a sparse crowd) it would gather nearly as much, and
  // the sensors it cannot settle would then be gathered for again; there even the choosing
  // costs more than the pass saves (crowd-1000 ran 5% slower with the gate at half).
  bool plan(const RobotModel& m, const SensorColumns& c, const iws_robot_state& last) {
    using L = SensorLanes;
    int blind = 0;
    for (int k = 0; k < m.sensor_count; ++k) blind += last.proximity[k].distance < 0;
    if (3 * blind > m.sensor_count) return false;
    int cut = 0;
    radius = 0;
    for (int k = 0; k < m.sensor_count; ++k) {
      const double range = m.lanes->at(L::kRange, k), mount = m.lanes->at(L::kMountDistance, k);
      const double d = last.proximity[k].distance;
      double r = d >= 0 ? min2(range, d + kPredictionMargin) : range;
      r = min2(r, m.near_radius - mount);
      reach[k] = r;
      cut += r < range;
      radius = max2(radius, r + mount);
    }
    if (cut == 0) return false;
    Aabb whole{INFINITY, INFINITY, -INFINITY, -INFINITY}, within = whole;
    auto grow = [](Aabb* b, const Aabb& o) {
      *b = Aabb{min2(b->x0, o.x0), min2(b->y0, o.y0), max2(b->x1, o.x1), max2(b->y1, o.y1)};
    };
    for (int k = 0; k < m.sensor_count; ++k) {
      Aabb sector = c.reach(k);
      grow(&whole, sector);
      const double range = m.lanes->at(L::kRange, k);
      if (reach[k] < range) {
        // The whole sector's box shrunk about the apex holds the cut sector (to within rounding,
        // which the settling margin dwarfs): cheaper than sector_box, and a box only ever
        // chooses candidates.
        const double f = reach[k] / range, ax = c.px[k], ay = c.py[k];
        sector = Aabb{ax + (sector.x0 - ax) * f, ay + (sector.y0 - ay) * f,
                      ax + (sector.x1 - ax) * f, ay + (sector.y1 - ay) * f};
        box[4][k] = reach[k] * reach[k];
      } else {
        reach[k] = INFINITY;  // its whole range is looked at: its answer is final
        box[4][k] = c.range2[k];
      }
      box[0][k] = sector.x0, box[1][k] = sector.y0, box[2][k] = sector.x1, box[3][k] = sector.y1;
      grow(&within, sector);
    }
    auto area = [](const Aabb& b) { return max2(b.x1 - b.x0, 0.0) * max2(b.y1 - b.y0, 0.0); };
    return area(within) <= kCutShare * area(whole);
  }

  // Exchanges the cut sectors' boxes and reaches with the columns' (twice: back as they were).
  void swap_into(int count, SensorColumns* c) {
    double* cols[5] = {c->x0, c->y0, c->x1, c->y1, c->range2};
    for (int f = 0; f < 5; ++f)
      for (int k = 0; k < count; ++k) std::swap(cols[f][k], box[f][k]);
  }
};

// Every sensor's nearest distance, exact, in up to three passes. Each pass gathers what lies near
// the robot and takes the exact distances of the sensors not yet settled; a sensor is settled
// once nothing left ungathered could be nearer than its answer. A minimum over a superset holding
// every candidate that could win is the same minimum, bit for bit, so the passes choose only how
// much is gathered, never the answer.
//
//  - First, when worth it, each sensor over its sector cut at a predicted reach (CutPass). A
//    candidate whose box misses the cut sector's box, or lies farther than the reach, has no
//    point of the sector within the reach: an answer below the reach is final. So a dense crowd
//    costs about what a sparse one does: each sensor looks only as far as its own nearest thing.
//  - Then, for robots that see far (long-range IRs), all unsettled sensors over the square of the
//    first gathering radius about the centre; last, over the whole reach. An answer d with
//    d <= radius - |mount| is final: anything not gathered lies wholly outside the square of
//    half-side radius, hence farther than d from the apex.
void sensor_distances(iws_world& w, ThreadScratch& ts, size_t i, const RobotModel& m, const Vec& pos,
                      const Vec& u, const Vec& v, double* dist2) {
  SensorColumns c;
  place(m, ts.near.width, pos, u, v, &c);
  bool settled[IWS_MAX_SENSORS] = {};
  CutPass cut;
  const bool cut_first = cut.plan(m, c, w.state.robots[i].pub);
  double radii[3];
  int passes = 0;
  if (cut_first) radii[passes++] = cut.radius + 1e-9;
  if (m.near_radius < m.sense_radius) radii[passes++] = m.near_radius;
  radii[passes++] = m.sense_radius;
  for (int p = 0; p < passes; ++p) {
    const bool cutting = cut_first && p == 0;
    const bool* skip = p > 0 ? settled : nullptr;
    if (cutting) cut.swap_into(m.sensor_count, &c);
    // What the sensors' sectors cover: nothing outside can be a candidate of any of them.
    Aabb within{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < m.sensor_count; ++k)
      if (!skip || !skip[k])
        within = Aabb{min2(within.x0, c.x0[k]), min2(within.y0, c.y0[k]), max2(within.x1, c.x1[k]),
                      max2(within.y1, c.y1[k])};
    gather_near(w, ts, i, pos, radii[p], within);
    scan_all(ts.near, m, c, u, v, skip, dist2);
    if (cutting) cut.swap_into(m.sensor_count, &c);
    if (p + 1 == passes) break;
    bool all = true;
    for (int k = 0; k < m.sensor_count; ++k) {
      const double reach =
          cutting ? cut.reach[k] : radii[p] - m.lanes->at(SensorLanes::kMountDistance, k);
      // A nanometre of margin for the rounding of the rotated mount and of the boxes.
      const double sure = reach - 1e-9;
      settled[k] = settled[k] || (sure > 0 && dist2[k] <= sure * sure);
      all = all && settled[k];
    }
    if (all) return;
  }
}

void set_lanes(SensorLanes* out, const iws_robot_def& d) {
  SensorLanes& s = *out;
  s = SensorLanes{};
  using L = SensorLanes;
  for (int k = 0; k < d.sensor_count; ++k) {
    const iws_proximity_def& sd = d.sensors[k];
    const iws_proximity_model& md = sd.model;
    const double h = sd.cone * 0.5;
    s.at(L::kMx, k) = sd.x;
    s.at(L::kMy, k) = sd.y;
    s.at(L::kRx, k) = std::cos(sd.angle - h);
    s.at(L::kRy, k) = std::sin(sd.angle - h);
    s.at(L::kLx, k) = std::cos(sd.angle + h);
    s.at(L::kLy, k) = std::sin(sd.angle + h);
    s.at(L::kAx, k) = std::cos(sd.angle);
    s.at(L::kAy, k) = std::sin(sd.angle);
    s.at(L::kRange, k) = md.max_range;
    s.at(L::kNoReturn, k) = md.no_return;
    s.at(L::kMinRange, k) = md.min_range;
    s.at(L::kNoiseSd, k) = md.noise_sd;
    s.at(L::kNoiseRel, k) = md.noise_rel;
    s.at(L::kQuantum, k) = md.quantum;
    const double q = md.quantum, inv = q > 0 ? std::round(1.0 / q) : 0.0;
    s.at(L::kQuantumInverse, k) = q > 0 && q < 1 && std::fabs(1.0 / q - inv) < 1e-9 ? inv : 0.0;
    s.at(L::kDropout, k) = md.dropout;
    s.at(L::kMountDistance, k) = std::hypot(sd.x, sd.y);
    s.id[k] = sd.id;
    s.geometry[k] = sd.geometry;
    s.kind[k] = md.kind;
  }
}

}  // namespace iws
