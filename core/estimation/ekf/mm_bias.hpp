// SPDX-License-Identifier: MIT
// A nav-state model's measurement extended over the range-bias states (ekf_core.hpp): they enter
// additively, h_aug(x, b) = h(x) + b_plus − b_minus (TWR: + b_anchor; TDoA ‖p − a1‖ − ‖p − a0‖:
// + b_id1 − b_id0), so ∂h/∂b is ±1 (ScalarMeasurement::extra) and the nine nav entries are unchanged.
#pragma once

#include "core/estimation/ekf/ekf_core.hpp"

namespace landloc::est {

// `filter` gives the current bias values; an id outside 0…kMaxBiasAnchors−1 (e.g. −1) adds no
// term, and neither does a bias state that is switched off (then `m` comes back as it was).
ScalarMeasurement with_range_bias(const ScalarMeasurement& m, const Ekf& filter, int id_plus, int id_minus);

}  // namespace landloc::est
