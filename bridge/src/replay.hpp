// SPDX-License-Identifier: MIT
#pragma once

#include <cstdio>

#include "capture_reader.hpp"

namespace iwb {
// iwbridge replay: 0 identical, 1 a divergence (printed) or nothing to replay, 2 unreadable.
int replay_main(const char* capture, int robot);
// The same on an open capture (`path` names it in messages): verdicts to `out`, drops to `err`.
int replay(CaptureReader& log, const char* path, int robot, std::FILE* out, std::FILE* err);
}  // namespace iwb
