// SPDX-License-Identifier: MIT
// The scan's passes four lanes at a time, for CPUs with AVX2 (see scan_kernels.hpp).
#include "scan_kernels.hpp"

#if IWS_X86_SIMD
namespace iws {
namespace scan {
namespace {

#define IWS_AVX2 __attribute__((target("avx2"), always_inline)) inline
IWS_AVX2 __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
IWS_AVX2 __m256d sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
IWS_AVX2 __m256d mul(__m256d a, __m256d b) { return _mm256_mul_pd(a, b); }
IWS_AVX2 __m256d lo(__m256d a, __m256d b) { return _mm256_min_pd(b, a); }  // min2(a, b)
IWS_AVX2 __m256d hi(__m256d a, __m256d b) { return _mm256_max_pd(b, a); }  // max2(a, b)
IWS_AVX2 __m256d le(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
IWS_AVX2 __m256d lt(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
#undef IWS_AVX2


}  // namespace

__attribute__((target("avx2"))) void place_avx2(const RobotModel& m, const Vec& pos, const Vec& u,
                                                const Vec& v, SensorColumns* c) {
  const SensorLanes& s = *m.lanes;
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
// wedge_segment_distance2 for the four pairs of a batch, lane by lane, with selects where it
// branches: the same IEEE operations in the same order, so the same bits (maxpd(a, b) is
// a > b ? a : b and minpd(a, b) is a < b ? a : b, which is what fmax and fmin give for the
// finite, nonzero-denominator values they are kept for).
__attribute__((target("avx2"))) void exact4(const PairBatch& b, int from, double out[4]) {
  // Lanes past the batch's last pair read as zeros (their results are dropped).
  const __m256i live =
      _mm256_cmpgt_epi64(_mm256_set1_epi64x(b.n - from), _mm256_setr_epi64x(0, 1, 2, 3));
  const __m256d px = _mm256_maskload_pd(b.px + from, live);
  const __m256d py = _mm256_maskload_pd(b.py + from, live);
  const __m256d rx = _mm256_maskload_pd(b.rx + from, live);
  const __m256d ry = _mm256_maskload_pd(b.ry + from, live);
  const __m256d lx = _mm256_maskload_pd(b.lx + from, live);
  const __m256d ly = _mm256_maskload_pd(b.ly + from, live);
  const __m256d ax = _mm256_maskload_pd(b.ax + from, live);
  const __m256d ay = _mm256_maskload_pd(b.ay + from, live);
  const __m256d bx = _mm256_maskload_pd(b.bx + from, live);
  const __m256d by = _mm256_maskload_pd(b.by + from, live);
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
  __m256d t = _mm256_blendv_pd(zero, _mm256_div_pd(along, len2),
                               _mm256_cmp_pd(len2, zero, _CMP_GT_OQ));
  t = _mm256_blendv_pd(t, one, _mm256_cmp_pd(t, one, _CMP_GT_OQ));
  t = _mm256_blendv_pd(t, zero, lt(t, zero));
  const __m256d dx = sub(px, add(Ax, mul(Ex, t))), dy = sub(py, add(Ay, mul(Ey, t)));
  const __m256d d2 = add(mul(dx, dx), mul(dy, dy));
  _mm256_storeu_pd(out, _mm256_blendv_pd(d2, _mm256_set1_pd(INFINITY), _mm256_or_pd(miss, empty)));
}

}  // namespace scan
}  // namespace iws
#endif
