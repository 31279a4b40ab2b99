// SPDX-License-Identifier: MIT
// The proximity scan (see sensor_scan.hpp). For each robot: place its sensors' apexes, cones and
// sector boxes at the pose; gather what lies near it once; test every gathered box against every
// sector (four sensors at a time where the CPU has AVX2), listing each sensor's candidates; then
// take exact distances only for the few candidates that could be nearest.
#include "sensor_scan.hpp"

#include <cmath>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define IWS_X86_SIMD 1
#endif

#include "world_impl.hpp"

namespace iws {
namespace {

constexpr int kLanes = SensorLanes::kLanes;
// m: how far outside a cone's edge a box must lie to be dropped before the exact distances.
constexpr double kConeMargin = 1e-9;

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
        const BodyView& body = w.views[(size_t)*r];
        if (!body.box.overlaps(box)) continue;
        if (body.radius > 0) {
          ns.disc_c[nd] = body.centre;
          ns.disc_r[nd] = body.radius;
          ns.disc_box[nd] = body.box;
          ++nd;
          continue;
        }
        for (int k = 0; k < 4; ++k) {
          const Vec& a = body.ring[k];
          const Vec& b = body.ring[(k + 1) & 3];
          put(a, b, Aabb::of_segment(a, b));
          ++n;
        }
      }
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

// One robot's sensors at its pose, as columns padded to whole groups of eight (world frame): the
// apex, the cone's edges, the sector's box and the squared range; then what the filter found.
// Lanes past the last sensor hold an empty box, which nothing meets.
struct SensorColumns {
  int groups = 0;  // of four; lanes up to the next multiple of eight are valid (empty or not)
  alignas(64) double px[IWS_MAX_SENSORS], py[IWS_MAX_SENSORS];  // apex (m)
  alignas(64) double rx[IWS_MAX_SENSORS], ry[IWS_MAX_SENSORS];  // clockwise edge (unit)
  alignas(64) double lx[IWS_MAX_SENSORS], ly[IWS_MAX_SENSORS];  // counter-clockwise edge (unit)
  alignas(64) double x0[IWS_MAX_SENSORS], y0[IWS_MAX_SENSORS];  // sector box (m)
  alignas(64) double x1[IWS_MAX_SENSORS], y1[IWS_MAX_SENSORS];
  alignas(64) double range2[IWS_MAX_SENSORS];                   // m^2
  int32_t count[IWS_MAX_SENSORS];  // candidates the last filter listed for each sensor

