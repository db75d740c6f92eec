// SPDX-License-Identifier: MIT
// Mission-drone ranging role (paper §IV): a USL responder; every DS-TWR range an anchor-drone
// completes with it arrives with that anchor's announced position, and goes to the estimator as
// a range to a known point. Anchor positions are learned over the air, never configured; a range
// from an id that is not an anchor of this swarm is ignored.
// Versioned positions (issue 15, item 4: a survey that keeps running while the ADs serve): when an
// anchor's poll carries a changed version, the position handed to the estimator slews to the
// announced one at anchor_slew_mps (in the MD's device time between that anchor's ranges), never in one step,
// so the MD's estimate re-anchors smoothly; a poll without a version is taken as it is (the
// paper's systems: a position that never changes).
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
  // How fast a versioned anchor position may move (m/s). 2 cm/s: a survey update of a few cm
  // takes a few seconds and each 48 ms round (paper §V-C) moves the point by 1 mm, well below the
  // 2 cm step the issue allows; the estimate follows the moving anchors continuously.
  float anchor_slew_mps = 0.02f;
  // A step longer than this (e.g. an anchor heard again after a long gap) is clamped: the slew
  // is timed by ranges that arrive, not by the clock alone.
  float max_slew_interval_s = 0.2f;
};

struct MissionDroneCounters {
  uint32_t ranges = 0;            // handed to the sink
  uint32_t failed_exchanges = 0;  // the responder reported a failure
  uint32_t unknown_anchor = 0;    // a range from an id outside the swarm's anchors
  uint32_t without_position = 0;  // a poll without coordinates: no point to range to
  uint32_t implausible = 0;
  uint32_t new_versions = 0;      // an anchor's position changed version (the MD then slews to it)
};

class MissionDroneRole final : public uwb::RangingObserver {
 public:
  MissionDroneRole(const MissionDroneConfig& config, AnchorRangeSink* sink) : config_(config), sink_(sink) {}

  void on_range(const uwb::RangeResult& r) override;

  const MissionDroneCounters& counters() const { return counters_; }
  // Where anchor k said it is (valid once a range from it has arrived).
  bool anchor_position(uint8_t k, float out_m[3]) const;
  // The version of anchor k's latest announced position (false: none heard, or unversioned).
  bool anchor_version(uint8_t k, uint8_t* out) const;
  // Anchor k's latest announced position (where the handed one is slewing to).
  bool announced_position(uint8_t k, float out_m[3]) const;
  uint32_t ranges_from(uint8_t k) const { return k < kMaxAnchors ? per_anchor_[k] : 0; }

 private:
  static constexpr uint8_t kMaxAnchors = 16;
  MissionDroneConfig config_;
  AnchorRangeSink* sink_;
  MissionDroneCounters counters_{};
  void take_position(int k, const uwb::RangeResult& r);
  float positions_[kMaxAnchors][3] = {};  // handed to the estimator
  float announced_[kMaxAnchors][3] = {};  // the latest the anchor announced
  bool known_[kMaxAnchors] = {};
  bool versioned_[kMaxAnchors] = {};
  uint8_t version_[kMaxAnchors] = {};
  uint64_t last_rx_ticks_[kMaxAnchors] = {};
  uint32_t per_anchor_[kMaxAnchors] = {};
};

}  // namespace landloc::swarm
