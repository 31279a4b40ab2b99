/* SPDX-License-Identifier: MIT */
/* The example firmware by the names scenarios use. Part of the simulated side (it names HAL mains
 * for iwh_scenario_start); firmware itself never includes it. */
#ifndef IWFW_REGISTRY_H
#define IWFW_REGISTRY_H
#include "iwhal/scenario.h"
#ifdef __cplusplus
extern "C" {
#endif
extern const iwh_firmware_entry iwfw_table[];
extern const int iwfw_table_size;
#ifdef __cplusplus
}
#endif
#endif
