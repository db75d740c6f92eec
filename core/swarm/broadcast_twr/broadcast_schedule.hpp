// SPDX-License-Identifier: MIT
// The timing of broadcast DS-TWR (issue 14, item 3; the one-to-many DS-TWR of Decawave's
// TREK1000, facts only), chained: an MD's next poll is the final of its previous round, so a round
// is one poll and M responses, nothing else. One round per mission-drone and cycle: MD_j's poll
// RMARKER at cycle start + j·round, AD_i's response `reply_us + i·stagger_us` after it, and the
// next MD's poll `after_last_us` after the last response. Every constant follows from the DW1000
// airtimes (REFERENCE.md §3: preamble + SFD 139 µs before the RMARKER; the 9-byte poll ends 37 µs
// after it, the 23-byte response 52 µs) and the MCU turnaround (REFERENCE.md §3: 50–150 µs, the
// simulator's bounds), and a receiver that must be on when a frame's preamble begins:
// - reply 330 µs: the poll ends 37 µs after its RMARKER, the AD's handler runs ≤ 150 µs later and
//   must program the delayed TX ≥ 139 µs before its RMARKER: 326 µs (the MD's receiver comes on in
//   hardware right after its poll, W4R);
// - stagger 345 µs: a response ends 52 µs after its RMARKER, the MD re-arms its receiver ≤ 150 µs
//   later, before the next response's 139-µs preamble: ≥ 341 µs;
// - 345 µs from the last response to the next MD's poll: that response's tail (52 µs), the last
//   AD's turnaround to its receiver (≤ 150 µs), on before the poll's preamble (139 µs).
// With 4 ADs a round is 1.71 ms (the final of the unchained form, 2.07 ms, is gone): 8 MDs poll
// every 13.7 ms, 73.1 rounds and 292 ranges per second each when nothing is lost (issue target:
// ≥ 240). A returned range needs four frames (poll, response, next poll, next response) instead of
// five: with 1 % loss per frame 96 % of them arrive.
#pragma once

#include <cstdint>

#include "core/swarm/tdma_schedule.hpp"

namespace landloc::swarm {

inline constexpr uint8_t kMaxBroadcastAnchors = 16;

struct BroadcastSchedule {
  uint8_t anchors = 4;          // M: AD_0 … AD_{M−1} respond in this order
  uint8_t mission_drones = 8;   // N: MD_0 … MD_{N−1} poll in this order, one round per cycle
  uint32_t reply_us = 330;      // poll RMARKER → AD_0's response RMARKER
  uint32_t stagger_us = 345;    // between two ADs' responses
  uint32_t after_last_us = 345;  // last response RMARKER → the next MD's poll RMARKER

  constexpr uint32_t response_offset_us(uint8_t i) const { return reply_us + uint32_t{i} * stagger_us; }
  constexpr uint32_t last_response_offset_us() const { return response_offset_us(static_cast<uint8_t>(anchors > 0 ? anchors - 1u : 0u)); }
  constexpr uint32_t round_us() const { return last_response_offset_us() + after_last_us; }
  constexpr uint32_t cycle_us() const { return uint32_t{mission_drones} * round_us(); }
  constexpr uint32_t round_offset_us(uint8_t md_index) const { return uint32_t{md_index} * round_us(); }
  constexpr bool valid() const {
    return anchors >= 1 && anchors <= kMaxBroadcastAnchors && mission_drones >= 1 &&
           mission_drones <= kMaxMissionDrones && reply_us >= 330 && stagger_us >= 341 && after_last_us >= 341;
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

// With frame authentication on (broadcast_auth.hpp: poll and response sealed, 12 bytes more each)
// the schedule grows, and only then: the airtime, and the MCU time of the MACs (bench/results.json
// → mcu_instructions at 168 MHz: one AES block per started 16 bytes of header + payload +
// freshness; with the byte-wise AES these times were sized on: verifying a 1-block poll 4 606
// instructions ≈ 28 µs (frame_verify_poll), a 3-block beacon seal 12 949 ≈ 77 µs, so ≈ 4 200 per
// further block; the response, 4 + 17 + 4 bytes, 2 blocks ≈ 8 700 ≈ 52 µs to seal or verify; a
// lower bound at 1 instruction per cycle. The T-table AES takes about a quarter — poll verify
// 1 334, response seal 2 164 / verify 2 444 — and the schedule keeps the old times as margin until
// a cycle count on the drone replaces them). The simulator gives the MCU no computing time; these
// are what the firmware needs:
// - reply 420 µs: a sealed poll (19 B) ends 49 µs after its RMARKER; the AD verifies it (its RX
//   time closes the previous round) and seals its response (it carries the interval to this
//   poll's RX time, so it cannot be sealed earlier) in the turnaround: 49 + 150 + 28 + 52 + 139 =
//   418 µs (the MD seals its poll before programming it, off the air);
// - stagger 355 µs: a sealed response (35 B) ends 65 µs after its RMARKER: 65 + 150 + 139 = 354 µs
//   (the MD re-arms its receiver first and verifies the response, ≈ 52 µs, in the gap after);
// - 355 µs from the last response to the next poll: 65 + 150 + 139 (the MD verifies the last
//   response and ranges after its window; nobody waits for it).
// A 4-AD round grows 1.71 → 1.84 ms (+7.6 %, issue 18's target ≤ 10 %): 8 MDs poll every 14.7 ms,
// 67.9 rounds and 272 ranges per second each (292 without security).
constexpr BroadcastSchedule sealed_broadcast_schedule(BroadcastSchedule s) {
  s.reply_us = s.reply_us > 420 ? s.reply_us : 420;
  s.stagger_us = s.stagger_us > 355 ? s.stagger_us : 355;
  s.after_last_us = s.after_last_us > 355 ? s.after_last_us : 355;
  return s;
}

}  // namespace landloc::swarm
