// SPDX-License-Identifier: MIT
// All-pairs ranging from beacons (issue 14, item 1). Each landed AD broadcasts a beacon per cycle
// carrying its TX time and the RX time of the latest beacon it heard from every other AD. Seen
// from AD B, three consecutive beacons of the pair — A's beacon a1, B's own b1 (which carries
// B's RX time of a1), A's next beacon a2 (which carries A's RX time of b1) — are the poll,
// response and final of an asymmetric DS-TWR with A as initiator (REFERENCE.md §2):
//   Ra = Rx_A(b1) − Tx_A(a1),  Da = Tx_A(a2) − Rx_A(b1)    (A's clock, both from a2 and a1)
//   Db = Tx_B(b1) − Rx_B(a1),  Rb = Rx_B(a2) − Tx_B(b1)    (B's own clock)
//   ToF = (Ra·Rb − Da·Db) / (Ra + Rb + Da + Db)
// The clock ratio is taken from the exchange itself: the formula cancels it to first order, so
// ±20 ppm crystals cost < 1 mm (REFERENCE.md §3). A does the same with B as initiator, so both
// ADs of a pair get a range every cycle. Intervals are taken on the 40-bit circle (diff40).
//
// A lost beacon never closes a wrong triple: B closes (a1, b1, a2) only if a2 names b1 by its
// sequence number and B still holds b1 and the a1 that b1 named. If a2 is lost, a3 names b2 and
// closes (a2', b2, a3) with whatever A beacon b2 named — a longer exchange, still a true one.
// Every interval must be positive and shorter than `max_interval_ticks`, and the ToF must lie in
// [−1 m, max range]: a stale entry or a sequence-number wrap gives no range, never a wrong one.
#pragma once

#include <cstdint>

#include "core/swarm/beacon/beacon_frame.hpp"

namespace landloc::swarm {

struct BeaconRange {
  uint8_t peer_id = 0;
  float distance_m = 0.0f;
  float peer_position_m[3] = {0, 0, 0};  // as the peer announced it
  uint64_t rx_timestamp = 0;             // of the final beacon, own device time
  uint32_t exchange_ticks = 0;           // Ra + Db + Rb + Da: how long the exchange took (own ≈ peer ticks)
};

struct BeaconRangerCounters {
  uint32_t beacons_heard = 0;
  uint32_t ranges = 0;
  uint32_t no_triple = 0;     // the final named a beacon of ours we no longer (or never) hold
  uint32_t rejected = 0;      // intervals or ToF out of bounds: stale or inconsistent
  uint32_t peers_full = 0;    // a beacon from a peer beyond the table's capacity
};

struct BeaconRangerConfig {
  uint8_t own_id = 0;
  // Longest interval of an exchange: the 32-bit form of DS-TWR needs < 2^32 ticks (67 ms); a
  // cycle of 10 ms with up to three lost beacons stays well below.
  uint32_t max_interval_ticks = 0xFFFFFFFFu;
  float max_range_m = 100.0f;
};

class BeaconRanger {
 public:
  explicit BeaconRanger(const BeaconRangerConfig& config) : config_(config) {}

  // Fill the entries of our next beacon `seq` (the latest beacon heard from each peer, if heard
  // less than max_interval_ticks before `tx_timestamp`), then remember it as sent. Call only
  // for a beacon the radio accepted.
  void prepare(uint8_t seq, uint64_t tx_timestamp, Beacon* beacon);
  // A peer's beacon heard at `rx_timestamp` (own clock). True when it closed a triple; `out` then
  // holds the range.
  bool on_beacon(uint8_t peer_id, const Beacon& beacon, uint64_t rx_timestamp, BeaconRange* out);
  // Forget a beacon that was prepared but never left (the radio refused it after prepare()).
  void forget_sent(uint8_t seq);

  const BeaconRangerCounters& counters() const { return counters_; }

 private:
  struct Heard {
    bool valid = false;
    uint8_t id = 0;
    uint8_t seq = 0;
    uint64_t tx = 0;  // peer clock
    uint64_t rx = 0;  // own clock
  };
  struct Sent {
    bool valid = false;
    uint8_t seq = 0;
    uint64_t tx = 0;
    uint8_t count = 0;
    Heard named[kMaxBeaconPeers];  // the peer beacons this beacon named
  };
  static constexpr int kSentKept = 4;  // our last beacons: up to 3 lost in a row still close

  Heard* heard_slot(uint8_t peer_id);
  const Sent* sent(uint8_t seq) const;
  bool interval(uint64_t later, uint64_t earlier, uint32_t* out) const;

  BeaconRangerConfig config_;
  Heard heard_[kMaxBeaconPeers] = {};
  Sent sent_[kSentKept] = {};
  int next_sent_ = 0;
  BeaconRangerCounters counters_{};
};

}  // namespace landloc::swarm
