// SPDX-License-Identifier: MIT
// The hand-over from the anchor self-localization (paper §IV-C) to the frame the swarm flies in.
//
// The ASL's MDS gauge (AslRole) puts the leader AD_L at the origin, AD_{L+1} on +x and AD_{L+2}
// at y > 0. The swarm flies in the frame of its take-off layout (the nominal take-off points
// where the ADs are put down by hand, in which the targets are given): the ASL frame is turned
// so that +x runs from AD_L's nominal take-off point towards AD_{L+1}'s, and moved onto AD_L's
// point. The paper's layout puts AD1 on +x of AD0, so with AD0 leading the turn is the identity.
//
// The EKF hand-over keeps the EKF's own height and heading (the ASL measures neither) and gives
// the xy position a σ of a few cm (the MDS's residual at 100 samples per pair, REFERENCE.md §6).
//
// Leader succession has one rule, AslRole's: the lowest live AD leads (AD_i takes over after
// i · leader_timeout_us of silence); after it, AD_L … AD_{M−1} serve as AD0 … AD_{M−1−L}.
#pragma once

#include <cstdint>

#include "core/swarm/swarm_messages.hpp"

namespace landloc::swarm {

// The nominal take-off points (x, y) of AD0 … AD_{anchors−1} in the flying frame, m.
struct AslTakeoffLayout {
  uint8_t anchors = 0;
  float xy_m[kMaxAnchors][2] = {};
};

// What the EKF is reset to at the hand-over (Estimator::reset_known).
struct AslEkfReset {
  float position_m[3] = {0.0f, 0.0f, 0.0f};
  float yaw_rad = 0.0f;
  float position_std_m = 0.05f;
};
inline constexpr float kAslResetStdM = 0.05f;

// After a succession, the serving swarm: AD_L … AD_{M−1} as AD0 … AD_{M−1−L}.
struct AslServingSlot {
  uint8_t index = 0;        // AnchorDroneConfig::index
  uint8_t anchors = 0;      // AnchorDroneConfig::anchors
  uint8_t first_ad_id = 0;  // AnchorDroneConfig::first_ad_id
};

// The succession rule: the lowest-index live AD leads (alive[i] for AD_i). Returns `anchors`
// when none is alive.
uint8_t asl_expected_leader(const bool* alive, uint8_t anchors);
// AD `index` (≥ leader) in the swarm that serves after `leader` led the ASL.
AslServingSlot asl_serving_slot(uint8_t index, uint8_t leader, uint8_t anchors, uint8_t first_ad_id);

class AslFrame {
 public:
  // The frame for leader `leader` of `layout`. False (and unusable) when AD_{leader+1} is not in
  // the layout or its take-off point coincides with the leader's.
  bool set(const AslTakeoffLayout& layout, uint8_t leader);
  bool valid() const { return valid_; }

  // An ASL position (x, y) in the flying frame.
  void to_flying(const float asl_m[2], float out_m[2]) const;
  // The EKF reset of an AD whose ASL position is `asl_m`, keeping the EKF's height and yaw.
  AslEkfReset ekf_reset(const float asl_m[2], float ekf_z_m, float ekf_yaw_rad) const;

 private:
  float cos_ = 1.0f, sin_ = 0.0f;
  float origin_m_[2] = {0.0f, 0.0f};
  bool valid_ = false;
};

}  // namespace landloc::swarm
