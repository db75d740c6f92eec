// SPDX-License-Identifier: MIT
// Optical flow (PMW3901) over a flat floor, one scalar per axis (REFERENCE.md §4; the Crazyflie's
// mm_flow): with k = dt·Npix/θpix and z floored at 0.1 m,
//   n_x = k·(v_x·R22/z − ω_y),   n_y = k·(v_y·R22/z + ω_x)
// v is the body velocity (state), ω the latest gyro reading (not a state). H also carries the
// dependence on R22 through the attitude error.
#pragma once

#include "core/estimation/ekf/ekf_state.hpp"
#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {

inline constexpr float kFlowNpix = 35.0f;
inline constexpr float kFlowThetaPixRad = 0.71674f;
inline constexpr float kFlowMinHeightM = 0.1f;

// axis 0: x count, axis 1: y count.
ScalarMeasurement flow_model(const NavState& x, const FlowMeasurement& m, const Eigen::Vector3f& gyro_rad_s, int axis);

}  // namespace landloc::est
