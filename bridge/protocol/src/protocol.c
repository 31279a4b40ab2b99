/* SPDX-License-Identifier: MIT */
#include "iwproto/protocol.h"

#include <string.h>

uint16_t iwp_crc16(const uint8_t* data, size_t n) {
  uint16_t crc = 0xFFFF;
  for (size_t i = 0; i < n; ++i) {
    crc ^= (uint16_t)(data[i] << 8);
    for (int b = 0; b < 8; ++b) crc = (crc & 0x8000) ? (uint16_t)((crc << 1) ^ 0x1021) : (uint16_t)(crc << 1);
  }
  return crc;
}

/* ---- little-endian fields ---- */
static void put16(uint8_t* p, uint16_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }
static void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}
static uint16_t get16(const uint8_t* p) { return (uint16_t)(p[0] | (p[1] << 8)); }
static uint32_t get32(const uint8_t* p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

/* The body of each type: writes it into p, returns its length (0: invalid). */
static size_t body_encode(const iwp_msg* m, uint8_t* p) {
  switch (m->type) {
    case IWP_HELLO:
      p[0] = m->u.hello.version_major;
      p[1] = m->u.hello.version_minor;
      put16(p + 2, m->u.hello.board_id);
      return 4;
    case IWP_MOTORS:
      put16(p, (uint16_t)m->u.motors.left);
      put16(p + 2, (uint16_t)m->u.motors.right);
      p[4] = m->u.motors.enable;
      return 5;
    case IWP_REPORT_CONFIG:
      put16(p, m->u.report_config.period_ms);
      p[2] = m->u.report_config.mask;
      return 3;
    case IWP_PROXIMITY: {
      const uint8_t n = m->u.proximity.count;
      if (n > IWP_MAX_CHANNELS) return 0;
      put32(p, m->u.proximity.time_us);
      p[4] = n;
      for (uint8_t k = 0; k < n; ++k) {
        const iwp_channel* c = &m->u.proximity.ch[k];
        p[5 + 4 * k] = c->kind;
        p[6 + 4 * k] = c->status;
        put16(p + 7 + 4 * k, c->value);
      }
      return 5 + 4 * (size_t)n;
    }
    case IWP_ENCODERS:
      put32(p, m->u.encoders.time_us);
      put32(p + 4, (uint32_t)m->u.encoders.left);
      put32(p + 8, (uint32_t)m->u.encoders.right);
      return 12;
    case IWP_INPUTS:
      put32(p, m->u.inputs.time_us);
      p[4] = m->u.inputs.bumper;
      put16(p + 5, (uint16_t)m->u.inputs.joy_x);
      put16(p + 7, (uint16_t)m->u.inputs.joy_y);
      return 9;
    case IWP_STATUS:
      put32(p, m->u.status.time_us);
      put16(p + 4, m->u.status.flags);
      put16(p + 6, m->u.status.faults);
      return 8;
    default:
      return 0;
  }
}

/* Decodes a body of length n; 0 on success, 4 unknown type, 5 bad length. */
static int body_decode(uint8_t type, const uint8_t* p, size_t n, iwp_msg* m) {
  switch (type) {
    case IWP_HELLO:
      if (n != 4) return 5;
      m->u.hello.version_major = p[0];
      m->u.hello.version_minor = p[1];
      m->u.hello.board_id = get16(p + 2);
      return 0;
    case IWP_MOTORS:
      if (n != 5) return 5;
      m->u.motors.left = (int16_t)get16(p);
      m->u.motors.right = (int16_t)get16(p + 2);
      m->u.motors.enable = p[4];
      return 0;
    case IWP_REPORT_CONFIG:
      if (n != 3) return 5;
      m->u.report_config.period_ms = get16(p);
      m->u.report_config.mask = p[2];
      return 0;
    case IWP_PROXIMITY:
      if (n < 5 || p[4] > IWP_MAX_CHANNELS || n != 5 + 4 * (size_t)p[4]) return 5;
      m->u.proximity.time_us = get32(p);
      m->u.proximity.count = p[4];
      for (uint8_t k = 0; k < p[4]; ++k) {
        m->u.proximity.ch[k].kind = p[5 + 4 * k];
        m->u.proximity.ch[k].status = p[6 + 4 * k];
        m->u.proximity.ch[k].value = get16(p + 7 + 4 * k);
      }
      return 0;
    case IWP_ENCODERS:
      if (n != 12) return 5;
      m->u.encoders.time_us = get32(p);
      m->u.encoders.left = (int32_t)get32(p + 4);
      m->u.encoders.right = (int32_t)get32(p + 8);
      return 0;
    case IWP_INPUTS:
      if (n != 9) return 5;
      m->u.inputs.time_us = get32(p);
      m->u.inputs.bumper = p[4];
      m->u.inputs.joy_x = (int16_t)get16(p + 5);
      m->u.inputs.joy_y = (int16_t)get16(p + 7);
      return 0;
    case IWP_STATUS:
      if (n != 8) return 5;
      m->u.status.time_us = get32(p);
      m->u.status.flags = get16(p + 4);
      m->u.status.faults = get16(p + 6);
      return 0;
    default:
      return 4;
  }
}

/* COBS: replaces every 0x00 with the distance to the next one, so 0x00 only ends frames. */
static size_t cobs_encode(const uint8_t* in, size_t n, uint8_t* out) {
  size_t code_at = 0, o = 1;
  uint8_t code = 1;
  for (size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      if (++code == 0xFF) {
        out[code_at] = code;
        code_at = o++;
        code = 1;
      }
    }
  }
  out[code_at] = code;
  return o;
}

