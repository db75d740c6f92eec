// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/estimator_profile.hpp"

#include <cmath>

namespace landloc::est {
namespace {

const char* const kNames[kEstimatorProfileCount] = {"landloc", "crazyflie-stock", "crazyflie-general-purpose"};

bool same_name(const char* a, const char* b) {  // strcmp, which the Crazyflie port does not link
  for (; *a != '\0' && *a == *b; ++a, ++b) {
  }
  return *a == *b;
}

EstimatorConfig stock_config(bool general_purpose) {
  EstimatorConfig c;
  c.noise.accel_xy_mps2 = 0.5f;  // kalman_core_params_defaults.h procNoiseAcc_xy
  c.noise.accel_z_mps2 = general_purpose ? 0.5f : 1.0f;  // procNoiseAcc_z (GENERAL_PURPOSE: 0.5)
  c.noise.gyro_rad_s = 0.1f;  // measNoiseGyro_rollpitch / _yaw
  // estimator_kalman.c adds the process noise at every pass of its task (1 kHz, woken by the
  // stabilizer loop), as (σ·dt)² with dt = 1 ms: a loop-rate-dependent amount, reproduced as is.
  c.noise.process_noise_step_s = 0.001f;
  c.motion = MotionModel{};  // no drag on the Crazyflie 2.x, attitude reversion 0.001
  c.use_flying_model = !general_purpose;
  c.predict_before_update = false;
  c.range_gate = 0.0f;  // kalman_core gates nothing; the deck drivers filter
  c.flow_gate = 0.0f;
  c.tof_gate = 0.0f;
  c.tdoa_gate = 0.0f;
  c.tdoa_huber_k = 0.0f;
  c.range_curvature_noise = false;
  c.range_huber_k = 0.0f;
  c.range_reset_window = 0;
  c.twr_outlier_history = true;
  c.tdoa_outlier_integrator = true;
  return c;
}

}  // namespace

const char* to_string(EstimatorProfile p) {
  const int i = static_cast<int>(p);
  return i >= 0 && i < kEstimatorProfileCount ? kNames[i] : "unknown";
}

bool parse_estimator_profile(const char* name, EstimatorProfile* out) {
  if (name == nullptr) return false;
  for (int i = 0; i < kEstimatorProfileCount; ++i) {
    if (same_name(name, kNames[i])) {
      *out = static_cast<EstimatorProfile>(i);
      return true;
    }
  }
  return false;
}

EstimatorSettings make_estimator_settings(EstimatorProfile p) {
  EstimatorSettings s;
  s.profile = p;
  if (p == EstimatorProfile::Landloc) return s;
  s.estimator = stock_config(p == EstimatorProfile::CrazyflieGeneralPurpose);
  s.measurements.range_std_m = 0.25f;  // lpsTwrTag.c dist.stdDev
  s.measurements.tdoa_std_m = 0.15f;   // TDOA_ENGINE_MEASUREMENT_NOISE_STD
  s.measurements.flow_std_px = 0.2f;   // FLOW_STD_FIXED 2 counts × FLOW_RESOLUTION 0.1
  s.measurements.stock_tof_std = true;
  s.measurements.tdoa_min_tof_height_m = 0.0f;
  return s;
}

float stock_tof_std_m(float distance_m) { return 0.0025f * (1.0f + std::exp(2.92f * (distance_m - 2.5f))); }

}  // namespace landloc::est
