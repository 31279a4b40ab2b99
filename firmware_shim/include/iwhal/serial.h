/* SPDX-License-Identifier: MIT */
/* Starting the serial HAL backend (firmware_shim/src/serial_backend.c): a firmware's main program
 * opens the boards, then runs its firmware function. Not for firmware code itself. */
#ifndef IWHAL_SERIAL_H
#define IWHAL_SERIAL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Opens the tty at `path` (raw, 115200 8N1), sets the firmware parameters ("name=value,...",
 *  may be NULL), greets the boards and waits for their first report set. After `cycles` waits
 *  (< 0: never) iwh_wait_cycle stops the motors and ends the process with status 0. 0 on success;
 *  -1 with a message on stderr. */
int iwh_serial_open(const char* path, const char* params, uint32_t cycle_us, long cycles);
/** Sends a last zero motor command and closes the tty. */
void iwh_serial_close(void);

#ifdef __cplusplus
}
#endif
#endif
