/* SPDX-License-Identifier: MIT */
/* The example firmware under the names scenarios use (Firmware="avoid"), registered as any
 * firmware project's would be. Programs that offer the examples link this file as an object. */
#include "examples.h"
#include "iwhal/firmware.h"

IWH_FIRMWARE("joystick", iwfw_joystick_main);
IWH_FIRMWARE("avoid", iwfw_avoid_main);
IWH_FIRMWARE("door", iwfw_door_main);
