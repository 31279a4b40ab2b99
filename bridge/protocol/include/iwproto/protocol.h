/* SPDX-License-Identifier: MIT */
/* The chair boards' serial protocol (bridge/PROTOCOL.md): messages, their encoding into frames,
 * and a streaming decoder that resynchronises after garbage. One C implementation, shared by the
 * bridge and the HAL's serial backend; tools/iwproto.py is its Python twin (same test vectors).
 *
 * A frame on the wire is COBS(header, body, CRC) followed by one 0x00 delimiter:
 *   header: version (1 byte), type (1 byte), sequence (uint16 LE); body: per type; CRC-16/CCITT-
 *   FALSE (poly 0x1021, init 0xFFFF) of header and body, little-endian. Integers are little-endian.
 * Units: motor power and joystick in 1/10000 of full scale; proximity in mm (sonar) or ADC counts
 * (IR); time in board microseconds (wrapping uint32). */
#ifndef IWPROTO_PROTOCOL_H
#define IWPROTO_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define IWP_VERSION 1
#define IWP_MAX_CHANNELS 32
#define IWP_MAX_PAYLOAD 160          /* header + body + CRC, bytes */
#define IWP_MAX_FRAME (IWP_MAX_PAYLOAD + IWP_MAX_PAYLOAD / 254 + 2) /* COBS + delimiter */

typedef enum iwp_type {
  IWP_HELLO = 0x01,          /* either way: version and identity */
  IWP_MOTORS = 0x10,         /* host -> board: wheel powers */
  IWP_REPORT_CONFIG = 0x11,  /* host -> board: what to report, how often */
  IWP_PROXIMITY = 0x20,      /* board -> host: proximity channels */
  IWP_ENCODERS = 0x21,       /* board -> host: encoder ticks */
  IWP_INPUTS = 0x22,         /* board -> host: bumper, joystick */
  IWP_STATUS = 0x23          /* board -> host: status and fault flags */
} iwp_type;

typedef enum iwp_prox_status {
  IWP_PROX_OK = 0,
  IWP_PROX_NO_ECHO = 1, /* nothing within the sensor's range */
  IWP_PROX_INVALID = 2  /* no usable reading (sensor fault, not yet measured) */
} iwp_prox_status;

typedef struct iwp_channel {
  uint8_t kind;   /* 0: millimetres (sonar), 1: raw ADC counts (IR) */
  uint8_t status; /* iwp_prox_status */
  uint16_t value; /* mm or counts; 0 unless status is OK */
} iwp_channel;

/* Status flags (iwp_status.flags) and fault flags (iwp_status.faults). */
#define IWP_STATUS_MOTORS_ENABLED 0x0001u
#define IWP_STATUS_VIRTUAL_STALE 0x0002u /* augmented mode serving real readings only */
#define IWP_STATUS_LOCKSTEP 0x0004u
#define IWP_FAULT_WATCHDOG 0x0001u       /* no motor command in time: motors zeroed */
#define IWP_FAULT_BOARDS_SILENT 0x0002u  /* the real boards stopped answering: motors zeroed */
#define IWP_FAULT_SENSOR 0x0004u

/* Report mask bits (iwp_report_config.mask). */
#define IWP_REPORT_PROXIMITY 0x01u
#define IWP_REPORT_ENCODERS 0x02u
#define IWP_REPORT_INPUTS 0x04u
#define IWP_REPORT_STATUS 0x08u

typedef struct iwp_msg {
  uint8_t type;      /* iwp_type */
  uint16_t sequence; /* per sender, incremented per frame, wrapping */
  union {
    struct { uint8_t version_major, version_minor; uint16_t board_id; } hello;
    struct { int16_t left, right; uint8_t enable; } motors;           /* +-10000 */
    struct { uint16_t period_ms; uint8_t mask; } report_config;
    struct { uint32_t time_us; uint8_t count; iwp_channel ch[IWP_MAX_CHANNELS]; } proximity;
    struct { uint32_t time_us; int32_t left, right; } encoders;
    struct { uint32_t time_us; uint8_t bumper; int16_t joy_x, joy_y; } inputs;
    struct { uint32_t time_us; uint16_t flags, faults; } status;
  } u;
} iwp_msg;

/** CRC-16/CCITT-FALSE of n bytes. */
uint16_t iwp_crc16(const uint8_t* data, size_t n);

/** Encodes a message as one frame (COBS plus the 0x00 delimiter). Returns the frame's length, or 0
 *  if the message is invalid (unknown type, too many channels) or cap is too small. */
size_t iwp_encode(const iwp_msg* msg, uint8_t* out, size_t cap);

/** Decodes one frame's content (without the delimiter). 0 on success; otherwise why:
 *  1 COBS error, 2 too short, 3 CRC mismatch, 4 unknown type, 5 bad length, 6 other version. */
int iwp_decode_frame(const uint8_t* frame, size_t n, iwp_msg* out);

typedef struct iwp_counters {
  uint64_t frames;         /* decoded messages */
  uint64_t garbage_bytes;  /* bytes dropped outside valid frames */
  uint64_t cobs_errors, too_short, crc_errors, unknown_types, bad_lengths, other_versions;
  uint64_t oversize;       /* frames longer than IWP_MAX_FRAME, dropped */
  uint64_t sequence_gaps;  /* messages whose sequence was not the previous + 1 */
} iwp_counters;

/** A streaming decoder: feed it bytes as they arrive; it yields messages. No allocation. */
typedef struct iwp_decoder {
  uint8_t buf[IWP_MAX_FRAME];
  size_t len;
  int overflow;            /* the current frame is too long: skip to the next delimiter */
  int have_sequence;
  uint16_t last_sequence;
  iwp_counters counters;
} iwp_decoder;

void iwp_decoder_init(iwp_decoder* d);
/** Adds every counter of `c` to `total` (a summary over several decoders or connections). */
void iwp_counters_add(iwp_counters* total, const iwp_counters* c);
/** Feeds bytes; calls `on_msg(user, msg)` for each message decoded. Returns messages decoded. */
int iwp_decoder_feed(iwp_decoder* d, const uint8_t* data, size_t n,
                     void (*on_msg)(void* user, const iwp_msg* msg), void* user);

#ifdef __cplusplus
}
#endif
#endif
