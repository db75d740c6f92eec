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

#include "core/security/cmac_mcu_time.hpp"
#include "core/swarm/beacon/beacon_frame.hpp"
#include "core/swarm/broadcast_twr/broadcast_schedule.hpp"  // frame_tail_us, kPreambleAndSfdUs: the DW1000's airtimes
#include "core/uwb/frame_auth.hpp"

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

// With frame authentication on (beacon_auth.hpp) the beacon is sealed after its TX timestamp is
// fixed and before the delayed TX is programmed: the AD builds it when the timer fires
// program_lead_us before its RMARKER, and the DW1000 must have the frame and the TX time before
// the preamble starts, 139 µs before the RMARKER. The plain lead (170 µs) leaves 31 µs, and
// sealing a 4-AD beacon costs ≈ 125 µs of MCU time (security/cmac_mcu_time.hpp: 3 AES blocks):
// it does not fit. The sealed schedule, used only with security on, leaves room for it:
// - lead = 139 µs + the seal + the SPI transfer of the frame and the TX registers + 20 µs of timer
//   slack (4 ADs: 139 + 125 + 41 + 20 = 325 µs);
// - slot ≥ the previous slot's sealed beacon's tail after its RMARKER + 150 µs of handler
//   latency + its verification (its entry and, from a lower AD, the timing go into our beacon)
//   + the lead (4 ADs: 88 + 150 + 125 + 325 = 688 → 690 µs);
// - cycle ≥ M slots (the burst must fit: from 13 ADs on it grows past 10 ms, the beacon rate
//   falls below 100 Hz).
// A 4-AD burst takes 2.76 ms of the 10 ms cycle instead of 2.0.
inline constexpr uint32_t kBeaconHandlerLatencyUs = 150;  // REFERENCE.md §3: interrupt → handler, ≤ 150 µs
inline constexpr uint32_t kBeaconTimerSlackUs = 20;
// A sealed beacon of M ADs: its signed bytes (header, payload, epoch, counter) and its length on air with FCS.
constexpr size_t sealed_beacon_signed_bytes(uint8_t anchors) {
  return uwb::kHeaderLength + beacon_payload_length(static_cast<uint8_t>(anchors > 0 ? anchors - 1 : 0)) +
         uwb::kFreshnessLength;
}
constexpr uint32_t sealed_beacon_air_bytes(uint8_t anchors) {
  return static_cast<uint32_t>(sealed_beacon_signed_bytes(anchors) + uwb::kTagLength + uwb::kFcsLength);
}
// SPI (the Loco deck's 21 MHz: ≈ 0.4 µs a byte) of the frame, and the DX_TIME / TX_FCTRL /
// SYS_CTRL writes with their chip-select and set-up overhead (20 µs).
constexpr uint32_t beacon_tx_program_us(uint32_t air_bytes) { return 20u + (air_bytes * 2u + 4u) / 5u; }
// What must fit between the timer and the preamble: the seal and the programming of the TX.
constexpr uint32_t sealed_beacon_work_us(uint8_t anchors) {
  return security::cmac_mcu_us(sealed_beacon_signed_bytes(anchors)) + beacon_tx_program_us(sealed_beacon_air_bytes(anchors));
}
constexpr uint32_t sealed_beacon_lead_us(uint8_t anchors) {
  return kPreambleAndSfdUs + sealed_beacon_work_us(anchors) + kBeaconTimerSlackUs;
}
constexpr uint32_t sealed_beacon_slot_us(uint8_t anchors) {
  const uint32_t lead = sealed_beacon_lead_us(anchors);
  const uint32_t need = frame_tail_us(sealed_beacon_air_bytes(anchors)) + kBeaconHandlerLatencyUs +
                        security::cmac_mcu_us(sealed_beacon_signed_bytes(anchors)) + lead;
  const uint32_t slot = (need + 9u) / 10u * 10u;
  return slot > lead + 330u ? slot : lead + 330u;  // BeaconSchedule::valid()'s bound (a 16-AD plain beacon)
}
// Whether `s` leaves a sealing AD the time its MCU needs (BeaconAnchorRole::start refuses one that does not).
constexpr bool leaves_time_to_seal(const BeaconSchedule& s) {
  return s.program_lead_us >= sealed_beacon_lead_us(s.anchors) && s.slot_us >= sealed_beacon_slot_us(s.anchors) &&
         s.cycle_us >= uint32_t{s.anchors} * s.slot_us;
}
constexpr BeaconSchedule sealed_beacon_schedule(BeaconSchedule s) {
  const uint32_t lead = sealed_beacon_lead_us(s.anchors), slot = sealed_beacon_slot_us(s.anchors);
  s.program_lead_us = s.program_lead_us > lead ? s.program_lead_us : lead;
  s.slot_us = s.slot_us > slot ? s.slot_us : slot;
  const uint32_t burst = uint32_t{s.anchors} * s.slot_us;
  s.cycle_us = s.cycle_us > burst ? s.cycle_us : burst;
  return s;
}

}  // namespace landloc::swarm
