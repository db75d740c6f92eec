// SPDX-License-Identifier: MIT
// TDoA: the difference of the distances to two anchors, h = ‖p − a1‖ − ‖p − a0‖,
// H = (p − a1)ᵀ/‖p − a1‖ − (p − a0)ᵀ/‖p − a0‖ (REFERENCE.md §4; the Crazyflie's mm_tdoa).
// With the LPS logs' estTDOA(idA, idB, distanceDiff): a0 = anchor idA, a1 = anchor idB — the sign
// measured in shared/data/README §2 (distanceDiff ≈ ‖p − a_idB‖ − ‖p − a_idA‖).
#pragma once

#include "core/estimation/ekf/ekf_state.hpp"
#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {

ScalarMeasurement tdoa_model(const NavState& x, const TdoaMeasurement& m);

}  // namespace landloc::est
