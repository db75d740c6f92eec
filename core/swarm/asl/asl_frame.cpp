// SPDX-License-Identifier: MIT
#include "core/swarm/asl/asl_frame.hpp"

#include <cmath>

namespace landloc::swarm {

uint8_t asl_expected_leader(const bool* alive, uint8_t anchors) {
  for (uint8_t i = 0; i < anchors; ++i) {
    if (alive[i]) return i;
  }
  return anchors;
}

AslServingSlot asl_serving_slot(uint8_t index, uint8_t leader, uint8_t anchors, uint8_t first_ad_id) {
  AslServingSlot s;
  s.index = static_cast<uint8_t>(index - leader);
  s.anchors = static_cast<uint8_t>(anchors - leader);
  s.first_ad_id = static_cast<uint8_t>(first_ad_id + leader);
  return s;
}

bool AslFrame::set(const AslTakeoffLayout& layout, uint8_t leader) {
  valid_ = false;
  if (layout.anchors > kMaxAnchors || leader + 1 >= layout.anchors) return false;
  const float dx = layout.xy_m[leader + 1][0] - layout.xy_m[leader][0];
  const float dy = layout.xy_m[leader + 1][1] - layout.xy_m[leader][1];
  const float n = std::sqrt(dx * dx + dy * dy);
  if (!(n > 1e-3f)) return false;  // coincident (or non-finite) take-off points fix no direction
  cos_ = dx / n;
  sin_ = dy / n;
  origin_m_[0] = layout.xy_m[leader][0];
  origin_m_[1] = layout.xy_m[leader][1];
  valid_ = true;
  return true;
}

void AslFrame::to_flying(const float asl_m[2], float out_m[2]) const {
  out_m[0] = cos_ * asl_m[0] - sin_ * asl_m[1] + origin_m_[0];
  out_m[1] = sin_ * asl_m[0] + cos_ * asl_m[1] + origin_m_[1];
}

AslEkfReset AslFrame::ekf_reset(const float asl_m[2], float ekf_z_m, float ekf_yaw_rad) const {
  AslEkfReset r;
  to_flying(asl_m, r.position_m);
  r.position_m[2] = ekf_z_m;
  r.yaw_rad = ekf_yaw_rad;
  r.position_std_m = kAslResetStdM;
  return r;
}

}  // namespace landloc::swarm
