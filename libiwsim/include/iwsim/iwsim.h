/* SPDX-License-Identifier: MIT */
/* iwsim: the whole public C API. */
#ifndef IWSIM_IWSIM_H
#define IWSIM_IWSIM_H
#include "base.h"
#include "map.h"
#include "sensor.h"
#include "robot.h"
#include "world.h"
#include "rng.h"
#include "scenario.h"
#endif
