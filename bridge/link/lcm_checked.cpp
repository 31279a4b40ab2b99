// SPDX-License-Identifier: MIT
#include "lcm_checked.hpp"

#include <climits>
#include <cstdio>
#include <cstring>

#include "iwproto/protocol.h"
#include "iwsim/iwsim.h"
#include "iwsim_drive_t.h"
#include "iwsim_frame_t.h"
#include "iwsim_motor_cmd_t.h"
#include "iwsim_pose_t.h"
#include "iwsim_proximity_t.h"
#include "iwsim_register_t.h"
#include "iwsim_registered_t.h"
#include "iwsim_status_t.h"
#include "iwsim_world_report_t.h"

namespace iwb {

namespace {
constexpr int32_t kShortString = 256;  // modes, ports, reasons
constexpr int32_t kMaxFrameBytes = 1 << 20;  // a captured frame or piece of noise
}  // namespace

// Each layout follows its bridge/lcm/*.lcm file field by field (tests/lcm_checked_test.cpp encodes
// every type with the generated encoder and checks the layout accepts exactly that).
const LcmLayout kPoseLayout{"pose_t", "qidddddbi", __iwsim_pose_t_get_hash, 0, 0};
const LcmLayout kMotorCmdLayout{"motor_cmd_t", "qiddb", __iwsim_motor_cmd_t_get_hash, 0, 0};
const LcmLayout kProximityLayout{"proximity_t", "qinBBI", __iwsim_proximity_t_get_hash,
                                 IWP_MAX_CHANNELS, 0};
const LcmLayout kStatusLayout{"status_t", "qisiiq", __iwsim_status_t_get_hash, 0, kShortString};
const LcmLayout kFrameLayout{"frame_t", "qisbnB", __iwsim_frame_t_get_hash, kMaxFrameBytes,
                             kShortString};
const LcmLayout kRegisterLayout{"register_t", "qiqs", __iwsim_register_t_get_hash, 0,
                                (int32_t)IWS_MAX_FILE_BYTES};
const LcmLayout kRegisteredLayout{"registered_t", "qiqbsdddi", __iwsim_registered_t_get_hash, 0,
                                  4096};
const LcmLayout kDriveLayout{"drive_t", "qiqqbddddd", __iwsim_drive_t_get_hash, 0, 0};
const LcmLayout kWorldReportLayout{"world_report_t", "qiqdddiibinBBI",
                                   __iwsim_world_report_t_get_hash, IWP_MAX_CHANNELS, 0};

namespace {

int64_t read_be(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) v = v << 8 | p[k];
  if (bytes == 4) return (int32_t)(uint32_t)v;
  return (int64_t)v;
}

}  // namespace

bool lcm_check(const LcmLayout& l, const void* data, size_t n, std::string* why) {
  const uint8_t* p = static_cast<const uint8_t*>(data);
  auto fail = [&](size_t at, const std::string& what) {
    *why = std::string(l.type) + ": byte " + std::to_string(at) + ": " + what;
    return false;
  };
  if (n > (size_t)INT_MAX) return fail(0, "larger than a message can be");
  if (n < 8) return fail(0, "shorter than a fingerprint");
  if (read_be(p, 8) != l.hash()) return fail(0, "not this type (its fingerprint differs)");
  size_t at = 8;
  int64_t count = 0;
  for (const char* f = l.fields; *f; ++f) {
    size_t size = 0;
    switch (*f) {
      case 'b': size = 1; break;
      case 'i': size = 4; break;
      case 'q': case 'd': size = 8; break;
      case 'n':
        if (n - at < 4) return fail(at, "cut short");
        count = read_be(p + at, 4);
        if (count < 0 || count > l.max_count)
          return fail(at, "count " + std::to_string(count) + " is outside [0, " +
                              std::to_string(l.max_count) + "]");
        size = 4;
        break;
      case 'B': size = (size_t)count; break;
      case 'I': size = 4 * (size_t)count; break;
      case 's': {
        if (n - at < 4) return fail(at, "cut short");
        const int64_t len = read_be(p + at, 4);
        if (len < 1 || len > l.max_string)
          return fail(at, "string length " + std::to_string(len) + " is outside [1, " +
                              std::to_string(l.max_string) + "]");
        if (n - at - 4 < (size_t)len) return fail(at, "string cut short");
        if (p[at + 4 + (size_t)len - 1] != 0 || std::memchr(p + at + 4, 0, (size_t)len - 1))
          return fail(at, "string not ended by its NUL");
        size = 4 + (size_t)len;
        break;
      }
      default: return fail(at, "bad layout");
    }
    if (n - at < size) return fail(at, "cut short");
    at += size;
  }
  if (at != n) return fail(at, std::to_string(n - at) + " bytes after the message");
  return true;
}

void BadMessages::note(const char* who, const char* channel, const std::string& why) {
  ++count;
  bool power_of_ten = false;
  for (uint64_t p = 10; p <= count && !power_of_ten; p *= 10) power_of_ten = p == count;
  if (count <= 5 || power_of_ten)
    std::fprintf(stderr, "%s: dropped a bad message on %s (%llu so far): %s\n", who, channel,
                 (unsigned long long)count, why.c_str());
}

}  // namespace iwb
