// SPDX-License-Identifier: MIT
// How the mission-drones get their UWB measurements (issue 14; scenario key `ranging`):
// - tdma-twr: the paper's (§IV): AD0 polls MD_j, AD_i i·slot later; DS-TWR 3-way, 1/N per MD;
// - tdoa: landed ADs beacon (core/swarm/beacon/), MDs only listen and fuse TDoAs;
// - broadcast-twr: MDs poll all ADs at once, M staggered responses, one final (core/swarm/broadcast_twr/).
#pragma once

#include <cstdint>
#include <string>

#include "core/swarm/beacon/beacon_schedule.hpp"

namespace landloc::sim {

enum class RangingMode : uint8_t { TdmaTwr, BroadcastTwr, Tdoa };
const char* to_string(RangingMode mode);
bool parse_ranging_mode(const std::string& name, RangingMode* out);

struct RangingConfig {
  RangingMode mode = RangingMode::TdmaTwr;
  // tdoa: the beacon cycle (its anchors count is set by the mission).
  swarm::BeaconSchedule beacon{};
};

}  // namespace landloc::sim
