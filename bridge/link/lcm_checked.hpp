// SPDX-License-Identifier: MIT
// LCM messages from outside, checked before the generated decoders see them. lcm-gen's decoders
// trust every length and count in the bytes (a string length of -1 or a count of -1 crashes them),
// so each message is first walked against its type's layout: the type's fingerprint, every string
// (length in [1, max], NUL-terminated, inside the buffer), every count (in [0, max]), and the size
// (exactly one message, nothing after it). Only then is it decoded.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace iwb {

// A type's layout, one character a field, as in its .lcm file (bridge/lcm/): 'b' int8, 'i' int32,
// 'q' int64, 'd' double, 's' string, 'n' an int32 count (at most max_count) that sizes the
// arrays after it, 'B' int8[count], 'I' int32[count].
struct LcmLayout {
  const char* type;     // for messages: "world_report_t"
  const char* fields;
  int64_t (*hash)();    // the generated fingerprint
  int32_t max_count;    // the largest count field
  int32_t max_string;   // the longest string, bytes with its NUL
};

extern const LcmLayout kPoseLayout, kMotorCmdLayout, kProximityLayout, kStatusLayout,
    kFrameLayout, kRegisterLayout, kRegisteredLayout, kDriveLayout, kWorldReportLayout;

// True when `data` is exactly one well-formed message of `layout`; else false with *why saying
// what is wrong and where (byte offset).
bool lcm_check(const LcmLayout& layout, const void* data, size_t n, std::string* why);

// Bad messages from one source, counted; the first few and then every power of ten are logged to
// stderr with the channel and the reason, so a flood never floods the log.
struct BadMessages {
  uint64_t count = 0;
  void note(const char* who, const char* channel, const std::string& why);
};

// Checks, then decodes with the generated decoder. False (with *why) when the bytes are not a
// well-formed message; the caller counts it and drops it. On true the caller owns *out and calls
// the type's _decode_cleanup.
template <class T>
bool lcm_decode_checked(const LcmLayout& layout, const void* data, size_t n, T* out,
                        int (*decode)(const void*, int, int, T*), std::string* why) {
  if (!lcm_check(layout, data, n, why)) return false;
  if (decode(data, 0, (int)n, out) < 0) {
    *why = std::string(layout.type) + ": the decoder refused it";
    return false;
  }
  return true;
}

}  // namespace iwb
