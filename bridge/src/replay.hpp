// SPDX-License-Identifier: MIT
#pragma once

namespace iwb {
// iwbridge replay: 0 identical, 1 a divergence (printed) or nothing to replay, 2 unreadable.
int replay_main(const char* capture, int robot);
}  // namespace iwb
