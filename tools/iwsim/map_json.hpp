// SPDX-License-Identifier: MIT
// A map as JSON members (name, width, height, walls, beacons, targets), shared by `map info` and
// `scenario info`.
#pragma once
#include "iwsim/iwsim.h"
#include "json.hpp"

namespace iwcli {
// Writes the members into the object j has open: metres; wall corners in the map's order.
void lab_json(Json& j, const iws_map* m);
}  // namespace iwcli
