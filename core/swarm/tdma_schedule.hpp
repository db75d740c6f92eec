// SPDX-License-Identifier: MIT
// The mission-drone ranging schedule of the paper (§IV): AD0 starts DS-TWR with MD_j; AD_i ranges
// with the same MD i·slot later; then MD_{j+1}. One round visits every (AD, MD) pair once:
// period = M · N · slot (4 ADs, 3 ms slots: 48 ms with 4 MDs, 96 ms with 8 — REFERENCE.md §1).
#pragma once

#include <cstdint>

namespace landloc::swarm {

// Largest swarm of mission-drones: MD_j has UWB id first_md_id + j (10 by default), which must stay
// below the broadcast id 0xFF; 128 keeps ids well clear of it. With 4 ADs and 3 ms slots a round
// then lasts 1.5 s, so the limit is the schedule's usefulness, not the id space.
inline constexpr uint8_t kMaxMissionDrones = 128;

struct TdmaSchedule {
  uint8_t anchors = 4;         // M
  uint8_t mission_drones = 4;  // N, changeable at run time by a broadcast
  uint32_t slot_us = 3000;     // one DS-TWR exchange (paper §V-C: ≈ 3 ms)

  constexpr uint32_t round_period_us() const { return uint32_t{anchors} * mission_drones * slot_us; }
  // Offset within a round at which AD `anchor` polls MD `md`.
  constexpr uint32_t slot_offset_us(uint8_t anchor, uint8_t md) const {
    return (uint32_t{md} * anchors + anchor) * slot_us;
  }
  // Offset from the instant AD0 polled `md` at which AD `anchor` polls it (i · slot).
  constexpr uint32_t follow_delay_us(uint8_t anchor) const { return uint32_t{anchor} * slot_us; }
  constexpr bool valid() const {
    return anchors > 0 && mission_drones > 0 && mission_drones <= kMaxMissionDrones && slot_us > 0;
  }
};

// Anchor self-localization acquisition (paper §IV-C): AD_i ranges with every AD_j, j > i, n_meas
// times each, Δt per measurement; AD_i starts after i·(2M − i − 1)/2 · Δt · n_meas.
struct AslSchedule {
  uint8_t anchors = 4;
  uint16_t measurements_per_pair = 100;  // n_meas
  uint32_t measurement_period_us = 4000; // Δt = 4 ms

  // Number of ADs that AD_i ranges with: M − 1 − i.
  constexpr uint32_t peers_of(uint8_t i) const { return i + 1u < anchors ? anchors - 1u - i : 0u; }
  // The paper's start offset of AD_i. Equal to the total acquisition time of AD_0 … AD_{i−1}
  // (Σ_{k<i} (M − 1 − k) = i·(2M − i − 1)/2 pairs), so the acquisitions never overlap.
  constexpr uint32_t start_offset_us(uint8_t i) const {
    return uint32_t{i} * (2u * anchors - i - 1u) / 2u * measurement_period_us * measurements_per_pair;
  }
  constexpr uint32_t duration_us(uint8_t i) const { return peers_of(i) * measurement_period_us * measurements_per_pair; }
  constexpr uint32_t total_ranging_us() const { return start_offset_us(anchors); }
};

}  // namespace landloc::swarm
