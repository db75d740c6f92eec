/* SPDX-License-Identifier: MIT
 * Firmware build only: the real headers (through cf_firmware.h), then cf_api/firmware_api.h's
 * prototypes again. A prototype there that differs from the firmware's fails this file with
 * "conflicting types", so the declarations CI builds against cannot drift from the firmware. */
#if !defined(LANDLOC_CF_API_ONLY)
#include "cf_firmware.h"
#define LANDLOC_CF_API_PROTOTYPES_ONLY
#include "cf_api/firmware_api.h"
#endif
