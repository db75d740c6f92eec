// SPDX-License-Identifier: MIT
// The timing of broadcast DS-TWR (issue 14, item 3; the one-to-many DS-TWR of Decawave's
// TREK1000, facts only). One round per mission-drone and cycle: MD_j's poll RMARKER at cycle start
// + j·round, AD_i's response `reply_us + i·stagger_us` after it, the MD's final `final_offset_us()`
// after it. Every constant follows from the DW1000 airtimes (REFERENCE.md §3: preamble + SFD
// 139 µs before the RMARKER; a 16-byte frame ends ≈ 44 µs after it, a 42-byte final ≈ 71 µs) and
// the MCU turnaround (REFERENCE.md §3: 50–150 µs, the simulator's bounds), and a receiver that
// must be on when a frame's preamble begins:
// - reply 330 µs: the 9-byte poll ends 37 µs after its RMARKER, the AD's handler runs ≤ 150 µs
//   later and must program the delayed TX ≥ 139 µs before its RMARKER: 326 µs (the MD's receiver
//   comes on in hardware right after its poll, W4R);
// - stagger 340 µs: a response ends 44 µs after its RMARKER, the MD re-arms its receiver ≤ 150 µs
//   later, before the next response's 139-µs preamble: ≥ 333 µs;
// - final gap 350 µs after the last response's RMARKER: its handler (≤ 194 µs) or the window's
//   end, then the final programmed ≥ 139 µs ahead;
// - 370 µs from the final to the next MD's poll: the final's tail (71 µs), the ADs' turnaround
//   (≤ 150 µs), their receiver on before the poll's preamble (139 µs).
// With 4 ADs a round is 2.07 ms (REFERENCE.md's floor, ≈ 1.9 ms, takes typical turnarounds): 8 MDs
// poll every 16.6 ms, 60.4 rounds and 241 ranges per second each when nothing is lost (issue
// target: ≥ 240). The worst-case turnaround is what costs the margin.
#pragma once

#include <cstdint>

#include "core/swarm/tdma_schedule.hpp"

namespace landloc::swarm {

// The final carries (id, RX timestamp) for every AD: 12 + 6·M payload bytes ≤ 121.
inline constexpr uint8_t kMaxBroadcastAnchors = 16;

struct BroadcastSchedule {
  uint8_t anchors = 4;          // M: AD_0 … AD_{M−1} respond in this order
  uint8_t mission_drones = 8;   // N: MD_0 … MD_{N−1} poll in this order, one round per cycle
  uint32_t reply_us = 330;      // poll RMARKER → AD_0's response RMARKER
  uint32_t stagger_us = 340;    // between two ADs' responses
  uint32_t final_gap_us = 350;  // last response RMARKER → final RMARKER
  uint32_t after_final_us = 370;  // final RMARKER → the next MD's poll RMARKER (M ≤ 4; +10 µs per AD above)

  constexpr uint32_t response_offset_us(uint8_t i) const { return reply_us + uint32_t{i} * stagger_us; }
  constexpr uint32_t final_offset_us() const {
    return reply_us + uint32_t{anchors > 0 ? anchors - 1u : 0u} * stagger_us + final_gap_us;
  }
  // A longer final (more entries) stays longer on the air: 10 µs per AD above 4 keeps the margin.
  constexpr uint32_t round_us() const {
    return final_offset_us() + after_final_us + (anchors > 4 ? 10u * (anchors - 4u) : 0u);
  }
  constexpr uint32_t cycle_us() const { return uint32_t{mission_drones} * round_us(); }
  constexpr uint32_t round_offset_us(uint8_t md_index) const { return uint32_t{md_index} * round_us(); }
  constexpr bool valid() const {
    return anchors >= 1 && anchors <= kMaxBroadcastAnchors && mission_drones >= 1 &&
           mission_drones <= kMaxMissionDrones && reply_us >= 330 && stagger_us >= 335 && final_gap_us >= 340 &&
           after_final_us >= 365;
  }
};

}  // namespace landloc::swarm

namespace landloc::swarm {

// RMARKER → end of a frame of `bytes_with_fcs` bytes at 6.8 Mb/s (REFERENCE.md §3): the 21-symbol
// PHR (1025.64 ns each), then 8 bits per byte plus 48 Reed-Solomon bits per 330, 128.21 ns each.
constexpr uint32_t frame_tail_us(uint32_t bytes_with_fcs) {
  const uint32_t bits = 8u * bytes_with_fcs + 48u * ((8u * bytes_with_fcs + 329u) / 330u);
  return (21u * 102564u + bits * 12821u + 99999u) / 100000u;
}
// Start of a frame → its RMARKER: PLEN 128 + SFD 8 symbols of 1017.63 ns (REFERENCE.md §3).
inline constexpr uint32_t kPreambleAndSfdUs = 139;

// With frame authentication on (broadcast_auth.hpp: response and final sealed, 12 bytes more each)
// the schedule grows, and only then: the airtime, and the MCU time of the MACs (bench/results.json
// → mcu_instructions at 168 MHz: one AES block per started 16 bytes of header + payload +
// freshness; a 1-block poll seal 4 521 instructions ≈ 27 µs, a 3-block beacon 12 949 ≈ 77 µs, so
// ≈ 4 200 per further block; the response is 2 blocks ≈ 8 700 ≈ 52 µs to seal or verify, a 4-AD
// final 3 blocks ≈ 77 µs; interpolated from the measured counts, a lower bound at 1 instruction
// per cycle). The simulator gives the MCU no computing time; these are what the firmware needs:
// - reply 380 µs: the AD seals its response in the turnaround: 37 + 150 + 52 + 139 = 378 µs;
// - stagger 350 µs: a sealed response (28 B) ends 57 µs after its RMARKER: 57 + 150 + 139 = 346 µs
//   (the MD re-arms its receiver first and verifies the response, ≈ 52 µs, in the gap after);
// - final gap 480 µs: the last response's tail, the handler, its verification (a forged response
//   must not take an AD's entry in the final), the final's seal: 57 + 150 + 52 + 77 + 139 = 475 µs;
//   + 10 µs per AD above 4 (a 6-byte entry is 3/8 of a block, ≈ 10 µs of seal);
// - 390 µs from the final to the next poll: a sealed 4-AD final (54 B) ends 90 µs after its
//   RMARKER: 90 + 150 + 139 = 379 µs (the AD re-arms before verifying it, ≈ 81 µs).
// A 4-AD round: 2.30 ms instead of 2.07 (+11.1 %): 8 MDs poll every 18.4 ms, 54.3 rounds and 217
// ranges per second each (241 without security).
constexpr BroadcastSchedule sealed_broadcast_schedule(BroadcastSchedule s) {
  s.reply_us = s.reply_us > 380 ? s.reply_us : 380;
  s.stagger_us = s.stagger_us > 350 ? s.stagger_us : 350;
  const uint32_t gap = 480u + (s.anchors > 4 ? 10u * (s.anchors - 4u) : 0u);
  s.final_gap_us = s.final_gap_us > gap ? s.final_gap_us : gap;
  s.after_final_us = s.after_final_us > 390 ? s.after_final_us : 390;
  return s;
}

}  // namespace landloc::swarm
