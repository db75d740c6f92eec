// SPDX-License-Identifier: MIT
// The "landloc" parameters turned into the stack's and the flight's configuration, with
// out-of-range values replaced by safe ones.
#pragma once

#include "flight_sequence.hpp"
#include "loco_algorithm.hpp"
#include "c/landloc_params.h"

namespace landloc::cf {

inline constexpr uint16_t kMinPollPeriodMs = 3;  // one 4-way DS-TWR takes < 3 ms (README figures)

AppConfig app_config_from(const landloc_params_t& p);
FlightPlan flight_plan_from(const landloc_params_t& p);

}  // namespace landloc::cf