  Wedge wedge(int k) const { return Wedge{Vec(px[k], py[k]), Vec(rx[k], ry[k]), Vec(lx[k], ly[k])}; }
  Aabb reach(int k) const { return Aabb{x0[k], y0[k], x1[k], y1[k]}; }
  void empty_lane(int k) {
    x0[k] = y0[k] = INFINITY;
    x1[k] = y1[k] = -INFINITY;
    px[k] = py[k] = rx[k] = ry[k] = lx[k] = ly[k] = range2[k] = 0;
  }
};

// The columns at pose (pos, u, v). Both forms compute, lane by lane, exactly what the plain one
// writes out (Eigen's u * x + v * y is u.x * x + v.x * y per coordinate, and min2(a, b) is
// minpd(b, a)), so the wedges handed to the exact distances are the same bits either way.
void place_plain(const RobotModel& m, const Vec& pos, const Vec& u, const Vec& v, SensorColumns* c) {
  const SensorLanes& s = m.lanes;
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

#if IWS_X86_SIMD
#define IWS_AVX2 __attribute__((target("avx2"), always_inline)) inline
IWS_AVX2 __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
IWS_AVX2 __m256d sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
IWS_AVX2 __m256d mul(__m256d a, __m256d b) { return _mm256_mul_pd(a, b); }
IWS_AVX2 __m256d lo(__m256d a, __m256d b) { return _mm256_min_pd(b, a); }  // min2(a, b)
IWS_AVX2 __m256d hi(__m256d a, __m256d b) { return _mm256_max_pd(b, a); }  // max2(a, b)
IWS_AVX2 __m256d le(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
IWS_AVX2 __m256d lt(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
#undef IWS_AVX2

__attribute__((target("avx2"))) void place_avx2(const RobotModel& m, const Vec& pos, const Vec& u,
                                                const Vec& v, SensorColumns* c) {
  const SensorLanes& s = m.lanes;
  const __m256d ux = _mm256_set1_pd(u.x()), uy = _mm256_set1_pd(u.y());
  const __m256d vx = _mm256_set1_pd(v.x()), vy = _mm256_set1_pd(v.y());
  const __m256d ox = _mm256_set1_pd(pos.x()), oy = _mm256_set1_pd(pos.y());
  const __m256d zero = _mm256_setzero_pd();
  for (int g = 0; g < c->groups; ++g) {
    const int k = g * kLanes;
    const __m256d mx = _mm256_load_pd(s.col(SensorLanes::kMx, k));
    const __m256d my = _mm256_load_pd(s.col(SensorLanes::kMy, k));
    const __m256d rlx = _mm256_load_pd(s.col(SensorLanes::kRx, k));
    const __m256d rly = _mm256_load_pd(s.col(SensorLanes::kRy, k));
    const __m256d llx = _mm256_load_pd(s.col(SensorLanes::kLx, k));
    const __m256d lly = _mm256_load_pd(s.col(SensorLanes::kLy, k));
    const __m256d R = _mm256_load_pd(s.col(SensorLanes::kRange, k));
    const __m256d px = add(ox, add(mul(ux, mx), mul(vx, my)));
    const __m256d py = add(oy, add(mul(uy, mx), mul(vy, my)));
    const __m256d rx = add(mul(ux, rlx), mul(vx, rly)), ry = add(mul(uy, rlx), mul(vy, rly));
    const __m256d lx = add(mul(ux, llx), mul(vx, lly)), ly = add(mul(uy, llx), mul(vy, lly));
    // sector_box, four at a time.
    const __m256d trx = add(px, mul(rx, R)), tryy = add(py, mul(ry, R));
    const __m256d tlx = add(px, mul(lx, R)), tly = add(py, mul(ly, R));
    __m256d x0 = lo(lo(px, trx), tlx), x1 = hi(hi(px, trx), tlx);
    __m256d y0 = lo(lo(py, tryy), tly), y1 = hi(hi(py, tryy), tly);
    const __m256d ex = _mm256_and_pd(_mm256_and_pd(le(ry, zero), le(zero, ly)), R);  // +x
    const __m256d ey = _mm256_and_pd(_mm256_and_pd(le(zero, rx), le(lx, zero)), R);  // +y
    const __m256d wx = _mm256_and_pd(_mm256_and_pd(le(zero, ry), le(ly, zero)), R);  // -x
    const __m256d wy = _mm256_and_pd(_mm256_and_pd(le(rx, zero), le(zero, lx)), R);  // -y
    x1 = hi(x1, add(px, ex));
    y1 = hi(y1, add(py, ey));
    x0 = lo(x0, _mm256_sub_pd(px, wx));
    y0 = lo(y0, _mm256_sub_pd(py, wy));
    _mm256_store_pd(c->px + k, px), _mm256_store_pd(c->py + k, py);
    _mm256_store_pd(c->rx + k, rx), _mm256_store_pd(c->ry + k, ry);
    _mm256_store_pd(c->lx + k, lx), _mm256_store_pd(c->ly + k, ly);
    _mm256_store_pd(c->x0 + k, x0), _mm256_store_pd(c->y0 + k, y0);
    _mm256_store_pd(c->x1 + k, x1), _mm256_store_pd(c->y1 + k, y1);
    _mm256_store_pd(c->range2 + k, mul(R, R));
  }
}
#endif

#if IWS_X86_SIMD
__attribute__((target("avx512f"))) void place_avx512(const RobotModel& m, const Vec& pos,
                                                    const Vec& u, const Vec& v, SensorColumns* c);
#endif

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

// Lists, for every sensor k, the gathered segments j whose box meets its sector's box within
// range (the candidates), each with its bound: the squared distance from the apex to the box.
// The two forms perform the same IEEE operations (maxpd(a, b) is a > b ? a : b, as in
// box_distance2), so they list the same candidates with the same bounds; and the bounds only
// choose which exact distances are taken, never what those are.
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

#if IWS_X86_SIMD
__attribute__((target("avx2"))) void list_avx2(NearSet& ns, SensorColumns& c) {
  const __m256d zero = _mm256_setzero_pd();
  for (int g = 0; g < c.groups; ++g) {
    const int k = g * kLanes;
    const __m256d px = _mm256_load_pd(c.px + k), py = _mm256_load_pd(c.py + k);
    const __m256d rx0 = _mm256_load_pd(c.x0 + k), ry0 = _mm256_load_pd(c.y0 + k);
    const __m256d rx1 = _mm256_load_pd(c.x1 + k), ry1 = _mm256_load_pd(c.y1 + k);
    const __m256d r2 = _mm256_load_pd(c.range2 + k);
    const __m256d erx = _mm256_load_pd(c.rx + k), ery = _mm256_load_pd(c.ry + k);
    const __m256d elx = _mm256_load_pd(c.lx + k), ely = _mm256_load_pd(c.ly + k);
    const __m256d rx_up = le(zero, erx), ry_up = le(zero, ery);
    const __m256d lx_up = le(zero, elx), ly_up = le(zero, ely);
    const __m256d outside = _mm256_set1_pd(-kConeMargin);
    int32_t n[kLanes] = {0, 0, 0, 0};
    alignas(32) double d2s[kLanes];
    for (size_t j = 0; j < ns.count; ++j) {
      const __m256d x0 = _mm256_broadcast_sd(&ns.x0[j]), x1 = _mm256_broadcast_sd(&ns.x1[j]);
      const __m256d y0 = _mm256_broadcast_sd(&ns.y0[j]), y1 = _mm256_broadcast_sd(&ns.y1[j]);
      // Aabb::overlaps(reach) for the box first: most boxes meet none of the four sectors.
      __m256d keep = _mm256_and_pd(_mm256_cmp_pd(x0, rx1, _CMP_LE_OQ),
                                   _mm256_cmp_pd(rx0, x1, _CMP_LE_OQ));
      keep = _mm256_and_pd(keep, _mm256_and_pd(_mm256_cmp_pd(y0, ry1, _CMP_LE_OQ),
                                               _mm256_cmp_pd(ry0, y1, _CMP_LE_OQ)));
      if (_mm256_testz_pd(keep, keep)) continue;
      // Then within range.
      const __m256d ax0 = sub(x0, px), ax1 = sub(x1, px), ay0 = sub(y0, py), ay1 = sub(y1, py);
      const __m256d dx = _mm256_max_pd(_mm256_max_pd(ax0, sub(px, x1)), zero);
      const __m256d dy = _mm256_max_pd(_mm256_max_pd(ay0, sub(py, y1)), zero);
      const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
      keep = _mm256_and_pd(keep, _mm256_cmp_pd(d2, r2, _CMP_LE_OQ));
      // And not wholly outside either edge of the cone: the box corner farthest to the left of
      // r (to the right of l) is still more than kConeMargin outside. Such a segment's ends are
      // both outside that edge, which both exact distances answer with +inf (Ciber-Rato's rays
      // lie inside the cone too), so dropping it changes nothing; the margin dwarfs the
      // rounding of these few operations.
      const __m256d f1 = sub(mul(erx, _mm256_blendv_pd(ay0, ay1, rx_up)),
                             mul(ery, _mm256_blendv_pd(ax1, ax0, ry_up)));
      const __m256d f2 = sub(mul(_mm256_blendv_pd(ax0, ax1, ly_up), ely),
                             mul(_mm256_blendv_pd(ay1, ay0, lx_up), elx));
      keep = _mm256_andnot_pd(_mm256_or_pd(lt(f1, outside), lt(f2, outside)), keep);
      int mask = _mm256_movemask_pd(keep);
      _mm256_store_pd(d2s, d2);
      for (; mask != 0; mask &= mask - 1) {
        const int lane = __builtin_ctz((unsigned)mask);
        const size_t at = ns.list_at(k + lane) + (size_t)n[lane]++;
        ns.cand[at] = (int32_t)j;
        ns.cand_bound[at] = d2s[lane];
      }
    }
    for (int lane = 0; lane < kLanes; ++lane) c.count[k + lane] = n[lane];
  }
}
// GCC 12's AVX-512 intrinsics start from an undefined vector, which its own warnings then flag.
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
__attribute__((target("avx512f"), always_inline)) inline __m512d splat8(double v) {
  return _mm512_set1_pd(v);
}

// place_avx2 on eight lanes, where the CPU has AVX-512 (the same operations).
#define IWS_AVX512 __attribute__((target("avx512f"), always_inline)) inline
IWS_AVX512 __m512d add8(__m512d a, __m512d b) { return _mm512_add_pd(a, b); }
IWS_AVX512 __m512d mul8(__m512d a, __m512d b) { return _mm512_mul_pd(a, b); }
IWS_AVX512 __m512d lo8(__m512d a, __m512d b) { return _mm512_min_pd(b, a); }  // min2(a, b)
IWS_AVX512 __m512d hi8(__m512d a, __m512d b) { return _mm512_max_pd(b, a); }  // max2(a, b)
IWS_AVX512 __mmask8 le8(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
#undef IWS_AVX512

__attribute__((target("avx512f"))) void place_avx512(const RobotModel& m, const Vec& pos, const Vec& u,
                                                    const Vec& v, SensorColumns* c) {
  const SensorLanes& s = m.lanes;
  const __m512d ux = splat8(u.x()), uy = splat8(u.y());
  const __m512d vx = splat8(v.x()), vy = splat8(v.y());
  const __m512d ox = splat8(pos.x()), oy = splat8(pos.y());
  const __m512d zero = _mm512_setzero_pd();
  for (int k = 0; k < c->groups * kLanes; k += 8) {
    const __m512d mx = _mm512_load_pd(s.col(SensorLanes::kMx, k));
    const __m512d my = _mm512_load_pd(s.col(SensorLanes::kMy, k));
    const __m512d rlx = _mm512_load_pd(s.col(SensorLanes::kRx, k));
    const __m512d rly = _mm512_load_pd(s.col(SensorLanes::kRy, k));
    const __m512d llx = _mm512_load_pd(s.col(SensorLanes::kLx, k));
    const __m512d lly = _mm512_load_pd(s.col(SensorLanes::kLy, k));
    const __m512d R = _mm512_load_pd(s.col(SensorLanes::kRange, k));
    const __m512d px = add8(ox, add8(mul8(ux, mx), mul8(vx, my)));
    const __m512d py = add8(oy, add8(mul8(uy, mx), mul8(vy, my)));
    const __m512d rx = add8(mul8(ux, rlx), mul8(vx, rly)), ry = add8(mul8(uy, rlx), mul8(vy, rly));
    const __m512d lx = add8(mul8(ux, llx), mul8(vx, lly)), ly = add8(mul8(uy, llx), mul8(vy, lly));
    // sector_box, eight at a time.
    const __m512d trx = add8(px, mul8(rx, R)), tryy = add8(py, mul8(ry, R));
    const __m512d tlx = add8(px, mul8(lx, R)), tly = add8(py, mul8(ly, R));
    __m512d x0 = lo8(lo8(px, trx), tlx), x1 = hi8(hi8(px, trx), tlx);
    __m512d y0 = lo8(lo8(py, tryy), tly), y1 = hi8(hi8(py, tryy), tly);
    const __m512d ex = _mm512_maskz_mov_pd(le8(ry, zero) & le8(zero, ly), R);  // +x
    const __m512d ey = _mm512_maskz_mov_pd(le8(zero, rx) & le8(lx, zero), R);  // +y
    const __m512d wx = _mm512_maskz_mov_pd(le8(zero, ry) & le8(ly, zero), R);  // -x
    const __m512d wy = _mm512_maskz_mov_pd(le8(rx, zero) & le8(zero, lx), R);  // -y
    x1 = hi8(x1, add8(px, ex));
    y1 = hi8(y1, add8(py, ey));
    x0 = lo8(x0, _mm512_sub_pd(px, wx));
    y0 = lo8(y0, _mm512_sub_pd(py, wy));
    _mm512_store_pd(c->px + k, px), _mm512_store_pd(c->py + k, py);
    _mm512_store_pd(c->rx + k, rx), _mm512_store_pd(c->ry + k, ry);
    _mm512_store_pd(c->lx + k, lx), _mm512_store_pd(c->ly + k, ly);
    _mm512_store_pd(c->x0 + k, x0), _mm512_store_pd(c->y0 + k, y0);
    _mm512_store_pd(c->x1 + k, x1), _mm512_store_pd(c->y1 + k, y1);
    _mm512_store_pd(c->range2 + k, mul8(R, R));
  }
}

// list_avx2 with eight sensors a pass, where the CPU has AVX-512: the same tests in the same
// order, on eight lanes.
__attribute__((target("avx512f"))) void list_avx512(NearSet& ns, SensorColumns& c) {
  const __m512d zero = _mm512_setzero_pd(), outside = splat8(-kConeMargin);
  for (int k = 0; k < c.groups * kLanes; k += 8) {
    const __m512d px = _mm512_load_pd(c.px + k), py = _mm512_load_pd(c.py + k);
    const __m512d rx0 = _mm512_load_pd(c.x0 + k), ry0 = _mm512_load_pd(c.y0 + k);
    const __m512d rx1 = _mm512_load_pd(c.x1 + k), ry1 = _mm512_load_pd(c.y1 + k);
    const __m512d r2 = _mm512_load_pd(c.range2 + k);
    const __m512d erx = _mm512_load_pd(c.rx + k), ery = _mm512_load_pd(c.ry + k);
    const __m512d elx = _mm512_load_pd(c.lx + k), ely = _mm512_load_pd(c.ly + k);
    const __mmask8 rx_up = _mm512_cmp_pd_mask(zero, erx, _CMP_LE_OQ);
    const __mmask8 ry_up = _mm512_cmp_pd_mask(zero, ery, _CMP_LE_OQ);
    const __mmask8 lx_up = _mm512_cmp_pd_mask(zero, elx, _CMP_LE_OQ);
    const __mmask8 ly_up = _mm512_cmp_pd_mask(zero, ely, _CMP_LE_OQ);
    int32_t n[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    alignas(64) double d2s[8];
    for (size_t j = 0; j < ns.count; ++j) {
      const __m512d x0 = splat8(ns.x0[j]), x1 = splat8(ns.x1[j]);
      const __m512d y0 = splat8(ns.y0[j]), y1 = splat8(ns.y1[j]);
      __mmask8 keep = _mm512_cmp_pd_mask(x0, rx1, _CMP_LE_OQ) & _mm512_cmp_pd_mask(rx0, x1, _CMP_LE_OQ) &
                      _mm512_cmp_pd_mask(y0, ry1, _CMP_LE_OQ) & _mm512_cmp_pd_mask(ry0, y1, _CMP_LE_OQ);
      if (keep == 0) continue;
      const __m512d ax0 = _mm512_sub_pd(x0, px), ax1 = _mm512_sub_pd(x1, px);
      const __m512d ay0 = _mm512_sub_pd(y0, py), ay1 = _mm512_sub_pd(y1, py);
      const __m512d dx = _mm512_max_pd(_mm512_max_pd(ax0, _mm512_sub_pd(px, x1)), zero);
      const __m512d dy = _mm512_max_pd(_mm512_max_pd(ay0, _mm512_sub_pd(py, y1)), zero);
      const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
      keep &= _mm512_cmp_pd_mask(d2, r2, _CMP_LE_OQ);
      // _mm512_mask_blend_pd(m, a, b) is b where m is set: the corners of list_avx2's blendv.
      const __m512d f1 = _mm512_sub_pd(_mm512_mul_pd(erx, _mm512_mask_blend_pd(rx_up, ay0, ay1)),
                                       _mm512_mul_pd(ery, _mm512_mask_blend_pd(ry_up, ax1, ax0)));
      const __m512d f2 = _mm512_sub_pd(_mm512_mul_pd(_mm512_mask_blend_pd(ly_up, ax0, ax1), ely),
                                       _mm512_mul_pd(_mm512_mask_blend_pd(lx_up, ay1, ay0), elx));
      keep &= (__mmask8) ~(_mm512_cmp_pd_mask(f1, outside, _CMP_LT_OQ) |
                           _mm512_cmp_pd_mask(f2, outside, _CMP_LT_OQ));
      _mm512_store_pd(d2s, d2);
      for (unsigned mask = keep; mask != 0; mask &= mask - 1) {
        const int lane = __builtin_ctz(mask);
        const size_t at = ns.list_at(k + lane) + (size_t)n[lane]++;
        ns.cand[at] = (int32_t)j;
        ns.cand_bound[at] = d2s[lane];
      }
    }
    for (int lane = 0; lane < 8 && k + lane < IWS_MAX_SENSORS; ++lane) c.count[k + lane] = n[lane];
  }
}

#pragma GCC diagnostic pop
#endif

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
// that is nearer: exactly, in both geometries (Ciber-Rato's own formula is this one).
double nearest_disc2(const NearSet& ns, const SensorColumns& c, int k, double best2) {
  const Wedge wedge = c.wedge(k);
  const Aabb reach = c.reach(k);
  for (size_t d = 0; d < ns.disc_count; ++d) {
    const Aabb& box = ns.disc_box[d];
    if (box.overlaps(reach) && box_distance2(wedge.p, box) <= c.range2[k])
      best2 = min2(best2, wedge_disc_distance2(wedge, ns.disc_c[d], ns.disc_r[d]));
  }
  return best2;
}

#if IWS_X86_SIMD
// (sensor, segment) pairs waiting for their exact cone distance, gathered eight to a batch.
struct PairBatch {
  static constexpr int kSize = 8;
  alignas(64) double px[kSize], py[kSize], rx[kSize], ry[kSize], lx[kSize], ly[kSize];
  alignas(64) double ax[kSize], ay[kSize], bx[kSize], by[kSize];
  int sensor[kSize];
  int n = 0;
};

// wedge_segment_distance2 for the four pairs of a batch, lane by lane, with selects where it
// branches: the same IEEE operations in the same order, so the same bits (maxpd(a, b) is
// a > b ? a : b and minpd(a, b) is a < b ? a : b, which is what fmax and fmin give for the
// finite, nonzero-denominator values they are kept for).
__attribute__((target("avx2"))) void exact4(const PairBatch& b, int from, double out[4]) {
  // Lanes past the batch's last pair read as zeros (their results are dropped).
  const __m256i live = _mm256_cmpgt_epi64(_mm256_set1_epi64x(b.n - from), _mm256_setr_epi64x(0, 1, 2, 3));
  const __m256d px = _mm256_maskload_pd(b.px + from, live), py = _mm256_maskload_pd(b.py + from, live);
  const __m256d rx = _mm256_maskload_pd(b.rx + from, live), ry = _mm256_maskload_pd(b.ry + from, live);
  const __m256d lx = _mm256_maskload_pd(b.lx + from, live), ly = _mm256_maskload_pd(b.ly + from, live);
  const __m256d ax = _mm256_maskload_pd(b.ax + from, live), ay = _mm256_maskload_pd(b.ay + from, live);
  const __m256d bx = _mm256_maskload_pd(b.bx + from, live), by = _mm256_maskload_pd(b.by + from, live);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d dax = sub(ax, px), day = sub(ay, py), dbx = sub(bx, px), dby = sub(by, py);
  // f1 = cross(r, d) >= 0: left of r; f2 = cross(d, l) >= 0: right of l.
  const __m256d f1a = sub(mul(rx, day), mul(ry, dax)), f1b = sub(mul(rx, dby), mul(ry, dbx));
  const __m256d f2a = sub(mul(dax, ly), mul(day, lx)), f2b = sub(mul(dbx, ly), mul(dby, lx));
  const __m256d n1a = lt(f1a, zero), n1b = lt(f1b, zero), n2a = lt(f2a, zero), n2b = lt(f2b, zero);
  const __m256d miss = _mm256_or_pd(_mm256_and_pd(n1a, n1b), _mm256_and_pd(n2a, n2b));
  const __m256d q1 = _mm256_div_pd(f1a, sub(f1a, f1b)), q2 = _mm256_div_pd(f2a, sub(f2a, f2b));
  __m256d t0 = zero, t1 = one;
  t0 = _mm256_blendv_pd(t0, _mm256_max_pd(t0, q1), n1a);
  t1 = _mm256_blendv_pd(t1, _mm256_min_pd(t1, q1), _mm256_andnot_pd(n1a, n1b));
  t0 = _mm256_blendv_pd(t0, _mm256_max_pd(t0, q2), n2a);
  t1 = _mm256_blendv_pd(t1, _mm256_min_pd(t1, q2), _mm256_andnot_pd(n2a, n2b));
  const __m256d empty = _mm256_cmp_pd(t0, t1, _CMP_GT_OQ);
  // The clipped segment [A, B] = [a + e t0, a + e t1], then point_segment_distance2(p, A, B).
  const __m256d ex = sub(bx, ax), ey = sub(by, ay);
  const __m256d Ax = add(ax, mul(ex, t0)), Ay = add(ay, mul(ey, t0));
  const __m256d Bx = add(ax, mul(ex, t1)), By = add(ay, mul(ey, t1));
  const __m256d Ex = sub(Bx, Ax), Ey = sub(By, Ay);
  const __m256d len2 = add(mul(Ex, Ex), mul(Ey, Ey));
  const __m256d along = add(mul(sub(px, Ax), Ex), mul(sub(py, Ay), Ey));
  __m256d t = _mm256_blendv_pd(zero, _mm256_div_pd(along, len2), _mm256_cmp_pd(len2, zero, _CMP_GT_OQ));
  t = _mm256_blendv_pd(_mm256_blendv_pd(t, one, _mm256_cmp_pd(t, one, _CMP_GT_OQ)), zero, lt(t, zero));
  const __m256d dx = sub(px, add(Ax, mul(Ex, t))), dy = sub(py, add(Ay, mul(Ey, t)));
  const __m256d d2 = add(mul(dx, dx), mul(dy, dy));
  _mm256_storeu_pd(out, _mm256_blendv_pd(d2, _mm256_set1_pd(INFINITY), _mm256_or_pd(miss, empty)));
}

#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// exact4 on eight lanes, where the CPU has AVX-512: the same operations, with mask registers for
// the selects (_mm512_mask_blend_pd(m, a, b) is b where m is set, as blendv(a, b, m)).
__attribute__((target("avx512f"))) void exact8(const PairBatch& b, double out[8]) {
  // Lanes past the batch's last pair read as zeros (their results are dropped).
  const __mmask8 live = (__mmask8)((1u << b.n) - 1);
  const __m512d px = _mm512_maskz_load_pd(live, b.px), py = _mm512_maskz_load_pd(live, b.py);
  const __m512d rx = _mm512_maskz_load_pd(live, b.rx), ry = _mm512_maskz_load_pd(live, b.ry);
  const __m512d lx = _mm512_maskz_load_pd(live, b.lx), ly = _mm512_maskz_load_pd(live, b.ly);
  const __m512d ax = _mm512_maskz_load_pd(live, b.ax), ay = _mm512_maskz_load_pd(live, b.ay);
  const __m512d bx = _mm512_maskz_load_pd(live, b.bx), by = _mm512_maskz_load_pd(live, b.by);
  const __m512d zero = _mm512_setzero_pd(), one = splat8(1.0);
  const __m512d dax = _mm512_sub_pd(ax, px), day = _mm512_sub_pd(ay, py);
  const __m512d dbx = _mm512_sub_pd(bx, px), dby = _mm512_sub_pd(by, py);
  const __m512d f1a = _mm512_sub_pd(_mm512_mul_pd(rx, day), _mm512_mul_pd(ry, dax));
  const __m512d f1b = _mm512_sub_pd(_mm512_mul_pd(rx, dby), _mm512_mul_pd(ry, dbx));
  const __m512d f2a = _mm512_sub_pd(_mm512_mul_pd(dax, ly), _mm512_mul_pd(day, lx));
  const __m512d f2b = _mm512_sub_pd(_mm512_mul_pd(dbx, ly), _mm512_mul_pd(dby, lx));
  const __mmask8 n1a = _mm512_cmp_pd_mask(f1a, zero, _CMP_LT_OQ);
  const __mmask8 n1b = _mm512_cmp_pd_mask(f1b, zero, _CMP_LT_OQ);
  const __mmask8 n2a = _mm512_cmp_pd_mask(f2a, zero, _CMP_LT_OQ);
  const __mmask8 n2b = _mm512_cmp_pd_mask(f2b, zero, _CMP_LT_OQ);
  const __mmask8 miss = (__mmask8)((n1a & n1b) | (n2a & n2b));
  const __m512d q1 = _mm512_div_pd(f1a, _mm512_sub_pd(f1a, f1b));
  const __m512d q2 = _mm512_div_pd(f2a, _mm512_sub_pd(f2a, f2b));
  __m512d t0 = zero, t1 = one;
  t0 = _mm512_mask_blend_pd(n1a, t0, _mm512_max_pd(t0, q1));
  t1 = _mm512_mask_blend_pd((__mmask8)(~n1a & n1b), t1, _mm512_min_pd(t1, q1));
  t0 = _mm512_mask_blend_pd(n2a, t0, _mm512_max_pd(t0, q2));
  t1 = _mm512_mask_blend_pd((__mmask8)(~n2a & n2b), t1, _mm512_min_pd(t1, q2));
  const __mmask8 empty = _mm512_cmp_pd_mask(t0, t1, _CMP_GT_OQ);
  const __m512d ex = _mm512_sub_pd(bx, ax), ey = _mm512_sub_pd(by, ay);
  const __m512d Ax = _mm512_add_pd(ax, _mm512_mul_pd(ex, t0)), Ay = _mm512_add_pd(ay, _mm512_mul_pd(ey, t0));
  const __m512d Bx = _mm512_add_pd(ax, _mm512_mul_pd(ex, t1)), By = _mm512_add_pd(ay, _mm512_mul_pd(ey, t1));
  const __m512d Ex = _mm512_sub_pd(Bx, Ax), Ey = _mm512_sub_pd(By, Ay);
  const __m512d len2 = _mm512_add_pd(_mm512_mul_pd(Ex, Ex), _mm512_mul_pd(Ey, Ey));
  const __m512d along = _mm512_add_pd(_mm512_mul_pd(_mm512_sub_pd(px, Ax), Ex),
                                      _mm512_mul_pd(_mm512_sub_pd(py, Ay), Ey));
  __m512d t = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(len2, zero, _CMP_GT_OQ), zero,
                                   _mm512_div_pd(along, len2));
  t = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(t, one, _CMP_GT_OQ), t, one);
  t = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(t, zero, _CMP_LT_OQ), t, zero);
  const __m512d dx = _mm512_sub_pd(px, _mm512_add_pd(Ax, _mm512_mul_pd(Ex, t)));
  const __m512d dy = _mm512_sub_pd(py, _mm512_add_pd(Ay, _mm512_mul_pd(Ey, t)));
  const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
  _mm512_store_pd(out, _mm512_mask_blend_pd((__mmask8)(miss | empty), d2, splat8(INFINITY)));
}
#pragma GCC diagnostic pop

// The exact distance of every candidate of every cone sensor, in batches of eight (one AVX-512
// pass or two AVX2 ones), folded into best2 (the same minimum as nearest_segment2's: over all
// candidates instead of the unpruned ones).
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
    for (int lane = 0; lane < b.n; ++lane) best2[b.sensor[lane]] = min2(best2[b.sensor[lane]], out[lane]);
    b.n = 0;
  };
  for (int k = 0; k < count; ++k) {
    if ((skip && skip[k]) || g.geometry[k] != IWS_GEOMETRY_CONE) continue;
    const int32_t* cj = &ns.cand[ns.list_at(k)];
    for (int32_t q = 0; q < c.count[k]; ++q) {
      const Vec& a = ns.a[(size_t)cj[q]];
      const Vec& e = ns.b[(size_t)cj[q]];
      const int lane = b.n++;
      b.px[lane] = c.px[k], b.py[lane] = c.py[k], b.rx[lane] = c.rx[k], b.ry[lane] = c.ry[k];
      b.lx[lane] = c.lx[k], b.ly[lane] = c.ly[k];
      b.ax[lane] = a.x(), b.ay[lane] = a.y(), b.bx[lane] = e.x(), b.by[lane] = e.y();
      b.sensor[lane] = k;
      if (b.n == PairBatch::kSize) flush();
    }
  }
  if (b.n > 0) flush();
}
#endif

// Every sensor's squared distance over what gather_near last gathered, except those `skip` marks
// (nullptr: none).
void scan(NearSet& ns, const RobotModel& m, SensorColumns& c, const Vec& u, const Vec& v,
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
    cone_segments_wide(ns, c, m.lanes, count, skip, ns.width, best2);
  }
#else
  list_plain(ns, c);
#endif
  for (int k = 0; k < count; ++k) {
    if (skip && skip[k]) continue;
    // The AVX2 pass did the cone sensors' segments; Ciber-Rato's rays are done here.
    if (!wide || m.lanes.geometry[k] != IWS_GEOMETRY_CONE)
      best2[k] = nearest_segment2(ns, c, k, m.lanes, u, v);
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

// Every sensor's nearest distance, exact. With near_radius < sense_radius, a first pass over what
// lies within near_radius of the centre settles each sensor whose answer d has d <= near_radius -
// |mount|: anything not gathered lies wholly outside the square of half-side near_radius, hence
// farther than near_radius from the centre and than d from the apex, so it cannot be nearer. The
// others are scanned again over everything within sense_radius. A minimum over a superset holding
// every candidate that could win is the same minimum, bit for bit.
void sensor_distances(iws_world& w, size_t i, const RobotModel& m, const Vec& pos, const Vec& u,
                      const Vec& v, double* dist2) {
  SensorColumns c;
  place(m, w.near.width, pos, u, v, &c);
  bool settled[IWS_MAX_SENSORS];
  const bool two_pass = m.near_radius < m.sense_radius;
  if (two_pass) {
    gather_near(w, i, pos, m.near_radius);
    scan(w.near, m, c, u, v, nullptr, dist2);
    bool all = true;
    for (int k = 0; k < m.sensor_count; ++k) {
      // A nanometre of margin for the rounding of the rotated mount and of the boxes.
      const double sure = m.near_radius - m.sensors[k].mount_distance - 1e-9;
      settled[k] = sure > 0 && dist2[k] <= sure * sure;
      all = all && settled[k];
    }
    if (all) return;
  }
  gather_near(w, i, pos, m.sense_radius);
  scan(w.near, m, c, u, v, two_pass ? settled : nullptr, dist2);
}

void set_lanes(RobotModel* m, const SensorGeom* geoms) {
  SensorLanes& s = m->lanes;
  for (int k = 0; k < IWS_MAX_SENSORS; ++k) {
    const bool used = k < m->sensor_count;
    const SensorGeom& g = geoms[used ? k : 0];
    s.at(SensorLanes::kMx, k) = used ? g.mount.x() : 0;
    s.at(SensorLanes::kMy, k) = used ? g.mount.y() : 0;
    s.at(SensorLanes::kRx, k) = used ? g.r.x() : 0;
    s.at(SensorLanes::kRy, k) = used ? g.r.y() : 0;
    s.at(SensorLanes::kLx, k) = used ? g.l.x() : 0;
    s.at(SensorLanes::kLy, k) = used ? g.l.y() : 0;
    s.at(SensorLanes::kRange, k) = used ? g.range : 0;
    s.at(SensorLanes::kNoReturn, k) = used ? g.no_return : 0;
    s.at(SensorLanes::kAx, k) = used ? g.axis.x() : 0;
    s.at(SensorLanes::kAy, k) = used ? g.axis.y() : 0;
    s.at(SensorLanes::kMinRange, k) = used ? g.min_range : 0;
    s.at(SensorLanes::kNoiseSd, k) = used ? g.noise_sd : 0;
    s.at(SensorLanes::kNoiseRel, k) = used ? g.noise_rel : 0;
    s.at(SensorLanes::kQuantum, k) = used ? g.quantum : 0;
    s.at(SensorLanes::kQuantumInverse, k) = used ? g.quantum_inverse : 0;
    s.at(SensorLanes::kDropout, k) = used ? g.dropout : 0;
    s.id[k] = used ? g.id : 0;
    s.geometry[k] = used ? g.geometry : IWS_GEOMETRY_CONE;
    s.kind[k] = used ? g.kind : IWS_OUTPUT_DISTANCE;
  }
}

}  // namespace iws
