// SPDX-License-Identifier: MIT
// TDoA for mission-drones that only listen (issue 14, item 2), formed as LPS TDoA3 forms it.
// AD_B's beacon carries the RX time (B's clock) of AD_A's beacon a; the MD heard both. Then
//   Rx_M(b) − Rx_M(a) = ToF_AB + Δ_B + (‖p − B‖ − ‖p − A‖)/c,   Δ_B = Tx_B(b) − Rx_B(a),
// all in true time. The MD measures the left side in its own ticks, converts Δ_B from B's ticks
// to its own with B's clock ratio (tracked from B's successive beacons: ΔRx_M / ΔTx_B), and takes
// ToF_AB from the positions both ADs announce. The MD's own crystal error then scales only
// ToF_AB + the distance difference (20 ppm of 10 m: 0.2 mm). One TDoA per beacon: B's reference A
// rotates over the ADs B named whose same beacon the MD also heard, so every pair is used.
// Nothing here transmits: any number of MDs listen without touching the anchors' schedule.
#pragma once

#include <cstdint>

#include "core/estimation/ekf/measurements.hpp"
#include "core/swarm/beacon/beacon_frame.hpp"

namespace landloc::swarm {

struct BeaconTdoaConfig {
  uint8_t first_ad_id = 0;
  uint8_t anchors = 4;  // AD ids first_ad_id .. first_ad_id + anchors − 1
  // Oldest reference beacon, and longest gap between two beacons of one AD for its clock ratio.
  uint32_t max_age_ticks = 0xFFFFFFFFu;  // 67 ms
  float ratio_smoothing = 0.1f;          // first-order filter gain on each AD's clock ratio
  float max_ratio_ppm = 100.0f;          // a ratio beyond this (two ±40 ppm crystals: 80) is a bad sample
  float std_m = 0.15f;                   // TDoA σ given to the EKF (REFERENCE.md §4)
};

struct BeaconTdoaCounters {
  uint32_t beacons = 0;
  uint32_t tdoas = 0;
  uint32_t no_reference = 0;  // B named no AD whose same beacon we heard (or its ratio is unknown)
  uint32_t rejected = 0;      // |distance difference| beyond the baseline: inconsistent timestamps
  uint32_t ratio_outliers = 0;
};

class BeaconTdoa {
 public:
  explicit BeaconTdoa(const BeaconTdoaConfig& config) : config_(config) {}

  // A beacon from `src_id` heard at `rx_timestamp` (own clock). True when it gave a TDoA.
  bool on_beacon(uint8_t src_id, const Beacon& beacon, uint64_t rx_timestamp, est::TdoaMeasurement* out);

  // B's clock ratio − 1 as tracked (f_own / f_B − 1), in ppm; false if not known yet.
  bool clock_ratio_ppm(uint8_t src_id, float* ppm) const;
  const BeaconTdoaCounters& counters() const { return counters_; }

 private:
  struct AnchorState {
    bool valid = false;
    uint8_t seq = 0;
    uint64_t tx = 0;  // its clock
    uint64_t rx = 0;  // ours
    float position_m[3] = {0, 0, 0};
    bool ratio_valid = false;
    float ratio_minus_one = 0.0f;
  };
  int index_of(uint8_t id) const;
  void track_ratio(AnchorState& s, const Beacon& beacon, uint64_t rx_timestamp);

  BeaconTdoaConfig config_;
  AnchorState anchors_[kMaxBeaconAnchors] = {};
  BeaconTdoaCounters counters_{};
};

}  // namespace landloc::swarm
