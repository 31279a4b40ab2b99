/* SPDX-License-Identifier: MIT */
/* The example firmware by the names scenarios use (Firmware="..."). */
#include "registry.h"

#include "examples.h"

const iwh_firmware_entry iwfw_table[] = {
    {"joystick", iwfw_joystick_main},
    {"avoid", iwfw_avoid_main},
    {"door", iwfw_door_main},
};
const int iwfw_table_size = (int)(sizeof iwfw_table / sizeof iwfw_table[0]);
