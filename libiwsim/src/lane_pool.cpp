// SPDX-License-Identifier: MIT
#include "lane_pool.hpp"

#include <cstddef>
#include <cstring>

namespace iws {
namespace {

// What the step reads of a sensor's output model (a curve's table, for iws_proximity_model_output),
// with every other byte zero, so that equal models compare equal bytewise.
iws_proximity_model clean_model(const iws_proximity_model& m) {
  iws_proximity_model c;
  std::memset(&c, 0, sizeof c);
  c.kind = m.kind;
  c.min_range = m.min_range;
  c.max_range = m.max_range;
  c.no_return = m.no_return;
  c.noise_sd = m.noise_sd;
  c.noise_rel = m.noise_rel;
  c.quantum = m.quantum;
  c.dropout = m.dropout;
  if (m.kind == IWS_OUTPUT_CURVE) {
    c.curve_points = m.curve_points;  // 2..IWS_MAX_CURVE_POINTS: checked with the definition
    for (int i = 0; i < m.curve_points; ++i) {
      c.curve_distance[i] = m.curve_distance[i];
      c.curve_value[i] = m.curve_value[i];
    }
  }
  return c;
}

// The bytes that make a layout: the lanes up to their model pointers, then the models.
constexpr size_t kLaneBytes = offsetof(SensorLanes, model);
static_assert(kLaneBytes == sizeof(SensorLanes::block) + sizeof(SensorLanes::id) +
                                sizeof(SensorLanes::geometry) + sizeof(SensorLanes::kind),
              "no padding among the bytes compared");

uint64_t fnv1a(const void* p, size_t n, uint64_t h) {
  const unsigned char* b = static_cast<const unsigned char*>(p);
  for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  return h;
}

}  // namespace

uint32_t LanePool::acquire(const iws_robot_def& d) {
  std::unique_ptr<Entry> e(new Entry);
  set_lanes(&e->lanes, d);
  std::memset(e->models, 0, sizeof e->models);
  for (int k = 0; k < d.sensor_count; ++k) {
    e->models[k] = clean_model(d.sensors[k].model);
    e->lanes.model[k] = &e->models[k];
  }
  e->key = fnv1a(e->models, sizeof e->models, fnv1a(&e->lanes, kLaneBytes, 0xcbf29ce484222325ull));
  auto same = by_key_.equal_range(e->key);
  for (auto it = same.first; it != same.second; ++it) {
    Entry& o = *entries_[it->second];
    if (std::memcmp(&o.lanes, &e->lanes, kLaneBytes) == 0 &&
        std::memcmp(o.models, e->models, sizeof e->models) == 0) {
      ++o.users;
      return it->second;
    }
  }
  uint32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    by_key_.emplace(e->key, slot);  // may throw: nothing changed yet
    free_.pop_back();
  } else {
    slot = (uint32_t)entries_.size();
    entries_.emplace_back();  // may throw: nothing changed yet
    try {
      free_.reserve(entries_.size());  // so that release never allocates
      by_key_.emplace(e->key, slot);
    } catch (...) {
      entries_.pop_back();
      throw;
    }
  }
  e->users = 1;
  entries_[slot] = std::move(e);
  return slot;
}

void LanePool::release(uint32_t slot) {
  Entry& e = *entries_[slot];
  if (--e.users > 0) return;
  auto same = by_key_.equal_range(e.key);
  for (auto it = same.first; it != same.second; ++it)
    if (it->second == slot) {
      by_key_.erase(it);
      break;
    }
  entries_[slot].reset();
  free_.push_back(slot);  // within what acquire reserved: cannot throw
}

}  // namespace iws
