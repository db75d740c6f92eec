// SPDX-License-Identifier: MIT
// A 9-state model's measurement extended over the augmented state (ekf_core.hpp): the range-bias
// states enter additively, h_aug(x, b) = h(x) + b_plus − b_minus (TWR: + b_anchor; TDoA
// ‖p − a1‖ − ‖p − a0‖: + b_id1 − b_id0), so ∂h/∂b is ±1 and the nine nav entries are unchanged.
#pragma once

#include "core/estimation/ekf/ekf_core.hpp"

namespace landloc::est {

struct AugmentedMeasurement {
  ScalarMeasurement m;  // observation, variance, validity; predicted includes the bias terms
  AugmentedEkf::Row H = AugmentedEkf::Row::Zero();
};

// `filter` gives the current bias values; an id outside 0…kMaxBiasAnchors−1 (e.g. −1) adds no
// term, and neither does a bias state that is switched off.
AugmentedMeasurement with_range_bias(const ScalarMeasurement& m, const AugmentedEkf& filter, int id_plus, int id_minus);

}  // namespace landloc::est
