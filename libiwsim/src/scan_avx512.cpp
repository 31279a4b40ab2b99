// SPDX-License-Identifier: MIT
// The scan's passes eight lanes at a time, for CPUs with AVX-512 (see scan_kernels.hpp): the AVX2
// forms' operations, with mask registers for the selects.
#include "scan_kernels.hpp"

#if IWS_X86_SIMD
namespace iws {
namespace scan {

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

__attribute__((target("avx512f"))) void place_avx512(const RobotModel& m, const Vec& pos,
                                                    const Vec& u, const Vec& v, SensorColumns* c) {
  const SensorLanes& s = *m.lanes;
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
      __mmask8 keep = _mm512_cmp_pd_mask(x0, rx1, _CMP_LE_OQ) &
                      _mm512_cmp_pd_mask(rx0, x1, _CMP_LE_OQ) &
                      _mm512_cmp_pd_mask(y0, ry1, _CMP_LE_OQ) &
                      _mm512_cmp_pd_mask(ry0, y1, _CMP_LE_OQ);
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
  const __m512d Ax = _mm512_add_pd(ax, _mm512_mul_pd(ex, t0));
  const __m512d Ay = _mm512_add_pd(ay, _mm512_mul_pd(ey, t0));
  const __m512d Bx = _mm512_add_pd(ax, _mm512_mul_pd(ex, t1));
  const __m512d By = _mm512_add_pd(ay, _mm512_mul_pd(ey, t1));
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

}  // namespace scan
}  // namespace iws
#endif
