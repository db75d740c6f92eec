// SPDX-License-Identifier: MIT
// Mission-drone ranging role (paper §IV): a USL responder; every DS-TWR range an anchor-drone
// completes with it arrives with that anchor's announced position, and goes to the estimator as
// a range to a known point. Anchor positions are learned over the air, never configured; a range
// from an id that is not an anchor of this swarm is ignored.
#pragma once

#include <cstdint>

#include "core/estimation/ekf/measurements.hpp"
#include "core/uwb/ranging/twr_types.hpp"

namespace landloc::swarm {

class AnchorRangeSink {
 public:
  virtual void on_anchor_range(const est::RangeMeasurement& m) = 0;

 protected:
  ~AnchorRangeSink() = default;
};

struct MissionDroneConfig {
  uint8_t first_ad_id = 0;  // anchors of this swarm: ids first_ad_id … first_ad_id + anchors − 1
  uint8_t anchors = 4;
  float range_std_m = 0.10f;  // σ handed to the estimator with each range
  float max_range_m = 50.0f;  // beyond (or negative): a corrupted exchange, not a measurement
};

struct MissionDroneCounters {
  uint32_t ranges = 0;            // handed to the sink
  uint32_t failed_exchanges = 0;  // the responder reported a failure
  uint32_t unknown_anchor = 0;    // a range from an id outside the swarm's anchors
  uint32_t without_position = 0;  // a poll without coordinates: no point to range to
  uint32_t implausible = 0;
};

class MissionDroneRole final : public uwb::RangingObserver {
 public:
  MissionDroneRole(const MissionDroneConfig& config, AnchorRangeSink* sink) : config_(config), sink_(sink) {}

  void on_range(const uwb::RangeResult& r) override;

  const MissionDroneCounters& counters() const { return counters_; }
  // Where anchor k said it is (valid once a range from it has arrived).
  bool anchor_position(uint8_t k, float out_m[3]) const;
  uint32_t ranges_from(uint8_t k) const { return k < kMaxAnchors ? per_anchor_[k] : 0; }

 private:
  static constexpr uint8_t kMaxAnchors = 16;
  MissionDroneConfig config_;
  AnchorRangeSink* sink_;
  MissionDroneCounters counters_{};
  float positions_[kMaxAnchors][3] = {};
  bool known_[kMaxAnchors] = {};
  uint32_t per_anchor_[kMaxAnchors] = {};
};

}  // namespace landloc::swarm
