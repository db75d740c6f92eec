// SPDX-License-Identifier: MIT
// Downward ToF (VL53L1x) over a flat floor at z = 0: h = p_z / cos(max(0, θ − θ_cone)), θ the
// tilt (cos θ = R22), θ_cone = 7.5° half the sensor's field of view; applied while R22 > 0.1 and
// for readings under 5 m (REFERENCE.md §4; the Crazyflie's mm_tof). Unlike the Crazyflie's model,
// H also carries the tilt dependence (∂R22/∂δ), so its Jacobian is the true derivative.
#pragma once

#include "core/estimation/ekf/ekf_state.hpp"
#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {

inline constexpr float kTofConeHalfAngleRad = 7.5f * 3.14159265f / 180.0f;
inline constexpr float kTofMaxRangeM = 5.0f;

ScalarMeasurement tof_model(const NavState& x, const TofMeasurement& m);

}  // namespace landloc::est
