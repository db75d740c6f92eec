// SPDX-License-Identifier: MIT
// The error state of the EKF (Mueller et al. 2015/2016, the Crazyflie's kalman_core family):
// position (world, m), velocity (body, m/s), attitude error (body, rad) around a reference
// quaternion. What a measurement model hands to the filter: one scalar row.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace landloc::est {

inline constexpr int kStateDim = 9;
enum StateIndex : int { kPx = 0, kPy, kPz, kVx, kVy, kVz, kDx, kDy, kDz };

using StateVector = Eigen::Matrix<float, kStateDim, 1>;
using StateMatrix = Eigen::Matrix<float, kStateDim, kStateDim>;
using MeasurementRow = Eigen::Matrix<float, 1, kStateDim>;

struct NavState {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // world
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();  // body
  Eigen::Quaternionf attitude = Eigen::Quaternionf::Identity();  // body → world
  Eigen::Vector3f attitude_error = Eigen::Vector3f::Zero();      // zero outside an update cycle
};

// A measurement's dependence on an optional (bias) state: ∂h/∂x_index = h (ekf_core.hpp).
struct ExtraTerm {
  int8_t index = -1;  // ExtraStateIndex; −1: none
  float h = 0.0f;
};

// One scalar measurement, linearised: z ≈ h(x) + H·δx (+ the extra terms). Models fill it; the
// filter fuses it.
struct ScalarMeasurement {
  MeasurementRow H = MeasurementRow::Zero();
  ExtraTerm extra[2] = {};  // e.g. a TDoA's two range biases (mm_bias)
  float observation = 0.0f;  // z
  float predicted = 0.0f;    // h(x)
  float variance = 0.0f;     // R
  bool valid = false;        // false: the model cannot be applied now (e.g. too close, tilted)
};

// Per-source fusion record (the PX4 ekf2 habit): why a measurement was or was not fused.
struct SourceStatus {
  float observation = 0.0f;
  float innovation = 0.0f;           // z − h(x)
  float innovation_variance = 0.0f;  // H P Hᵀ + R
  float test_ratio = 0.0f;           // innovation² / (variance · gate); > 1 means rejected
  bool fused = false;                // the last one
  uint32_t fused_count = 0;
  uint32_t rejected_count = 0;  // failed the innovation gate
  uint32_t invalid_count = 0;   // model not applicable
  uint32_t last_fused_us = 0;
};

}  // namespace landloc::est
