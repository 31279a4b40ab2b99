/* SPDX-License-Identifier: MIT */
/* Firmware by name: the registry both HAL backends share. A scenario's Firmware="NAME", iwsim's
 * and iwfw-serial's --firmware NAME, and a test's iwh_scenario_start all look names up here.
 *
 * A firmware is registered by its own translation unit with IWH_FIRMWARE (at load time, before
 * main), or by a call to iwh_firmware_register. A name not registered is looked up as the symbol
 * NAME (a `void NAME(void)`) in the shared objects loaded with iwh_firmware_load_library, in load
 * order (iwsim run --firmware-lib). Not for firmware code itself, which includes only hal.h. */
#ifndef IWHAL_FIRMWARE_H
#define IWHAL_FIRMWARE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** A firmware: a control loop that calls iwh_wait_cycle() once per cycle. */
typedef void (*iwh_firmware_main)(void);

#define IWH_MAX_FIRMWARE 256     /* registered names */
#define IWH_MAX_FIRMWARE_NAME 63 /* characters */
#define IWH_MAX_FIRMWARE_LIBS 32 /* loaded shared objects */

/** Registers `main` as `name` (copied). A later registration of the same name replaces the
 *  earlier one. 0 on success; -1 when the name is empty, too long or the registry is full. */
int iwh_firmware_register(const char* name, iwh_firmware_main main);

/** The firmware called `name`: registered, else the symbol `name` of a loaded library; NULL if
 *  neither. */
iwh_firmware_main iwh_firmware_find(const char* name);

/** Registered names, in registration order (libraries' symbols are not listed). */
int iwh_firmware_count(void);
const char* iwh_firmware_name(int i);

/** Loads a shared object (dlopen, symbols local to it) for iwh_firmware_find; its IWH_FIRMWARE
 *  registrations run as it loads. 0 on success; -1 with the reason in msg (cap bytes). */
int iwh_firmware_load_library(const char* path, char* msg, size_t cap);

/* Registers firmware `fn` as `name` when the program (or shared object) loads. Write it at file
 * scope in the firmware's own .c file, which must be linked as an object (not from a static
 * library, whose unreferenced members the linker leaves out). */
#if defined(__GNUC__)
#define IWH_FIRMWARE(name, fn)                                               \
  static void iwh_register_##fn(void) __attribute__((constructor));          \
  static void iwh_register_##fn(void) { (void)iwh_firmware_register(name, fn); } \
  struct iwh_firmware_##fn##_registered
#endif

#ifdef __cplusplus
}
#endif
#endif
