// SPDX-License-Identifier: MIT
// The proximity sensors' scan: every sensor's exact nearest distance to the walls and the other
// bodies, inside its cone and range. Part of the step; allocates nothing.
#pragma once
#include <cstddef>
#include <vector>

#include "iwgeom/geometry.hpp"
#include "iwsim/base.h"
#include "iwsim/robot.h"

struct iws_world;

namespace iws {

struct RobotModel;

// A robot's sensors as columns (robot frame): every field of a sensor the step reads, filled once
// when the robot is added; the scan places four or eight at a time. The fields of each eight
// sensors share one contiguous block, so a robot with up to eight sensors reads one run of cache
// lines. Lanes past the last sensor are zero.
struct SensorLanes {
  static constexpr int kLanes = 4;  // sensors a pass handles at once
  static constexpr int kBlock = 8;  // sensors whose fields share a block
  enum Field {
    kMx, kMy,        // mount (m)
    kRx, kRy,        // clockwise edge (unit)
    kLx, kLy,        // counter-clockwise edge (unit)
    kRange,          // m
    kNoReturn,       // what a sensor that saw nothing reads
    kAx, kAy,        // the cone's axis (unit), for Ciber-Rato's rays
    // The output model's parameters (iws_proximity_model), for the readings. A step like 0.1
    // or 0.01 rounds by dividing by its integer inverse (10, 100) instead of multiplying by the
    // step, so 0.2 comes out as the double nearest 0.2: kQuantumInverse, or 0 when the step is
    // not such a fraction.
    kMinRange, kNoiseSd, kNoiseRel, kQuantum, kQuantumInverse, kDropout,
    kMountDistance,  // m, |mount|: how far the apex is from the centre of movement
    kFields
  };
  alignas(64) double block[IWS_MAX_SENSORS / kBlock][kFields][kBlock];
  int32_t id[IWS_MAX_SENSORS];
  iws_sensor_geometry geometry[IWS_MAX_SENSORS];
  iws_output_kind kind[IWS_MAX_SENSORS];
  const iws_proximity_model* model[IWS_MAX_SENSORS];  // into iws_world::defs (a curve's table)

  // Field f of sensor k; for k a multiple of kLanes, the kLanes values from k on are contiguous.
  const double* col(Field f, int k) const { return &block[k / kBlock][f][k % kBlock]; }
  double at(Field f, int k) const { return *col(f, k); }
  double& at(Field f, int k) { return block[k / kBlock][f][k % kBlock]; }
};
static_assert(IWS_MAX_SENSORS % SensorLanes::kBlock == 0 &&
                  SensorLanes::kBlock % SensorLanes::kLanes == 0,
              "sensor lanes come in fours, within blocks of eight");

// What one robot's sensors might see this step: segments (wall edges, edges of rectangular
// bodies) and disc bodies near it. Segments are kept as columns (structure of arrays) so the
// candidate filter reads each box coordinate as a contiguous run.
// Owned by the world, sized when robots are added (reserve), never inside a step.
struct NearSet {
  // Segment j: endpoints a[j]-b[j], box [x0, x1] x [y0, y1].
  std::vector<double> x0, y0, x1, y1;
  std::vector<Vec> a, b;
  size_t count = 0;
  // Disc bodies: centre, radius, box.
  std::vector<Vec> disc_c;
  std::vector<double> disc_r;
  std::vector<Aabb> disc_box;
  size_t disc_count = 0;
  // Scratch of the scan: each sensor's candidates (indices of segments) and their bounds, a list
  // of room list_stride per sensor.
  std::vector<int32_t> cand;
  std::vector<double> cand_bound;
  size_t list_stride = 0;
  size_t list_at(int sensor) const { return (size_t)sensor * list_stride; }
  // How many sensors (or pairs) the scan's passes handle at once: the widest the CPU offers,
  // chosen when the world is built. Every width gives the same results (tests/scan_test.cpp
  // compares them); only the speed differs.
  enum Width { kPlain = 1, kWide4 = 4, kWide8 = 8 };  // one by one, AVX2, AVX-512
  Width width = kPlain;
  static Width widest();

  void reserve(size_t segments, size_t discs);
};

// Fills s from the definition's sensors, all but the model pointers (LanePool sets them).
void set_lanes(SensorLanes* s, const iws_robot_def& d);

// Every sensor's squared exact distance (+inf: nothing in its cone) of robot i, at pose `pos`
// with unit axes u (heading) and v (left), written to dist2[0 .. sensor_count).
// `ts` is the calling step thread's scratch (world_impl.hpp).
struct ThreadScratch;
void sensor_distances(iws_world& w, ThreadScratch& ts, size_t i, const RobotModel& m, const Vec& pos,
                      const Vec& u, const Vec& v, double* dist2);

}  // namespace iws
