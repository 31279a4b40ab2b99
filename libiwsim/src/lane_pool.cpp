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

// The bytes that make a layout: the lanes up to their model pointers (every parameter of every
// output model but a curve's table), then the curve tables.
constexpr size_t kLaneBytes = offsetof(SensorLanes, model);
static_assert(kLaneBytes == sizeof(SensorLanes::block) + sizeof(SensorLanes::id) +
                                sizeof(SensorLanes::geometry) + sizeof(SensorLanes::kind),
              "no padding among the bytes compared");
static_assert(kLaneBytes % 8 == 0, "the lanes hash as whole words");

// A hash of n bytes (a multiple of 8) onto h, a word at a time (building 100,000 robots hashes
// 250 MB of lanes: bytewise took a second).
uint64_t mix(const void* p, size_t n, uint64_t h) {
  const unsigned char* b = static_cast<const unsigned char*>(p);
  for (size_t i = 0; i < n; i += 8) {
    uint64_t v;
    std::memcpy(&v, b + i, 8);
    h = (h ^ v) * 0x9e3779b97f4a7c15ull;
    h ^= h >> 29;
  }
  return h;
}

bool is_curve(const SensorLanes& l, int k) { return l.kind[k] == IWS_OUTPUT_CURVE; }

bool same_layout(const SensorLanes& a, const iws_proximity_model* am, const SensorLanes& b,
                 const iws_proximity_model* bm, int count) {
  if (std::memcmp(&a, &b, kLaneBytes) != 0) return false;
  for (int k = 0; k < count; ++k)
    if (is_curve(a, k) &&
        (am[k].curve_points != bm[k].curve_points ||
         std::memcmp(am[k].curve_distance, bm[k].curve_distance, sizeof am[k].curve_distance) ||
         std::memcmp(am[k].curve_value, bm[k].curve_value, sizeof am[k].curve_value)))
      return false;
  return true;
}

}  // namespace

uint32_t LanePool::acquire(const iws_robot_def& d) {
  // The candidate is built in a spare entry, kept for the next robot when an alike one exists.
  if (!spare_) spare_.reset(new Entry);
  Entry& e = *spare_;
  set_lanes(&e.lanes, d);
  uint64_t key = mix(&e.lanes, kLaneBytes, 0x243f6a8885a308d3ull);
  for (int k = 0; k < d.sensor_count; ++k) {
    e.models[k] = clean_model(d.sensors[k].model);
    e.lanes.model[k] = &e.models[k];
    if (is_curve(e.lanes, k)) {
      key = mix(e.models[k].curve_distance, sizeof e.models[k].curve_distance, key);
      key = mix(e.models[k].curve_value, sizeof e.models[k].curve_value, key);
    }
  }
  e.key = key;
  auto same = by_key_.equal_range(key);
  for (auto it = same.first; it != same.second; ++it) {
    Entry& o = *entries_[it->second];
    if (same_layout(o.lanes, o.models, e.lanes, e.models, d.sensor_count)) {
      ++o.users;
      return it->second;
    }
  }
  uint32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    by_key_.emplace(key, slot);  // may throw: nothing changed yet
    free_.pop_back();
  } else {
    slot = (uint32_t)entries_.size();
    entries_.emplace_back();  // may throw: nothing changed yet
    try {
      free_.reserve(entries_.size());  // so that release never allocates
      by_key_.emplace(key, slot);
    } catch (...) {
      entries_.pop_back();
      throw;
    }
  }
  e.users = 1;
  entries_[slot] = std::move(spare_);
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
  if (!spare_) spare_ = std::move(entries_[slot]);
  else entries_[slot].reset();
  free_.push_back(slot);  // within what acquire reserved: cannot throw
}

}  // namespace iws
