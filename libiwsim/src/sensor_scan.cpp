// SPDX-License-Identifier: MIT
// The proximity scan (see sensor_scan.hpp). For each robot: gather what lies near it once, then
// for each sensor filter the gathered boxes against the sensor's sector (two at a time), and take
// exact distances only for the few candidates that could be nearest.
#include "sensor_scan.hpp"

#include <cmath>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define IWS_X86_SIMD 1
#endif

#include "world_impl.hpp"

namespace iws {
namespace {

inline double min2(double a, double b) { return b < a ? b : a; }
inline double max2(double a, double b) { return b > a ? b : a; }

// Gathers the wall edges and the edges of other bodies that any sensor of robot i could see:
// everything whose box meets the square of side 2 * radius around its centre. Appends without
// branches (write slot n, then n += keep), since whether a box meets the square is unpredictable.
void gather_near(iws_world& w, size_t i, const Vec& centre, double radius) {
  NearSet& ns = w.near;
  const Aabb box{centre.x() - radius, centre.y() - radius, centre.x() + radius,
                 centre.y() + radius};
  size_t n = 0, nd = 0;
  auto put = [&](const Vec& a, const Vec& b, const Aabb& eb) {
    ns.x0[n] = eb.x0;
    ns.y0[n] = eb.y0;
    ns.x1[n] = eb.x1;
    ns.y1[n] = eb.y1;
    ns.a[n] = a;
    ns.b[n] = b;
  };
  // Walls: the one list of the sensing index's cell that holds the centre.
  const SenseIndex& si = w.sensing;
  int cx, cy, cx1, cy1;
  si.shape.range(Aabb{centre.x(), centre.y(), centre.x(), centre.y()}, &cx, &cy, &cx1, &cy1);
  const int cell = cy * si.shape.nx + cx;
  const StaticIndex& st = w.statics;
  for (const int32_t* e = si.cells.begin(cell); e != si.cells.end(cell); ++e) {
    const Aabb& eb = st.edge_boxes[(size_t)*e];
    put(st.edges[(size_t)*e].a, st.edges[(size_t)*e].b, eb);
    n += eb.overlaps(box);
  }
  // Bodies: at most 2 x 2 cells of the dynamic index.
  int ix0, iy0, ix1, iy1;
  w.bodies.shape().range(box, &ix0, &iy0, &ix1, &iy1);
  w.robot_seen.next();
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int c = iy * w.bodies.shape().nx + ix;
      for (const int32_t* r = w.bodies.begin(c); r != w.bodies.end(c); ++r) {
        if ((size_t)*r == i || !w.robot_seen.first_visit(*r)) continue;
        const Obb& body = w.scratch[(size_t)*r].next;
        if (!body.box.overlaps(box)) continue;
        if (body.radius > 0) {
          ns.disc_c[nd] = body.centre;
          ns.disc_r[nd] = body.radius;
          ns.disc_box[nd] = body.box;
          ++nd;
          continue;
        }
        for (int k = 0; k < 4; ++k) {
          Vec a, b;
          body.edge(k, &a, &b);
          put(a, b, Aabb::of_segment(a, b));
          ++n;
        }
      }
    }
  // The padding slots: boxes no sector meets (every comparison with them is false), so the
  // filter may read segments two or four at a time.
  for (size_t p = n; p < n + NearSet::kPad; ++p) {
    ns.x0[p] = ns.y0[p] = INFINITY;
    ns.x1[p] = ns.y1[p] = -INFINITY;
  }
  ns.count = n;
  ns.disc_count = nd;
}

// The exact bounding box of a sensor's sector (apex p, edges r and l, radius R).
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
  const double px = R * (double)((wg.r.y() <= 0) & (wg.l.y() >= 0));  // +x
  const double py = R * (double)((wg.r.x() >= 0) & (wg.l.x() <= 0));  // +y
  const double nx = R * (double)((wg.r.y() >= 0) & (wg.l.y() <= 0));  // -x
  const double ny = R * (double)((wg.r.x() <= 0) & (wg.l.x() >= 0));  // -y
  b.x1 = max2(b.x1, wg.p.x() + px);
  b.y1 = max2(b.y1, wg.p.y() + py);
  b.x0 = min2(b.x0, wg.p.x() - nx);
  b.y0 = min2(b.y0, wg.p.y() - ny);
  return b;
}

// Writes bound[j] for every gathered segment: its box's squared distance from the apex p when the
// box meets `reach` and lies within range (a candidate), +inf otherwise. Returns the least bound.
// Three forms of the same IEEE operations (maxpd(a, b) is a > b ? a : b, as in box_distance2):
// four boxes at a time where the CPU has AVX2, two with SSE2, one otherwise. They give the same
// bounds, and the bounds only choose which exact distances are taken, never what they are.
double filter_plain(NearSet& ns, const Vec& p, const Aabb& reach, double range2) {
  double least = INFINITY;
  for (size_t j = 0; j < ns.count; ++j) {
    const Aabb box{ns.x0[j], ns.y0[j], ns.x1[j], ns.y1[j]};
    const double d2 = box_distance2(p, box);
    ns.bound[j] = box.overlaps(reach) & (d2 <= range2) ? d2 : INFINITY;
    least = min2(least, ns.bound[j]);
  }
  return least;
}

