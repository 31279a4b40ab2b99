// SPDX-License-Identifier: MIT
// The map's representation, shared by the loaders and the world.
#pragma once
#include <string>
#include <vector>

#include "iwsim/map.h"

struct iws_map {
  struct Wall {
    double height;                  // m
    std::vector<iws_vec2> corners;  // m, as given (either orientation)
  };
  std::string name;
  double width = 0, height = 0;  // m
  std::vector<Wall> walls;       // excluding the outer limits
  size_t corners = 0;            // of all walls together, kept with walls (<= IWS_MAX_MAP_CORNERS)
  std::vector<iws_beacon> beacons;
  std::vector<iws_target> targets;
};
