// SPDX-License-Identifier: MIT
// When the landed ADs beacon: AD_i in slot i of every cycle, its RMARKER at
// cycle start + i·slot. A slot need only hold one beacon and the turnaround of the next AD: a
// 16-AD beacon (126 B with FCS) is on the air 316 µs, of which 177 µs follow the RMARKER
// (REFERENCE.md §3); the next AD sees it ≤ 150 µs later (MCU turnaround) and must program its
// delayed TX ≥ 139 µs (preamble + SFD) before its own RMARKER. 500 µs holds that with margin.
// The cycle is longer than M slots so that each AD beacons at 100 Hz (LPS TDoA3 anchors: 20–50
// Hz each) and the air stays mostly free.
#pragma once

#include <cstdint>

#include "core/swarm/beacon/beacon_frame.hpp"

namespace landloc::swarm {

struct BeaconSchedule {
  uint8_t anchors = 4;        // M
  uint32_t slot_us = 500;
  uint32_t cycle_us = 10000;  // one beacon per AD per cycle
  // How long before its RMARKER an AD programs its delayed TX: ≥ 139 µs of preamble and SFD,
  // and short enough that the previous slot's beacon (seen ≤ slot − 327 µs before) comes first.
  uint32_t program_lead_us = 170;

  constexpr uint32_t slot_offset_us(uint8_t index) const { return uint32_t{index} * slot_us; }
  constexpr bool valid() const {
    return anchors >= 2 && anchors <= kMaxBeaconAnchors && slot_us >= 400 && cycle_us >= uint32_t{anchors} * slot_us &&
           program_lead_us >= 150 && program_lead_us + 330 <= slot_us;
  }
};

}  // namespace landloc::swarm