#if IWS_X86_SIMD
double filter_sse2(NearSet& ns, const Vec& p, const Aabb& reach, double range2) {
  const __m128d px = _mm_set1_pd(p.x()), py = _mm_set1_pd(p.y());
  const __m128d rx0 = _mm_set1_pd(reach.x0), ry0 = _mm_set1_pd(reach.y0);
  const __m128d rx1 = _mm_set1_pd(reach.x1), ry1 = _mm_set1_pd(reach.y1);
  const __m128d r2 = _mm_set1_pd(range2), zero = _mm_setzero_pd(), inf = _mm_set1_pd(INFINITY);
  __m128d least = inf;
  for (size_t j = 0; j < ns.count; j += 2) {  // may end in the padding
    const __m128d x0 = _mm_loadu_pd(&ns.x0[j]), x1 = _mm_loadu_pd(&ns.x1[j]);
    const __m128d y0 = _mm_loadu_pd(&ns.y0[j]), y1 = _mm_loadu_pd(&ns.y1[j]);
    const __m128d dx = _mm_max_pd(_mm_max_pd(_mm_sub_pd(x0, px), _mm_sub_pd(px, x1)), zero);
    const __m128d dy = _mm_max_pd(_mm_max_pd(_mm_sub_pd(y0, py), _mm_sub_pd(py, y1)), zero);
    const __m128d d2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
    __m128d keep = _mm_and_pd(_mm_cmple_pd(x0, rx1), _mm_cmple_pd(rx0, x1));
    keep = _mm_and_pd(keep, _mm_and_pd(_mm_cmple_pd(y0, ry1), _mm_cmple_pd(ry0, y1)));
    keep = _mm_and_pd(keep, _mm_cmple_pd(d2, r2));
    const __m128d b = _mm_or_pd(_mm_and_pd(keep, d2), _mm_andnot_pd(keep, inf));
    _mm_storeu_pd(&ns.bound[j], b);
    least = _mm_min_pd(least, b);
  }
  return min2(_mm_cvtsd_f64(least), _mm_cvtsd_f64(_mm_unpackhi_pd(least, least)));
}

__attribute__((target("avx2"))) double filter_avx2(NearSet& ns, const Vec& p, const Aabb& reach,
                                                    double range2) {
  const __m256d px = _mm256_set1_pd(p.x()), py = _mm256_set1_pd(p.y());
  const __m256d rx0 = _mm256_set1_pd(reach.x0), ry0 = _mm256_set1_pd(reach.y0);
  const __m256d rx1 = _mm256_set1_pd(reach.x1), ry1 = _mm256_set1_pd(reach.y1);
  const __m256d r2 = _mm256_set1_pd(range2), zero = _mm256_setzero_pd();
  const __m256d inf = _mm256_set1_pd(INFINITY);
  __m256d least = inf;
  for (size_t j = 0; j < ns.count; j += 4) {  // may end in the padding
    const __m256d x0 = _mm256_loadu_pd(&ns.x0[j]), x1 = _mm256_loadu_pd(&ns.x1[j]);
    const __m256d y0 = _mm256_loadu_pd(&ns.y0[j]), y1 = _mm256_loadu_pd(&ns.y1[j]);
    const __m256d dx =
        _mm256_max_pd(_mm256_max_pd(_mm256_sub_pd(x0, px), _mm256_sub_pd(px, x1)), zero);
    const __m256d dy =
        _mm256_max_pd(_mm256_max_pd(_mm256_sub_pd(y0, py), _mm256_sub_pd(py, y1)), zero);
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    __m256d keep = _mm256_and_pd(_mm256_cmp_pd(x0, rx1, _CMP_LE_OQ), _mm256_cmp_pd(rx0, x1, _CMP_LE_OQ));
    keep = _mm256_and_pd(keep, _mm256_and_pd(_mm256_cmp_pd(y0, ry1, _CMP_LE_OQ),
                                             _mm256_cmp_pd(ry0, y1, _CMP_LE_OQ)));
    keep = _mm256_and_pd(keep, _mm256_cmp_pd(d2, r2, _CMP_LE_OQ));
    const __m256d b = _mm256_blendv_pd(inf, d2, keep);
    _mm256_storeu_pd(&ns.bound[j], b);
    least = _mm256_min_pd(least, b);
  }
  const __m128d half = _mm_min_pd(_mm256_castpd256_pd128(least), _mm256_extractf128_pd(least, 1));
  return min2(_mm_cvtsd_f64(half), _mm_cvtsd_f64(_mm_unpackhi_pd(half, half)));
}
#endif

