// SPDX-License-Identifier: MIT
// Sensor layouts shared between robots. A robot's sensors as the step reads them (SensorLanes,
// 2.5 KB) are the same for every robot of a kind: ten thousand chairs of one kind read one copy,
// which stays in the cache, where each robot's own copy was fetched from memory every step (the
// step visits robots by where they stand, not by index). Used outside the step only.
#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "iwsim/robot.h"
#include "sensor_scan.hpp"

namespace iws {

class LanePool {
 public:
  // The slot of the layout of definition d's sensors, made when no robot yet has it; one more
  // user either way. Throws std::bad_alloc (then nothing changed).
  uint32_t acquire(const iws_robot_def& d);
  // One user fewer; the slot is freed with its last.
  void release(uint32_t slot);
  // Stays at one address while the slot has users.
  const SensorLanes* lanes(uint32_t slot) const { return &entries_[slot]->lanes; }
  size_t layouts() const { return entries_.size() - free_.size(); }

 private:
  struct Entry {
    SensorLanes lanes;  // its model pointers point into `models`
    iws_proximity_model models[IWS_MAX_SENSORS];  // what lanes needs of them, copied cleanly
    uint64_t key = 0;
    uint64_t users = 0;
  };
  std::vector<std::unique_ptr<Entry>> entries_;
  std::unique_ptr<Entry> spare_;  // where acquire builds its candidate
  std::vector<uint32_t> free_;
  std::unordered_multimap<uint64_t, uint32_t> by_key_;
};

}  // namespace iws
