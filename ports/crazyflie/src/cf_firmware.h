// SPDX-License-Identifier: MIT
// The one place the port includes crazyflie-firmware from. In the firmware build these are the
// real headers; in CI (LANDLOC_CF_API_ONLY, no firmware tree) it is cf_api/firmware_api.h, which
// declares the same names with the same signatures.
#pragma once

#if defined(LANDLOC_CF_API_ONLY)
#include "cf_api/firmware_api.h"
#else
#ifdef __cplusplus
extern "C" {
#endif
#include "FreeRTOS.h"
#include "task.h"
#include "system.h"
#include "usec_time.h"
#include "console.h"
#include "libdw1000.h"
#include "locodeck.h"
#include "lpsTwrTag.h"
#include "estimator.h"
#include "log.h"
#include "supervisor.h"
// crtp_commander_high_level.h names enum trajectory_state without declaring it: fine in C, an
// error in C++ unless planner.h (which defines it) comes first.
#include "planner.h"
#include "crtp_commander_high_level.h"
#include "app.h"
#ifdef __cplusplus
}
#endif
#endif