/* Returns the decoded length, or (size_t)-1 on a malformed block. */
static size_t cobs_decode(const uint8_t* in, size_t n, uint8_t* out) {
  size_t i = 0, o = 0;
  while (i < n) {
    const uint8_t code = in[i++];
    if (code == 0 || i + code - 1 > n) return (size_t)-1;
    for (uint8_t k = 1; k < code; ++k) out[o++] = in[i++];
    if (code != 0xFF && i < n) out[o++] = 0;
  }
  return o;
}

size_t iwp_encode(const iwp_msg* msg, uint8_t* out, size_t cap) {
  uint8_t raw[IWP_MAX_PAYLOAD];
  raw[0] = IWP_VERSION;
  raw[1] = msg->type;
  put16(raw + 2, msg->sequence);
  const size_t body = body_encode(msg, raw + 4);
  if (body == 0) return 0;
  const size_t n = 4 + body;
  put16(raw + n, iwp_crc16(raw, n));
  uint8_t framed[IWP_MAX_FRAME];
  const size_t f = cobs_encode(raw, n + 2, framed);
  if (f + 1 > cap) return 0;
  memcpy(out, framed, f);
  out[f] = 0;
  return f + 1;
}

int iwp_decode_frame(const uint8_t* frame, size_t n, iwp_msg* out) {
  uint8_t raw[IWP_MAX_FRAME];
  if (n > IWP_MAX_FRAME) return 5;
  const size_t len = cobs_decode(frame, n, raw);
  if (len == (size_t)-1) return 1;
  if (len < 6) return 2;
  if (iwp_crc16(raw, len - 2) != get16(raw + len - 2)) return 3;
  if (raw[0] != IWP_VERSION) return 6;
  memset(out, 0, sizeof *out);
  out->type = raw[1];
  out->sequence = get16(raw + 2);
  return body_decode(raw[1], raw + 4, len - 6, out);
}

void iwp_decoder_init(iwp_decoder* d) { memset(d, 0, sizeof *d); }

int iwp_decoder_feed(iwp_decoder* d, const uint8_t* data, size_t n,
                     void (*on_msg)(void* user, const iwp_msg* msg), void* user) {
  int decoded = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t b = data[i];
    if (b != 0) {
      if (d->len < sizeof d->buf) {
        d->buf[d->len++] = b;
      } else {
        d->overflow = 1;
        d->counters.garbage_bytes++;  /* every byte past the limit is dropped at once */
      }
      continue;
    }
    /* a delimiter: the bytes since the last one are a frame */
    if (d->overflow) {
      d->counters.oversize++;
      d->counters.garbage_bytes += d->len;
    } else if (d->len > 0) {
      iwp_msg m;
      const int why = iwp_decode_frame(d->buf, d->len, &m);
      if (why == 0) {
        if (d->have_sequence && m.sequence != (uint16_t)(d->last_sequence + 1))
          d->counters.sequence_gaps++;
        d->have_sequence = 1;
        d->last_sequence = m.sequence;
        d->counters.frames++;
        ++decoded;
        if (on_msg) on_msg(user, &m);
      } else {
        uint64_t* c[] = {0, &d->counters.cobs_errors, &d->counters.too_short,
                         &d->counters.crc_errors, &d->counters.unknown_types,
                         &d->counters.bad_lengths, &d->counters.other_versions};
        (*c[why])++;
        d->counters.garbage_bytes += d->len;
      }
    }
    d->len = 0;
    d->overflow = 0;
  }
  return decoded;
}

void iwp_counters_add(iwp_counters* total, const iwp_counters* c) {
  total->frames += c->frames;
  total->garbage_bytes += c->garbage_bytes;
  total->cobs_errors += c->cobs_errors;
  total->too_short += c->too_short;
  total->crc_errors += c->crc_errors;
  total->unknown_types += c->unknown_types;
  total->bad_lengths += c->bad_lengths;
  total->other_versions += c->other_versions;
  total->oversize += c->oversize;
  total->sequence_gaps += c->sequence_gaps;
}
