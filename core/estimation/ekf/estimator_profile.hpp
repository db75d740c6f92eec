// SPDX-License-Identifier: MIT
// Named estimator configurations: landloc's own, and the two builds of the stock Crazyflie
// Kalman estimator (crazyflie-firmware kalman_core; REFERENCE.md §4), so that a replay, a
// simulated drone or a comparison can run "the paper's firmware" with one switch.
//   landloc                    EstimatorConfig{} and the caller's own measurement σ's.
//   crazyflie-stock            the default build: thrust-axis model while flying (the supervisor's
//                              flag, Estimator::set_flying), full accelerometer on the ground;
//                              process noise acc xy 0.5, z 1.0 m/s², gyro 0.1 rad/s, added as the
//                              firmware adds it (every 1 ms task loop); no predict-before-update;
//                              no innovation gates; TWR σ 0.25 m behind the Loco deck's 32-sample
//                              4σ rule; TDoA σ 0.15 m behind the integrator outlier filter; flow
//                              σ 2 raw counts (0.2); ToF σ 0.0025·(1 + e^{2.92(d − 2.5)}) m.
//   crazyflie-general-purpose  CONFIG_ESTIMATOR_KALMAN_GENERAL_PURPOSE: the same, but never the
//                              flying model (quadIsFlying = false: a tag, not a drone) and
//                              process noise acc z 0.5 m/s².
#pragma once

#include <cstdint>

#include "core/estimation/ekf/estimator.hpp"

namespace landloc::est {

enum class EstimatorProfile : uint8_t { Landloc = 0, CrazyflieStock, CrazyflieGeneralPurpose };
inline constexpr int kEstimatorProfileCount = 3;

// "landloc", "crazyflie-stock", "crazyflie-general-purpose".
const char* to_string(EstimatorProfile p);
// False (and *out untouched) for an unknown name.
bool parse_estimator_profile(const char* name, EstimatorProfile* out);

// What the measurement sources hand the estimator under a profile: their σ's (0: the caller's
// own default, e.g. replay's measured TDoA σ or the simulator's range σ), and the ToF height below
// which TDoA is not fused (negative: the caller's own; the stock estimator has no such rule).
struct ProfileMeasurementNoise {
  float range_std_m = 0.0f;
  float tdoa_std_m = 0.0f;
  float flow_std_px = 0.0f;  // scaled units (measurements.hpp FlowMeasurement)
  bool stock_tof_std = false;  // the ToF σ law of REFERENCE.md §4 (landloc uses it too)
  float tdoa_min_tof_height_m = -1.0f;
};

struct EstimatorSettings {
  EstimatorProfile profile = EstimatorProfile::Landloc;
  EstimatorConfig estimator{};
  ProfileMeasurementNoise measurements{};
};

EstimatorSettings make_estimator_settings(EstimatorProfile p);

// The stock ToF σ (zranger2 deck driver): 0.0025·(1 + exp(2.92·(d − 2.5))) m.
float stock_tof_std_m(float distance_m);

}  // namespace landloc::est
