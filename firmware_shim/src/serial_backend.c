/* SPDX-License-Identifier: MIT */
/* The serial HAL backend: the same hal.h over the boards' protocol (bridge/PROTOCOL.md) on a tty,
 * to iwbridge's pty or to the real boards. One firmware per process.
 *
 * Each iwh_wait_cycle() sends the motor command, then waits for the next report set (PROXIMITY,
 * ENCODERS, INPUTS, then STATUS, which ends a set). Firmware time is the boards' time from the
 * reports; in iwbridge's lockstep mode that is simulation time, so a run is reproducible. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "iwhal/hal.h"
#include "iwhal/serial.h"
#include "iwproto/protocol.h"

#define MAX_PARAMS 128
#define SET_TIMEOUT_MS 1000 /* a report set not complete by then is given up */
#define SILENT_MS 5000      /* no complete set for this long: the boards are gone */

static struct {
  int fd;
  iwp_decoder dec;
  uint16_t seq;
  uint32_t cycle_us;
  uint64_t time_us;
  uint32_t last_board_time;
  int have_time;
  long cycles_left; /* < 0: unlimited */
  float motors[2];
  int channels;
  iwp_channel ch[IWP_MAX_CHANNELS];
  int32_t enc[2];
  int bumper;
  float joy[2];
  int set_done; /* a STATUS arrived: the report set is complete */
  int hello;
  int missed_ms;   /* wall time since the last complete report set */
  long missed_sets;
  int nparams;
  char names[MAX_PARAMS][32];
  float values[MAX_PARAMS];
} g = {.fd = -1, .cycles_left = -1, .cycle_us = 100000};

static void on_msg(void* user, const iwp_msg* m) {
  (void)user;
  switch (m->type) {
    case IWP_HELLO: g.hello = 1; break;
    case IWP_PROXIMITY:
      g.channels = m->u.proximity.count;
      memcpy(g.ch, m->u.proximity.ch, sizeof g.ch[0] * (size_t)g.channels);
      break;
    case IWP_ENCODERS: g.enc[0] = m->u.encoders.left, g.enc[1] = m->u.encoders.right; break;
    case IWP_INPUTS:
      g.bumper = m->u.inputs.bumper;
      g.joy[0] = m->u.inputs.joy_x / 10000.0f;
      g.joy[1] = m->u.inputs.joy_y / 10000.0f;
      break;
    case IWP_STATUS: {
      /* The boards' clock wraps at 2^32 us: extend it. */
      const uint32_t t = m->u.status.time_us;
      g.time_us = g.have_time ? g.time_us + (uint32_t)(t - g.last_board_time) : t;
      g.last_board_time = t;
      g.have_time = 1;
      g.set_done = 1;
      break;
    }
    default: break;
  }
}

static int send_msg(iwp_msg* m) {
  uint8_t frame[IWP_MAX_FRAME];
  m->sequence = g.seq++;
  const size_t n = iwp_encode(m, frame, sizeof frame);
  for (size_t at = 0; at < n;) {
    const ssize_t w = write(g.fd, frame + at, n - at);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return -1;
    at += (size_t)w;
  }
  return 0;
}

/* Reads until `*flag` is set or timeout_ms passes. 0 on success. The caller clears the flag
 * before the request whose answer it waits for (an answer may come in the same read as another
 * message). */
