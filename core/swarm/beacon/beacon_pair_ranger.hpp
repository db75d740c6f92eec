// SPDX-License-Identifier: MIT
// Every pair's range from overheard beacons (issue 15, items 1 and 5). A beacon carries its own
// TX time and the RX time of the latest beacon its sender heard from every other AD
// (beacon_frame.hpp), so a third AD that hears A's beacons a1, a2 and B's beacons b1, b2 holds
// all four intervals of the DS-TWR between A and B (REFERENCE.md §2), with A as initiator:
//   Ra = Rx_A(b1) − Tx_A(a1)   (Rx_A(b1) in a2)      Da = Tx_A(a2) − Rx_A(b1)
//   Db = Tx_B(b1) − Rx_B(a1)   (Rx_B(a1) in b1)      Rb = Rx_B(a2) − Tx_B(b1)   (Rx_B(a2) in b2)
// Each of A's and B's intervals is on its own clock: the same formula as BeaconRanger, taken by
// a listener. So every AD (or any listener) gets every pair's range once per cycle and
// direction from the beacons alone: all pairs in one round, the RX-time "reports" piggybacked on
// the beacons themselves (the fast ASL and the landed survey need no report messages).
// The chain is closed only through sequence numbers each beacon names: a lost beacon loses that
// exchange, never makes a wrong one. Fixed storage (the last kKept beacons per AD), no heap.
#pragma once

#include <cstdint>

#include "core/swarm/beacon/beacon_frame.hpp"

namespace landloc::swarm {

struct PairRange {
  uint8_t initiator_index = 0;  // A: AD index (id − first_ad_id)
  uint8_t responder_index = 0;  // B
  float distance_m = 0.0f;
};

struct BeaconPairRangerConfig {
  uint8_t first_ad_id = 0;
  uint8_t anchors = 4;
  uint32_t max_interval_ticks = 0xFFFFFFFFu;  // as BeaconRangerConfig: < 2^32 for the 32-bit DS-TWR
  float max_range_m = 100.0f;
};

struct BeaconPairRangerCounters {
  uint32_t beacons = 0;
  uint32_t ranges = 0;
  uint32_t open = 0;      // an entry whose chain (a2, b1, a1) is not held: a lost or old beacon
  uint32_t rejected = 0;  // intervals or ToF out of bounds
  uint32_t ignored = 0;   // not from an AD of this schedule
};

class BeaconPairRanger {
 public:
  explicit BeaconPairRanger(const BeaconPairRangerConfig& config) : config_(config) {}
  // A beacon from `src_id` (heard by this listener: its RX time is not needed). Writes the ranges
  // it closes (at most one per other AD it names) into `out` (capacity kMaxBeaconAnchors) and
  // returns how many.
  int on_beacon(uint8_t src_id, const Beacon& beacon, PairRange* out);
  const BeaconPairRangerCounters& counters() const { return counters_; }

 private:
  // One kept beacon: its TX time and what it names, packed (a 40-bit time as low 32 + high 8
  // bits, no padding per entry): 112 B, 5.4 kB for 16 ADs × kKept (was 13 kB with a padded
  // {valid, seq, uint64} per entry).
  struct Kept {
    bool valid = false;
    uint8_t seq = 0;
    uint16_t named_mask = 0;  // bit a: names AD a
    uint8_t named_seq[kMaxBeaconAnchors] = {};
    uint8_t named_rx_high[kMaxBeaconAnchors] = {};
    uint32_t named_rx_low[kMaxBeaconAnchors] = {};  // sender's clock
    uint64_t tx = 0;
    bool names(int a) const { return (named_mask >> a) & 1u; }
    uint64_t rx(int a) const { return (static_cast<uint64_t>(named_rx_high[a]) << 32) | named_rx_low[a]; }
  };
  static_assert(kMaxBeaconAnchors <= 16, "named_mask holds 16 ADs");
  static constexpr int kKept = 3;  // the last beacons per AD: a lost one in between still closes
  const Kept* kept(int ad, uint8_t seq) const;
  bool interval(uint64_t later, uint64_t earlier, uint32_t* out) const;
  BeaconPairRangerConfig config_;
  Kept kept_[kMaxBeaconAnchors][kKept] = {};
  uint8_t next_[kMaxBeaconAnchors] = {};
  BeaconPairRangerCounters counters_{};
};

}  // namespace landloc::swarm
