// SPDX-License-Identifier: MIT
#include "sim/fault_twin.hpp"

namespace landloc::sim {

MissionConfig twin_of(const MissionConfig& faulty) {
  MissionConfig twin = faulty;
  if (faulty.faults.attacker.rate_hz > 0.0) {
    twin.faults.attacker = AttackerConfig{};
    return twin;
  }
  twin.channel = ChannelParams{};
  twin.faults = FaultConfig{};
  return twin;
}

}  // namespace landloc::sim
