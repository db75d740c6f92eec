// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/twr_outlier_filter.hpp"

#include <cmath>

namespace landloc::est {

bool TwrOutlierFilter::accept(uint8_t anchor_id, float distance_m) {
  if (anchor_id >= kAnchors) return true;
  float* h = history_[anchor_id];
  float mean = 0.0f;
  for (int i = 0; i < kHistory; ++i) mean += h[i];
  mean /= static_cast<float>(kHistory);
  float ss = 0.0f;
  for (int i = 0; i < kHistory; ++i) ss += (h[i] - mean) * (h[i] - mean);
  const float std = std::sqrt(ss / static_cast<float>(kHistory - 1));  // sample σ, as CMSIS arm_std_f32
  const uint8_t slot = next_[anchor_id];
  h[slot] = distance_m;
  next_[anchor_id] = static_cast<uint8_t>((slot + 1) % kHistory);
  return std::fabs(mean - distance_m) < kThresholdStd * std;
}

void TwrOutlierFilter::reset() { *this = TwrOutlierFilter{}; }

}  // namespace landloc::est
