/* SPDX-License-Identifier: MIT */
/* Starting the serial HAL backend (firmware_shim/src/serial_backend.c) from a program's own main:
 * open the boards, then run the firmware function. Programs without a main of their own get the
 * backend's (iwh_serial_main: --tty, --baud, --cycle-ms, --cycles, --params, --firmware). Not for
 * firmware code itself. */
#ifndef IWHAL_SERIAL_H
#define IWHAL_SERIAL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Opens the tty at `path` (raw 8N1 at `baud`: 9600 to 921600), sets the firmware parameters
 *  ("name=number,...", may be NULL; anything else is refused), greets the boards and waits for
 *  their first report set. After `cycles` waits (< 0: never) iwh_wait_cycle stops the motors and
 *  ends the process with status 0. 0 on success; -1 (the tty or the boards failed) or -2 (a bad
 *  baud or parameter) with a message on stderr. */
int iwh_serial_open(const char* path, long baud, const char* params, uint32_t cycle_us, long cycles);

/** The backend's command line (what its main calls): runs the firmware named by --firmware, or
 *  the only one registered (iwhal/firmware.h). Returns the process exit code: 0 done, 1 the tty
 *  could not be opened or the boards refused, 2 bad usage. */
int iwh_serial_main(int argc, char** argv);
/** Sends a last zero motor command and closes the tty. */
void iwh_serial_close(void);

#ifdef __cplusplus
}
#endif
#endif
