/* SPDX-License-Identifier: MIT */
/* iwfw-serial: runs an example firmware against the serial HAL backend, i.e. on a tty: iwbridge's
 * pty, or the real chair's boards.
 *   iwfw-serial --tty PATH --firmware avoid|joystick|door [--params k=v,...] [--cycle-ms 100]
 *               [--cycles N] */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "examples.h"
#include "iwhal/serial.h"

static void on_signal(int sig) {
  (void)sig;
  iwh_serial_close(); /* stop the motors before leaving */
  _exit(130);
}

int main(int argc, char** argv) {
  const char *tty = NULL, *name = NULL, *params = NULL;
  long cycles = -1, cycle_ms = 100;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--tty") && i + 1 < argc) tty = argv[++i];
    else if (!strcmp(argv[i], "--firmware") && i + 1 < argc) name = argv[++i];
    else if (!strcmp(argv[i], "--params") && i + 1 < argc) params = argv[++i];
    else if (!strcmp(argv[i], "--cycles") && i + 1 < argc) cycles = atol(argv[++i]);
    else if (!strcmp(argv[i], "--cycle-ms") && i + 1 < argc) cycle_ms = atol(argv[++i]);
    else {
      fprintf(stderr, "iwfw-serial: unknown argument '%s'\n", argv[i]);
      return 2;
    }
  }
  void (*fw)(void) = NULL;
  if (name && !strcmp(name, "avoid")) fw = iwfw_avoid_main;
  if (name && !strcmp(name, "joystick")) fw = iwfw_joystick_main;
  if (name && !strcmp(name, "door")) fw = iwfw_door_main;
  if (!tty || !fw || cycle_ms <= 0) {
    fprintf(stderr,
            "usage: iwfw-serial --tty PATH --firmware avoid|joystick|door [--params k=v,...] "
            "[--cycle-ms 100] [--cycles N]\n");
    return 2;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  if (iwh_serial_open(tty, params, (uint32_t)(cycle_ms * 1000), cycles) != 0) return 1;
  fw();
  iwh_serial_close();
  return 0;
}
