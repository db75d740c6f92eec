/* SPDX-License-Identifier: MIT
 * The "landloc" parameter group. A C file because the firmware's PARAM_* macros do not compile
 * in C++ under -Werror=write-strings (REFERENCE.md §4). */
#include "landloc_params.h"

#if defined(LANDLOC_CF_API_ONLY)
#include "cf_api/firmware_api.h"
#else
#include "param.h"
#endif

landloc_params_t landlocParams = {
    .role = 0,
    .id = 1,
    .firstPeer = 10,
    .peers = 1,
    .method = 1,
    .fly = 0,
    .periodMs = 10,
    .antDelay = 16436,
    .x = 0.0f,
    .y = 0.0f,
    .z = 0.0f,
    .stdDev = 0.25f,
    .height = 0.5f,
    .flyTime = 4.0f,
};

PARAM_GROUP_START(landloc)
PARAM_ADD(PARAM_UINT8, role, &landlocParams.role)
PARAM_ADD(PARAM_UINT8, id, &landlocParams.id)
PARAM_ADD(PARAM_UINT8, firstPeer, &landlocParams.firstPeer)
PARAM_ADD(PARAM_UINT8, peers, &landlocParams.peers)
PARAM_ADD(PARAM_UINT8, method, &landlocParams.method)
PARAM_ADD(PARAM_UINT8, fly, &landlocParams.fly)
PARAM_ADD(PARAM_UINT16, periodMs, &landlocParams.periodMs)
PARAM_ADD(PARAM_UINT16, antDelay, &landlocParams.antDelay)
PARAM_ADD(PARAM_FLOAT, x, &landlocParams.x)
PARAM_ADD(PARAM_FLOAT, y, &landlocParams.y)
PARAM_ADD(PARAM_FLOAT, z, &landlocParams.z)
PARAM_ADD(PARAM_FLOAT, stdDev, &landlocParams.stdDev)
PARAM_ADD(PARAM_FLOAT, height, &landlocParams.height)
PARAM_ADD(PARAM_FLOAT, flyTime, &landlocParams.flyTime)
PARAM_GROUP_STOP(landloc)
