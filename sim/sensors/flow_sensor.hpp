// SPDX-License-Identifier: MIT
// The Flow deck v2's PMW3901 optical-flow sensor at 100 Hz, producing est::FlowMeasurement in
// the estimator's convention (measurements.hpp, REFERENCE.md §4):
//   dpixel_x = (1 + s)·dt·Npix/θpix·(v_x·R22/z − ω_y),  dpixel_y = (1 + s)·dt·Npix/θpix·(v_y·R22/z + ω_x)
// from the true body velocity v, the true height z above the floor, R22 = cos(tilt) and the
// true body rates ω, with a per-drone scale error s (lens / height calibration), Gaussian pixel
// noise and integer counts (the chip reports whole pixels and keeps the remainder).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/estimation/ekf/measurements.hpp"
#include "sim/random.hpp"
#include "sim/vehicle/quadrotor.hpp"

namespace landloc::sim {

struct FlowSensorParams {
  double rate_hz = 100.0;           // the Flow deck's flow rate; each reading covers 1/rate_hz
  double npix = 35.0;               // REFERENCE.md §4
  double theta_pix_rad = 0.71674;   // REFERENCE.md §4
  // Units: the estimator's (measurements.hpp), i.e. the deck's raw PMW3901 counts × 0.1 (the
  // Crazyflie's FLOW_RESOLUTION). The chip reports whole raw counts, so readings come in steps of
  // 0.1 with the remainder carried to the next read (the chip accumulates motion between reads).
  // Noise: 0.135 per reading, the robust σ of the real Flow deck's readings about the mocap-
  // predicted flow on the UTIL flights (eval/flow_residuals: 0.120–0.153 per axis, slope 1.01–1.02
  // against the model, so the model's constants hold); the Crazyflie's stock σ is 2 raw counts
  // (0.2, REFERENCE.md §4). The estimator is told the same σ.
  double noise_px = 0.135;
  bool integer_counts = true;       // quantise to whole raw counts (steps of count_step_px)
  double count_step_px = 0.1;       // one raw count
  double reported_std_px = 0.135;   // what the measurement tells the EKF: the measured σ
  // Below this the PMW3901 is out of focus (data sheet: 80 mm minimum; the EKF floors z at 0.1 m,
  // REFERENCE.md §4). With the motors off nothing comes (the real logs hold no flow records at
  // rest). With them running — take-off, and the landing's last second before they stop — the
  // deck keeps reporting, and what it reports is far from what the floored model expects: on the
  // UTIL flights the error per reading has σ 1.10 (vs 0.135 in flight) and each episode would move
  // a floored estimator by 5.0 cm RMS per axis (0.65–1.17 s episodes; eval::near_ground_flow,
  // tests/eval/flow_residuals_test.cpp). Modelled as the floored model's flow from the true motion
  // plus a Gauss–Markov error per axis, σ near_ground_error_sigma_px; its τ 0.03 s makes an
  // episode of that length give that spurious motion (lag-1 correlation 0.72, measured 0.5).
  double min_height_m = 0.1;
  double near_ground_error_sigma_px = 1.1;  // 0: nothing below min_height_m, motors or not
  double near_ground_error_tau_s = 0.03;
  double scale_error_sigma = 0.03;  // per-drone scale error drawn from N(0, σ) (assumed: a few %)
  std::optional<double> scale_error;  // if set, used as is instead of being drawn
  bool textured_floor = true;       // false: a texture-less floor, the chip reports no motion
};

class FlowSensor {
 public:
  FlowSensor(const FlowSensorParams& params, Rng rng);

  // One reading over the last 1/rate_hz; nothing over a texture-less floor, when the camera does
  // not face the floor (R22 ≤ 0), or below min_height_m with the motors off; below it with the
  // motors running, the near-ground reading described above.
  std::optional<est::FlowMeasurement> measure(const Eigen::Vector3d& body_velocity_mps, double height_m,
                                              const Eigen::Quaterniond& attitude,
                                              const Eigen::Vector3d& body_rates_rad_s, bool motors_running = false);
  // Motors running: the rotors carry more than a tenth of the weight (the Crazyflie's own
  // in-flight test, thrust > 0.1 g).
  std::optional<est::FlowMeasurement> measure(const Quadrotor& q) {
    const bool running = q.thrust_n() > 0.1 * q.params().mass_kg * q.params().gravity_mps2;
    return measure(q.body_velocity_mps(), q.height_above_floor_m(), q.state().attitude, q.state().body_rates_rad_s,
                   running);
  }

  void set_textured_floor(bool textured) { params_.textured_floor = textured; }
  double scale_error() const { return scale_error_; }
  double period_s() const { return 1.0 / params_.rate_hz; }
  const FlowSensorParams& params() const { return params_; }

 private:
  float count(double ideal_px, double& remainder_px);
  void step_near_ground_error();

  FlowSensorParams params_;
  Rng rng_;
  double scale_error_;
  double remainder_x_px_ = 0.0, remainder_y_px_ = 0.0;
  bool near_ground_ = false;                // inside a near-ground episode
  double ground_error_px_[2] = {0.0, 0.0};  // its Gauss–Markov error (x, y)
};

}  // namespace landloc::sim
