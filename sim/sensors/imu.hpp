// SPDX-License-Identifier: MIT
// The Crazyflie 2.1's BMI088 IMU at 1 kHz from the truth: white noise, a bias that starts at a
// random offset and random-walks, 16-bit quantisation and range clipping. Output in the units
// and axes of est::ImuSample (body rates in rad/s, specific force in m/s², +g on z at rest).
//
// Values from the Bosch BMI088 data sheet (BST-BMI088-DS001, typical figures): gyro noise
// density 0.014 °/s/√Hz, accelerometer noise density 175 µg/√Hz, gyro zero-rate offset ±1 °/s,
// accelerometer zero-g offset ±20 mg, widest ranges ±2000 °/s and ±24 g, 16-bit outputs.
// Per-sample σ = density·√(noise bandwidth); the bandwidths (116 Hz gyro, 230 Hz accelerometer
// at the Crazyflie's output rates) and the bias walks are assumptions, stated below. Frame
// vibration of a flying drone, which dominates real in-flight IMU noise, is not modelled.
#pragma once

#include <Eigen/Core>

#include "core/estimation/ekf/measurements.hpp"
#include "sim/random.hpp"
#include "sim/vehicle/quadrotor.hpp"

namespace landloc::sim {

struct ImuParams {
  double rate_hz = 1000.0;  // REFERENCE.md §4: the Crazyflie's IMU rate
  // 0.014 °/s/√Hz · √116 Hz = 0.151 °/s.
  double gyro_noise_rad_s = 2.63e-3;
  // 175 µg/√Hz · √230 Hz = 2.65 mg.
  double accel_noise_mps2 = 2.6e-2;
  // Turn-on bias left after the firmware's at-rest gyro calibration (assumed 0.1 °/s; raw ±1 °/s).
  double gyro_bias_initial_rad_s = 1.75e-3;
  // ±20 mg zero-g offset read as a 3σ bound (assumption): σ ≈ 6.5 mg.
  double accel_bias_initial_mps2 = 6.5e-2;
  // Bias random walks (assumed; ≈ 20 °/h and 0.5 mg after 100 s, the order of the data sheet's
  // temperature drifts over a flight's warm-up).
  double gyro_bias_walk_rad_s_per_sqrt_s = 1.0e-5;
  double accel_bias_walk_mps2_per_sqrt_s = 5.0e-4;
  // 16-bit over ±2000 °/s and over ±24 g; 0 turns quantisation off.
  double gyro_lsb_rad_s = 4000.0 / 65536.0 * 0.017453292519943295;
  double accel_lsb_mps2 = 48.0 * 9.80665 / 65536.0;
  double gyro_range_rad_s = 2000.0 * 0.017453292519943295;
  double accel_range_mps2 = 24.0 * 9.80665;
};

class Imu {
 public:
  Imu(const ImuParams& params, Rng rng);

  // One sample (one period 1/rate_hz). The biases walk every kBiasStepSamples samples by that
  // many periods' worth: the same random walk at 100 Hz, a tenth of its draws (a slow walk; the
  // noise draws were the simulator's largest cost).
  est::ImuSample sample(const Eigen::Vector3d& body_rates_rad_s, const Eigen::Vector3d& specific_force_body_mps2);
  est::ImuSample sample(const Quadrotor& q) {
    return sample(q.state().body_rates_rad_s, q.specific_force_body_mps2());
  }

  double period_s() const { return 1.0 / params_.rate_hz; }
  const ImuParams& params() const { return params_; }
  const Eigen::Vector3d& gyro_bias_rad_s() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_; }

 private:
  ImuParams params_;
  Rng rng_;
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d accel_bias_;
  static constexpr int kBiasStepSamples = 10;
  int until_bias_step_ = 0;
};

}  // namespace landloc::sim
