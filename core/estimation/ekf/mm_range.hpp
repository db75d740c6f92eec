// SPDX-License-Identifier: MIT
// TWR range to a point given with the measurement: h = ‖p − a‖, H = (p − a)ᵀ / ‖p − a‖ on the
// position (REFERENCE.md §4; the Crazyflie's mm_distance).
#pragma once

#include "core/estimation/ekf/ekf_state.hpp"
#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {

ScalarMeasurement range_model(const NavState& x, const RangeMeasurement& m);

}  // namespace landloc::est
