// SPDX-License-Identifier: MIT
// libFuzzer target: everything the bridge and the server decode from LCM and from captures, on
// arbitrary bytes. Each input is tried as a message of every type (checked, then decoded by the
// generated decoder), and as a whole capture replayed through the merge; the pty's frame cutter
// and transmit queue take the bytes too. Any crash, leak, sanitizer report or a checked message
// that the generated decoder then refuses is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "capture_reader.hpp"
#include "frame_cutter.hpp"
#include "iwsim_drive_t.h"
#include "iwsim_frame_t.h"
#include "iwsim_motor_cmd_t.h"
#include "iwsim_pose_t.h"
#include "iwsim_proximity_t.h"
#include "iwsim_register_t.h"
#include "iwsim_registered_t.h"
#include "iwsim_status_t.h"
#include "iwsim_world_report_t.h"
#include "lcm_checked.hpp"
#include "replay.hpp"
#include "tx_queue.hpp"

namespace {

template <class T>
void try_type(const iwb::LcmLayout& l, const uint8_t* data, size_t size,
              int (*decode)(const void*, int, int, T*), int (*cleanup)(T*)) {
  std::string why;
  if (!iwb::lcm_check(l, data, size, &why)) {
    if (why.empty()) std::abort();  // a refusal must say why
    return;
  }
  T m;
  if (decode(data, 0, (int)size, &m) != (int)size) std::abort();  // checked, so it decodes whole
  cleanup(&m);
}

std::FILE* null_file() {
  static std::FILE* f = std::fopen("/dev/null", "w");
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try_type(iwb::kPoseLayout, data, size, iwsim_pose_t_decode, iwsim_pose_t_decode_cleanup);
  try_type(iwb::kMotorCmdLayout, data, size, iwsim_motor_cmd_t_decode, iwsim_motor_cmd_t_decode_cleanup);
  try_type(iwb::kProximityLayout, data, size, iwsim_proximity_t_decode, iwsim_proximity_t_decode_cleanup);
  try_type(iwb::kStatusLayout, data, size, iwsim_status_t_decode, iwsim_status_t_decode_cleanup);
  try_type(iwb::kFrameLayout, data, size, iwsim_frame_t_decode, iwsim_frame_t_decode_cleanup);
  try_type(iwb::kRegisterLayout, data, size, iwsim_register_t_decode, iwsim_register_t_decode_cleanup);
  try_type(iwb::kRegisteredLayout, data, size, iwsim_registered_t_decode, iwsim_registered_t_decode_cleanup);
  try_type(iwb::kDriveLayout, data, size, iwsim_drive_t_decode, iwsim_drive_t_decode_cleanup);
  try_type(iwb::kWorldReportLayout, data, size, iwsim_world_report_t_decode,
           iwsim_world_report_t_decode_cleanup);
  // As a capture: every record read with its bounds, its frames and readings merged again.
  iwb::CaptureReader log;
  if (log.open_memory(data, size)) {
    const int r = iwb::replay(log, "fuzz", 1, null_file(), null_file());
    if (r < 0 || r > 2) std::abort();
  }
  // The pty's side: cut into bounded pieces, and queued for a reader that never reads.
  static iwb::FrameCutter cutter;
  size_t pieces = 0;
  cutter.feed(data, size, [&](const uint8_t*, size_t n) {
    if (n == 0 || n > iwb::FrameCutter::kMaxPiece) std::abort();
    ++pieces;
  });
  static iwb::TxQueue tx;
  for (size_t at = 0; at < size; at += IWP_MAX_FRAME) {
    const size_t n = size - at < IWP_MAX_FRAME ? size - at : IWP_MAX_FRAME;
    tx.push(data + at, n, (data[at] & 1) != 0);
    if (data[at] & 2) tx.coalesce();
    if (tx.size() > iwb::TxQueue::kSlots) std::abort();
  }
  tx.clear();
  return 0;
}
