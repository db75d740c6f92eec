// SPDX-License-Identifier: MIT
// The scenario key `ranging` (issue 14): which of core's three protocols the mission-drones use
// (core/swarm/ranging_mode.hpp, the port's `landloc.rangingMode` too) and its schedule.
#pragma once

#include <cstdint>
#include <string>

#include "core/swarm/beacon/beacon_schedule.hpp"
#include "core/swarm/ranging_mode.hpp"

namespace landloc::sim {

using swarm::RangingMode;
using swarm::to_string;
bool parse_ranging_mode(const std::string& name, RangingMode* out);

struct RangingConfig {
  RangingMode mode = RangingMode::TdmaTwr;
  // tdoa: the beacon cycle (its anchors count is set by the mission).
  swarm::BeaconSchedule beacon{};
};

}  // namespace landloc::sim
