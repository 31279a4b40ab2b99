// SPDX-License-Identifier: MIT
// The proximity sensors' scan: every sensor's exact nearest distance to the walls and the other
// bodies, inside its cone and range. Part of the step; allocates nothing.
#pragma once
#include <cstddef>
#include <vector>

#include "geometry.hpp"

struct iws_world;

namespace iws {

struct RobotModel;

// What one robot's sensors might see this step: segments (wall edges, edges of rectangular
// bodies) and disc bodies near it. Segments are kept as columns (structure of arrays) so the
// candidate filter reads each box coordinate as a contiguous run and can test two boxes at once.
// Owned by the world, sized when robots are added (reserve), never inside a step.
struct NearSet {
  // Segment j: endpoints a[j]-b[j], box [x0, x1] x [y0, y1]. kPad padding slots beyond the last
  // gathered one hold boxes that meet nothing, so the filter can read four at a time.
  static constexpr size_t kPad = 3;
  std::vector<double> x0, y0, x1, y1;
  std::vector<Vec> a, b;
  size_t count = 0;
  // Disc bodies: centre, radius, box.
  std::vector<Vec> disc_c;
  std::vector<double> disc_r;
  std::vector<Aabb> disc_box;
  size_t disc_count = 0;
  // Per-sensor scratch: segment j's lower bound for the sensor being read (+inf: not a candidate).
  std::vector<double> bound;
  // How many boxes the filter tests at once: the widest the CPU offers, chosen when the world is
  // built. Every width gives the same results (tests compare them); only the speed differs.
  enum Width { kPlain = 1, kWide2 = 2, kWide4 = 4 };
  Width width = kPlain;
  static Width widest();

  void reserve(size_t segments, size_t discs);
};

// Every sensor's squared exact distance (+inf: nothing in its cone) of robot i, at pose `pos`
// with unit axes u (heading) and v (left), written to dist2[0 .. sensor_count).
void sensor_distances(iws_world& w, size_t i, const RobotModel& m, const Vec& pos, const Vec& u,
                      const Vec& v, double* dist2);

}  // namespace iws