double filter_candidates(NearSet& ns, const Vec& p, const Aabb& reach, double range2) {
#if IWS_X86_SIMD
  if (ns.width == NearSet::kWide4) return filter_avx2(ns, p, reach, range2);
  if (ns.width == NearSet::kWide2) return filter_sse2(ns, p, reach, range2);
#endif
  return filter_plain(ns, p, reach, range2);
}

// The squared distance from a sensor's apex to the nearest gathered segment or disc inside its
// sector and range (+inf: none). Squared distances throughout, the root taken by the caller
// (sqrt is monotonic and correctly rounded, so that equals the minimum of the roots bit for bit).
double sensor_distance2(NearSet& ns, const SensorGeom& g, const Wedge& wedge, const Vec& axis) {
  const Aabb reach = sector_box(wedge, g.range);
  const double range2 = g.range * g.range;
  auto exact = [&](size_t j) {
    return g.geometry == IWS_GEOMETRY_CIBERRATO
               ? ciberrato_segment_distance2(wedge, axis, ns.a[j], ns.b[j])
               : wedge_segment_distance2(wedge, ns.a[j], ns.b[j]);
  };
  double best2 = INFINITY;
  const double least = ns.count > 0 ? filter_candidates(ns, wedge.p, reach, range2) : INFINITY;
  if (least < INFINITY) {
    // A box's distance bounds its segment's from below (and Ciber-Rato's rays are longer still):
    // the candidate with the nearest box first, then only those whose box is nearer than the
    // best so far. Skipping one whose bound is not below the best cannot change the minimum.
    const double* bound = ns.bound.data();
    size_t first = 0;
    while (bound[first] != least) ++first;
    best2 = exact(first);
    for (size_t j = 0; j < ns.count; ++j)
      if (bound[j] < best2 && j != first) best2 = min2(best2, exact(j));
  }
  // Disc bodies: exactly, in both geometries (Ciber-Rato's own formula is this one).
  for (size_t k = 0; k < ns.disc_count; ++k) {
    const Aabb& box = ns.disc_box[k];
    if (box.overlaps(reach) && box_distance2(wedge.p, box) <= range2)
      best2 = min2(best2, wedge_disc_distance2(wedge, ns.disc_c[k], ns.disc_r[k]));
  }
  return best2;
}

}  // namespace

NearSet::Width NearSet::widest() {
#if IWS_X86_SIMD
  if (__builtin_cpu_supports("avx2")) return kWide4;
  return kWide2;
#else
  return kPlain;
#endif
}

void NearSet::reserve(size_t segments, size_t discs) {
  for (std::vector<double>* col : {&x0, &y0, &x1, &y1, &bound}) col->resize(segments + kPad);
  a.resize(segments);
  b.resize(segments);
  disc_c.resize(discs);
  disc_r.resize(discs);
  disc_box.resize(discs);
}

// Every sensor's nearest distance, exact. With near_radius < sense_radius, a first pass over what
// lies within near_radius of the centre settles each sensor whose answer d has d <= near_radius -
// |mount|: anything not gathered lies wholly outside the square of half-side near_radius, hence
// farther than near_radius from the centre and than d from the apex, so it cannot be nearer. The
// others are scanned again over everything within sense_radius. A minimum over a superset holding
// every candidate that could win is the same minimum, bit for bit.
void sensor_distances(iws_world& w, size_t i, const RobotModel& m, const Vec& pos, const Vec& u,
                      const Vec& v, double* dist2) {
  auto to_world = [&](const Vec& local) { return u * local.x() + v * local.y(); };
  Wedge wedges[IWS_MAX_SENSORS];
  Vec axes[IWS_MAX_SENSORS];
  for (int k = 0; k < m.sensor_count; ++k) {
    const SensorGeom& g = m.sensors[k];
    wedges[k] = Wedge{pos + to_world(g.mount), to_world(g.r), to_world(g.l)};
    axes[k] = to_world(g.axis);
  }
  bool settled[IWS_MAX_SENSORS];
  bool all = true;
  const bool two_pass = m.near_radius < m.sense_radius;
  if (two_pass) {
    gather_near(w, i, pos, m.near_radius);
    for (int k = 0; k < m.sensor_count; ++k) {
      dist2[k] = sensor_distance2(w.near, m.sensors[k], wedges[k], axes[k]);
      // A nanometre of margin for the rounding of the rotated mount and of the boxes.
      const double sure = m.near_radius - m.sensors[k].mount_distance - 1e-9;
      settled[k] = sure > 0 && dist2[k] <= sure * sure;
      all = all && settled[k];
    }
    if (all) return;
  }
  gather_near(w, i, pos, m.sense_radius);
  for (int k = 0; k < m.sensor_count; ++k)
    if (!two_pass || !settled[k]) dist2[k] = sensor_distance2(w.near, m.sensors[k], wedges[k], axes[k]);
}

}  // namespace iws
