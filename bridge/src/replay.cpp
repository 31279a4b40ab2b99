// SPDX-License-Identifier: MIT
// iwbridge replay CAPTURE: the merge of augmented mode, run again on what was recorded.
//
// The capture (an LCM event log) holds the frames from the real boards, the world's virtual
// readings (IWSIM/N/PROXIMITY_VIRTUAL) and the frames sent to the control software. For each
// PROXIMITY frame that went out, the same merge code (iwp_merge) is given the real board frames
// and the virtual readings that preceded it; any difference is printed and ends the replay with
// status 1. A capture cut short (a power cut) replays up to its last whole record. Nothing in the
// capture is trusted: records are read by capture_reader.hpp and messages checked before they are
// decoded (lcm_checked.hpp); a damaged record ends the replay and a malformed message is dropped,
// each with a message, and either makes the replay fail (status 1) after what was whole.
#include <cstdio>
#include <cstring>
#include <string>

#include "iwproto/merge.h"
#include "iwproto/protocol.h"
#include "iwsim_frame_t.h"
#include "capture_reader.hpp"
#include "iwsim_proximity_t.h"
#include "lcm_checked.hpp"
#include "replay.hpp"

namespace iwb {
namespace {

struct State {
  iwp_decoder boards, pty;
  iwp_msg real{};
  bool real_fresh = false;
  iwp_channel virt[IWP_MAX_CHANNELS];
  int virt_n = 0;
  bool virt_fresh = false;
  bool sources = false;  // real frames or virtual readings seen: an augmented capture
  long merged = 0;
  bool diverged = false;
  int64_t event = 0, utime = 0;
  std::FILE* out = stdout;  // the verdict and divergences
  std::FILE* err = stderr;  // what was dropped
};

void on_boards(void* user, const iwp_msg* m) {
  State* s = static_cast<State*>(user);
  if (m->type == IWP_PROXIMITY) s->real = *m, s->real_fresh = true, s->sources = true;
}

void on_pty(void* user, const iwp_msg* m) {
  State* s = static_cast<State*>(user);
  if (m->type != IWP_PROXIMITY || s->diverged || !s->sources) return;
  ++s->merged;
  const int n = m->u.proximity.count;
  for (int k = 0; k < n && !s->diverged; ++k) {
    const iwp_channel& got = m->u.proximity.ch[k];
    const iwp_channel real = s->real_fresh && k < s->real.u.proximity.count
                                 ? s->real.u.proximity.ch[k]
                                 : iwp_channel{got.kind, IWP_PROX_INVALID, 0};
    const bool vk = s->virt_fresh && k < s->virt_n;
    const iwp_channel virt = vk ? s->virt[k] : iwp_channel{got.kind, IWP_PROX_INVALID, 0};
    const iwp_channel want = iwp_merge(real, s->real_fresh, virt, vk);
    if (want.status != got.status || want.value != got.value) {
      std::fprintf(s->out, "divergence at merged frame %ld (event %lld, t=%.3f s), channel %d: recorded "
                  "status %d value %u; real status %d value %u, virtual status %d value %u merge "
                  "to status %d value %u\n",
                  s->merged, (long long)s->event, (double)s->utime * 1e-6, k, got.status, got.value,
                  real.status, real.value, virt.status, virt.value, want.status, want.value);
      s->diverged = true;
    }
  }
  s->real_fresh = s->virt_fresh = false;  // each cycle's sources are used once
}

}  // namespace

int replay_main(const char* path, int robot) {
  CaptureReader log;
  std::string why;
  if (!log.open(path, &why)) {
    std::fprintf(stderr, "%s\n", why.c_str());
    return 2;
  }
  return replay(log, path, robot, stdout, stderr);
}

int replay(CaptureReader& log, const char* path, int robot, std::FILE* out, std::FILE* err) {
  std::string why;
  State s;
  s.out = out, s.err = err;
  iwp_decoder_init(&s.boards);
  iwp_decoder_init(&s.pty);
  const std::string prefix = "IWSIM/" + std::to_string(robot) + "/";
  long events = 0, bad = 0;
  CaptureRecord ev;
  CaptureReader::Result end = CaptureReader::kEnd;
  auto drop = [&](const std::string& reason) {
    if (++bad <= 5)
      std::fprintf(err, "%s: record at byte %llu dropped: %s\n", path,
                   (unsigned long long)ev.offset, reason.c_str());
  };
  while (!s.diverged && (end = log.next(&ev, &why)) == CaptureReader::kRecord) {
    ++events;
    s.event = ev.eventnum;
    s.utime = ev.timestamp;
    if (ev.channel == prefix + "FRAME") {
      iwsim_frame_t f;
      if (!lcm_decode_checked(kFrameLayout, ev.data.data(), ev.data.size(), &f, iwsim_frame_t_decode,
                              &why)) {
        drop(why);
        continue;
      }
      const bool from_boards = !std::strcmp(f.port, "boards") && f.direction == 0;
      const bool to_pty = !std::strcmp(f.port, "pty") && f.direction == 1;
      if (from_boards) iwp_decoder_feed(&s.boards, f.data, (size_t)f.length, on_boards, &s);
      if (to_pty) iwp_decoder_feed(&s.pty, f.data, (size_t)f.length, on_pty, &s);
      iwsim_frame_t_decode_cleanup(&f);
    } else if (ev.channel == prefix + "PROXIMITY_VIRTUAL") {
      iwsim_proximity_t p;
      if (!lcm_decode_checked(kProximityLayout, ev.data.data(), ev.data.size(), &p,
                              iwsim_proximity_t_decode, &why)) {
        drop(why);
        continue;
      }
      s.virt_n = p.count;  // checked: at most IWP_MAX_CHANNELS
      for (int k = 0; k < s.virt_n; ++k)
        s.virt[k] = iwp_channel{(uint8_t)p.kind[k], (uint8_t)p.status[k], (uint16_t)p.value[k]};
      s.virt_fresh = true;
      s.sources = true;
      iwsim_proximity_t_decode_cleanup(&p);
    }
  }
  if (end == CaptureReader::kCut)  // a power cut: what was whole replays
    std::fprintf(err, "%s: %s; replayed up to it\n", path, why.c_str());
  if (end == CaptureReader::kDamaged || bad > 0) {
    if (end == CaptureReader::kDamaged) std::fprintf(out, "%s: damaged: %s\n", path, why.c_str());
    std::fprintf(out, "%s: %ld merged readings replayed from %ld events before the damage, %ld bad "
                "messages dropped: not verified\n",
                path, s.merged, events, bad);
    return 1;
  }
  if (s.diverged) return 1;
  if (s.merged == 0) {
    std::fprintf(out, "%s: no merged readings to replay (%ld events): not an augmented capture\n", path,
                events);
    return 1;
  }
  std::fprintf(out, "replayed %ld merged readings from %ld events: identical\n", s.merged, events);
  return 0;
}

}  // namespace iwb
