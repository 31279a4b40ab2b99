/* SPDX-License-Identifier: MIT */
/* iwfw-serial: runs an example firmware against the serial HAL backend, i.e. on a tty: iwbridge's
 * pty, or the real chair's boards.
 *   iwfw-serial --tty PATH --firmware avoid|joystick|door [--params k=v,...] [--cycle-ms 100]
 *               [--cycles N]
 * Exit codes: 0 done, 1 the tty could not be opened or the boards refused, 2 bad usage. */
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "examples.h"
#include "iwhal/serial.h"

static const char kUsage[] =
    "usage: iwfw-serial --tty PATH --firmware avoid|joystick|door [--params k=v,...] "
    "[--cycle-ms 100] [--cycles N]\n"
    "       iwfw-serial --help | --version\n";

static void on_signal(int sig) {
  (void)sig;
  iwh_serial_close(); /* stop the motors before leaving */
  _exit(130);
}

/* A whole number in [lo, hi], all of `text` (so "1x", "abc" and "" are refused); else exit 2. */
static long whole(const char* option, const char* text, long lo, long hi) {
  char* end = NULL;
  errno = 0;
  const long v = strtol(text, &end, 10);
  if (errno || end == text || *end != '\0' || v < lo || v > hi) {
    fprintf(stderr, "iwfw-serial: --%s %s: not a whole number in [%ld, %ld]\n", option, text, lo, hi);
    exit(2);
  }
  return v;
}

int main(int argc, char** argv) {
  const char *tty = NULL, *name = NULL, *params = NULL;
  long cycles = -1, cycle_ms = 100;
  static const struct option kOptions[] = {
      {"tty", required_argument, NULL, 't'},      {"firmware", required_argument, NULL, 'f'},
      {"params", required_argument, NULL, 'p'},   {"cycles", required_argument, NULL, 'n'},
      {"cycle-ms", required_argument, NULL, 'c'}, {"help", no_argument, NULL, 'h'},
      {"version", no_argument, NULL, 'v'},        {NULL, 0, NULL, 0}};
  opterr = 0; /* the messages below name the option */
  for (int opt; (opt = getopt_long(argc, argv, "", kOptions, NULL)) != -1;) {
    switch (opt) {
      case 't': tty = optarg; break;
      case 'f': name = optarg; break;
      case 'p': params = optarg; break;
      case 'n': cycles = whole("cycles", optarg, 1, 1000000000L); break;
      case 'c': cycle_ms = whole("cycle-ms", optarg, 1, 60000); break;
      case 'h': fputs(kUsage, stdout); return 0;
      case 'v': puts("iwfw-serial " IWSIM_VERSION); return 0;
      default:
        if (optopt) fprintf(stderr, "iwfw-serial: --%s needs a value\n", argv[optind - 1] + 2);
        else fprintf(stderr, "iwfw-serial: unknown option '%s'\n", argv[optind - 1]);
        fputs(kUsage, stderr);
        return 2;
    }
  }
  if (optind < argc) {
    fprintf(stderr, "iwfw-serial: unexpected argument '%s'\n%s", argv[optind], kUsage);
    return 2;
  }
  void (*fw)(void) = NULL;
  if (name && !strcmp(name, "avoid")) fw = iwfw_avoid_main;
  if (name && !strcmp(name, "joystick")) fw = iwfw_joystick_main;
  if (name && !strcmp(name, "door")) fw = iwfw_door_main;
  if (!tty || !name) {
    fprintf(stderr, "iwfw-serial: --tty and --firmware are needed\n%s", kUsage);
    return 2;
  }
  if (!fw) {
    fprintf(stderr, "iwfw-serial: --firmware %s: no firmware of that name (avoid, joystick, door)\n", name);
    return 2;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  if (iwh_serial_open(tty, params, (uint32_t)(cycle_ms * 1000), cycles) != 0) return 1;
  fw();
  iwh_serial_close();
  return 0;
}