static int wait_for(int* flag, int timeout_ms) {
  while (!*flag) {
    struct pollfd p = {g.fd, POLLIN, 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return -1; /* timed out */
    if (r < 0) return -2;
    uint8_t buf[512];
    const ssize_t n = read(g.fd, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return -2; /* the line is gone */
    iwp_decoder_feed(&g.dec, buf, (size_t)n, on_msg, NULL);
  }
  return 0;
}

static void send_motors(float l, float r, int enable) {
  iwp_msg m;
  memset(&m, 0, sizeof m);
  m.type = IWP_MOTORS;
  m.u.motors.left = (int16_t)lroundf(l * 10000.0f);
  m.u.motors.right = (int16_t)lroundf(r * 10000.0f);
  m.u.motors.enable = (uint8_t)enable;
  send_msg(&m);
}

static speed_t baud_constant(long baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    default: return B0;
  }
}

/* "name=number,..." into the parameter table; -1 (with a message) on anything else. */
static int read_params(const char* params) {
  g.nparams = 0;
  for (const char* p = params; p && *p;) {
    const char* eq = strchr(p, '=');
    const char* comma = strchr(p, ',');
    if (!comma) comma = p + strlen(p);
    if (!eq || eq > comma || eq == p || (size_t)(eq - p) >= sizeof g.names[0]) {
      fprintf(stderr, "--params: \"%.*s\" is not name=number (names up to %d characters)\n",
              (int)(comma - p), p, (int)sizeof g.names[0] - 1);
      return -1;
    }
    if (g.nparams == MAX_PARAMS) {
      fprintf(stderr, "--params: more than %d parameters\n", MAX_PARAMS);
      return -1;
    }
    char* end = NULL;
    const double v = strtod(eq + 1, &end);
    if (end == eq + 1 || end != comma || !isfinite(v)) {
      fprintf(stderr, "--params: \"%.*s\" is not name=number\n", (int)(comma - p), p);
      return -1;
    }
    memcpy(g.names[g.nparams], p, (size_t)(eq - p));
    g.names[g.nparams][eq - p] = '\0';
    g.values[g.nparams++] = (float)v; /* as the simulated backend reads them */
    p = *comma ? comma + 1 : comma;
  }
  return 0;
}

int iwh_serial_open(const char* path, long baud, const char* params, uint32_t cycle_us,
                    long cycles) {
  const speed_t speed = baud_constant(baud);
  if (speed == B0) {
    fprintf(stderr, "%s: baud %ld is not one of 9600 19200 38400 57600 115200 230400 460800 921600\n",
            path, baud);
    return -2;
  }
  if (read_params(params) != 0) return -2;
  g.fd = open(path, O_RDWR | O_NOCTTY);
  if (g.fd < 0) {
    fprintf(stderr, "%s: cannot open: %s\n", path, strerror(errno));
    return -1;
  }
  struct termios t;
  if (tcgetattr(g.fd, &t) == 0) {
    cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cc[VMIN] = 1;
    t.c_cc[VTIME] = 0;
    cfsetispeed(&t, speed);
    cfsetospeed(&t, speed);
    tcsetattr(g.fd, TCSANOW, &t);
  }
  iwp_decoder_init(&g.dec);
  g.cycle_us = cycle_us;
  g.cycles_left = cycles;
  iwp_msg hello;
  memset(&hello, 0, sizeof hello);
  hello.type = IWP_HELLO;
  hello.u.hello.version_major = IWP_VERSION;
  g.hello = 0;
  g.set_done = 0;
  if (send_msg(&hello) != 0 || wait_for(&g.hello, 5000) != 0) {
    fprintf(stderr, "%s: no HELLO from the boards\n", path);
    return -1;
  }
  if (wait_for(&g.set_done, 5000) != 0) { /* the first report set */
    fprintf(stderr, "%s: no reports from the boards\n", path);
    return -1;
  }
  return 0;
}

void iwh_serial_close(void) {
  if (g.fd < 0) return;
  send_motors(0, 0, 0); /* safety: the last word is "motors off" (not a control cycle) */
  close(g.fd);
  g.fd = -1;
}

/* ---- the HAL ---- */
uint64_t iwh_time_us(void) { return g.time_us; }
uint32_t iwh_time_ms(void) { return (uint32_t)(g.time_us / 1000); }
uint32_t iwh_cycle_us(void) { return g.cycle_us; }

void iwh_motors(float left, float right) {
  left = left != left ? 0 : (left > 1 ? 1 : (left < -1 ? -1 : left));
  right = right != right ? 0 : (right > 1 ? 1 : (right < -1 ? -1 : right));
  g.motors[0] = left;
  g.motors[1] = right;
}

int iwh_proximity_channels(void) { return g.channels; }
iwh_prox_kind iwh_proximity_kind(int ch) {
  return ch >= 0 && ch < g.channels && g.ch[ch].kind == 1 ? IWH_PROX_IR_RAW : IWH_PROX_SONAR_MM;
}
iwh_proximity iwh_proximity_read(int ch) {
  iwh_proximity out = {IWH_PROX_FAULT, 0};
  if (ch < 0 || ch >= g.channels) return out;
  if (g.ch[ch].status == IWP_PROX_OK) out.status = IWH_PROX_OK, out.value = g.ch[ch].value;
  else if (g.ch[ch].status == IWP_PROX_NO_ECHO) out.status = IWH_PROX_NO_ECHO;
  return out;
}
int32_t iwh_encoder(int wheel) { return wheel == 0 || wheel == 1 ? g.enc[wheel] : 0; }
int iwh_bumper(void) { return g.bumper; }
void iwh_joystick(float* x, float* y) {
  if (x) *x = g.joy[0];
  if (y) *y = g.joy[1];
}
float iwh_param(const char* name, float fallback) {
  for (int i = g.nparams - 1; i >= 0; --i)
    if (name && strcmp(g.names[i], name) == 0) return g.values[i];
  return fallback;
}
void iwh_log(const char* fmt, ...) {
  char line[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  fprintf(stderr, "t=%.3f: %s\n", (double)g.time_us * 1e-6, line);
}

void iwh_wait_cycle(void) {
  if (g.cycles_left == 0) { /* the run asked for is over */
    iwh_serial_close();
    exit(0);
  }
  if (g.cycles_left > 0) --g.cycles_left;
  g.set_done = 0;
  send_motors(g.motors[0], g.motors[1], 1);
  /* A report set whose STATUS was lost or corrupted never completes: after SET_TIMEOUT_MS the
   * cycle goes on with the readings that did arrive (the last ones otherwise). Boards silent for
   * SILENT_MS, or a line that is gone, stop the chair. */
  const int r = wait_for(&g.set_done, SET_TIMEOUT_MS);
  if (r == 0) {
    g.missed_ms = 0;
    return;
  }
  g.missed_ms += SET_TIMEOUT_MS;
  if (r == -1 && g.missed_ms < SILENT_MS) {
    if (g.missed_sets++ == 0) fprintf(stderr, "a report set did not complete: going on with the last readings\n");
    return;
  }
  fprintf(stderr, "the boards stopped answering: stopping\n");
  iwh_serial_close();
  exit(3);
}
