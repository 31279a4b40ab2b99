// SPDX-License-Identifier: MIT
// The sensor scan's inner passes, which sensor_scan.cpp runs for each robot: place its sensors at
// its pose, list each sensor's candidate segments, take the exact cone distances of (sensor,
// segment) pairs. Each pass has a plain form, the reference, and on x86 AVX2 and AVX-512 forms
// (scan_avx2.cpp, scan_avx512.cpp) chosen at run time by NearSet::width. All forms perform the
// same IEEE operations in the same order, so they give the same bits (tests/scan_test.cpp).
#pragma once
#include <cstdint>

#include "sensor_scan.hpp"
#include "world_impl.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define IWS_X86_SIMD 1
#endif

namespace iws {
namespace scan {

constexpr int kLanes = SensorLanes::kLanes;
// m: how far outside a cone's edge a box must lie to be dropped before the exact distances.
constexpr double kConeMargin = 1e-9;

inline double min2(double a, double b) { return b < a ? b : a; }
inline double max2(double a, double b) { return b > a ? b : a; }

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

  Wedge wedge(int k) const {
    return Wedge{Vec(px[k], py[k]), Vec(rx[k], ry[k]), Vec(lx[k], ly[k])};
  }
  Aabb reach(int k) const { return Aabb{x0[k], y0[k], x1[k], y1[k]}; }
  void empty_lane(int k) {
    x0[k] = y0[k] = INFINITY;
    x1[k] = y1[k] = -INFINITY;
    px[k] = py[k] = rx[k] = ry[k] = lx[k] = ly[k] = range2[k] = 0;
  }
};

// (sensor, segment) pairs waiting for their exact cone distance, gathered eight to a batch. Lanes
// from n on are not read (the wide passes load them as zeros and drop their results).
struct PairBatch {
  static constexpr int kSize = 8;
  alignas(64) double px[kSize], py[kSize], rx[kSize], ry[kSize], lx[kSize], ly[kSize];
  alignas(64) double ax[kSize], ay[kSize], bx[kSize], by[kSize];
  int sensor[kSize];
  int n = 0;
};

// The exact bounding box of a sensor's sector (apex p, edges r and l, radius R).
Aabb sector_box(const Wedge& wg, double R);

// Fills the columns of the robot's sensor_count sensors at pose (pos; unit axes u ahead, v left).
// The wide forms fill whole groups of four (eight); place() then empties the lanes past the last.
void place_plain(const RobotModel& m, const Vec& pos, const Vec& u, const Vec& v, SensorColumns* c);
// Lists, for every sensor k, the gathered segments j whose box meets its sector's box within range
// (the candidates) in ns.cand / ns.cand_bound and c.count[k].
void list_plain(NearSet& ns, SensorColumns& c);

#if IWS_X86_SIMD
__attribute__((target("avx2"))) void place_avx2(const RobotModel& m, const Vec& pos, const Vec& u,
                                                const Vec& v, SensorColumns* c);
__attribute__((target("avx2"))) void list_avx2(NearSet& ns, SensorColumns& c);
// wedge_segment_distance2 of the pairs b.px[from..from+4) etc.; out[i] for pair from + i.
__attribute__((target("avx2"))) void exact4(const PairBatch& b, int from, double out[4]);

__attribute__((target("avx512f"))) void place_avx512(const RobotModel& m, const Vec& pos,
                                                    const Vec& u, const Vec& v, SensorColumns* c);
__attribute__((target("avx512f"))) void list_avx512(NearSet& ns, SensorColumns& c);
__attribute__((target("avx512f"))) void exact8(const PairBatch& b, double out[8]);
#endif

}  // namespace scan
}  // namespace iws
