/* SPDX-License-Identifier: MIT */
/* The serial backend's command line: a firmware linked against iwhal_serial needs no main of its
 * own (this archive member supplies one when the program has none).
 *   PROGRAM --tty PATH [--firmware NAME] [--baud 115200] [--params k=v,...] [--cycle-ms 100]
 *           [--cycles N] [--firmware-lib LIB.so]...
 * Exit codes: 0 done, 1 the tty could not be opened or the boards refused, 2 bad usage. */
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "iwhal/firmware.h"
#include "iwhal/serial.h"

static const char* g_prog = "iwfw-serial";

static void usage(FILE* f) {
  fprintf(f,
          "usage: %s --tty PATH [--firmware NAME] [--baud 115200] [--params k=v,...]\n"
          "       [--cycle-ms 100] [--cycles N] [--firmware-lib LIB.so]...\n"
          "       %s --help | --version | --list\n"
          "  runs a registered firmware (or a symbol of a --firmware-lib) on the chair's boards\n"
          "  over a tty: iwbridge's pty or the real boards. Without --firmware: the only one\n"
          "  registered.\n",
          g_prog, g_prog);
}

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
    fprintf(stderr, "%s: --%s %s: not a whole number in [%ld, %ld]\n", g_prog, option, text, lo, hi);
    exit(2);
  }
  return v;
}

static void list_names(FILE* f) {
  for (int i = 0; i < iwh_firmware_count(); ++i) fprintf(f, "%s%s", i ? ", " : "", iwh_firmware_name(i));
  if (!iwh_firmware_count()) fputs("none", f);
}

int iwh_serial_main(int argc, char** argv) {
  const char *tty = NULL, *name = NULL, *params = NULL;
  long cycles = -1, cycle_ms = 100, baud = 115200;
  if (argc > 0 && argv[0]) {
    const char* slash = strrchr(argv[0], '/');
    g_prog = slash ? slash + 1 : argv[0];
  }
  static const struct option kOptions[] = {
      {"tty", required_argument, NULL, 't'},      {"firmware", required_argument, NULL, 'f'},
      {"params", required_argument, NULL, 'p'},   {"cycles", required_argument, NULL, 'n'},
      {"cycle-ms", required_argument, NULL, 'c'}, {"baud", required_argument, NULL, 'b'},
      {"firmware-lib", required_argument, NULL, 'l'}, {"list", no_argument, NULL, 'L'},
      {"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, 'v'},
      {NULL, 0, NULL, 0}};
  opterr = 0; /* the messages below name the option */
  int list = 0;
  for (int opt; (opt = getopt_long(argc, argv, "", kOptions, NULL)) != -1;) {
    char msg[512];
    switch (opt) {
      case 't': tty = optarg; break;
      case 'f': name = optarg; break;
      case 'p': params = optarg; break;
      case 'n': cycles = whole("cycles", optarg, 1, 1000000000L); break;
      case 'c': cycle_ms = whole("cycle-ms", optarg, 1, 60000); break;
      case 'b': baud = whole("baud", optarg, 1, 4000000); break;
      case 'l':
        if (iwh_firmware_load_library(optarg, msg, sizeof msg) != 0) {
          fprintf(stderr, "%s: --firmware-lib %s: %s\n", g_prog, optarg, msg);
          return 2;
        }
        break;
      case 'L': list = 1; break;
      case 'h': usage(stdout); return 0;
      case 'v': printf("%s (iwsim %s)\n", g_prog, IWSIM_VERSION); return 0;
      default:
        if (optopt) fprintf(stderr, "%s: %s needs a value\n", g_prog, argv[optind - 1]);
        else fprintf(stderr, "%s: unknown option '%s'\n", g_prog, argv[optind - 1]);
        usage(stderr);
        return 2;
    }
  }
  if (optind < argc) {
    fprintf(stderr, "%s: unexpected argument '%s'\n", g_prog, argv[optind]);
    usage(stderr);
    return 2;
  }
  if (list) {
    list_names(stdout);
    fputc('\n', stdout);
    return 0;
  }
  if (!tty) {
    fprintf(stderr, "%s: --tty is needed\n", g_prog);
    usage(stderr);
    return 2;
  }
  if (!name) {
    if (iwh_firmware_count() != 1) {
      fprintf(stderr, "%s: --firmware is needed (registered: ", g_prog);
      list_names(stderr);
      fputs(")\n", stderr);
      return 2;
    }
    name = iwh_firmware_name(0);
  }
  iwh_firmware_main fw = iwh_firmware_find(name);
  if (!fw) {
    fprintf(stderr, "%s: --firmware %s: no firmware of that name (registered: ", g_prog, name);
    list_names(stderr);
    fputs(")\n", stderr);
    return 2;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  const int opened = iwh_serial_open(tty, baud, params, (uint32_t)(cycle_ms * 1000), cycles);
  if (opened != 0) return opened == -2 ? 2 : 1;
  fw();
  iwh_serial_close();
  return 0;
}

int main(int argc, char** argv) { return iwh_serial_main(argc, argv); }
