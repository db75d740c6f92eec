// SPDX-License-Identifier: MIT
// How the mission-drones get their UWB measurements (issue 14): the simulator's scenario key
// `ranging: {mode}` and the Crazyflie port's `landloc.rangingMode` parameter (the values) name the
// same three protocols:
// - tdma-twr: the paper's (§IV): AD0 polls MD_j, AD_i i·slot later; DS-TWR 3-way, 1/N per MD;
// - broadcast-twr: each MD polls all ADs at once, M staggered responses, its next poll the final
//   of the round (core/swarm/broadcast_twr/);
// - tdoa: landed ADs beacon (core/swarm/beacon/), MDs only listen and fuse TDoAs.
#pragma once

#include <cstdint>

namespace landloc::swarm {

enum class RangingMode : uint8_t { TdmaTwr = 0, BroadcastTwr = 1, Tdoa = 2 };

constexpr const char* to_string(RangingMode mode) {
  switch (mode) {
    case RangingMode::TdmaTwr: return "tdma-twr";
    case RangingMode::BroadcastTwr: return "broadcast-twr";
    case RangingMode::Tdoa: return "tdoa";
  }
  return "?";
}

}  // namespace landloc::swarm
