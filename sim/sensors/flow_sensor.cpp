// SPDX-License-Identifier: MIT
#include "sim/sensors/flow_sensor.hpp"

#include <cmath>

namespace landloc::sim {

FlowSensor::FlowSensor(const FlowSensorParams& params, Rng rng) : params_(params), rng_(rng) {
  scale_error_ = params_.scale_error ? *params_.scale_error : rng_.normal(0.0, params_.scale_error_sigma);
}

float FlowSensor::count(double ideal_px, double& remainder_px) {
  const double px = (1.0 + scale_error_) * ideal_px + rng_.normal(0.0, params_.noise_px) + remainder_px;
  const double step = params_.count_step_px;
  const double out = params_.integer_counts && step > 0.0 ? std::round(px / step) * step : px;
  remainder_px = px - out;
  return static_cast<float>(out);
}

void FlowSensor::step_near_ground_error() {
  const double sigma = params_.near_ground_error_sigma_px;
  if (!near_ground_) {  // a new episode starts from the stationary distribution
    ground_error_px_[0] = rng_.normal(0.0, sigma);
    ground_error_px_[1] = rng_.normal(0.0, sigma);
    near_ground_ = true;
    return;
  }
  const double rho = std::exp(-period_s() / params_.near_ground_error_tau_s);
  const double drive = sigma * std::sqrt(1.0 - rho * rho);
  for (double& e : ground_error_px_) e = rho * e + rng_.normal(0.0, drive);
}

std::optional<est::FlowMeasurement> FlowSensor::measure(const Eigen::Vector3d& body_velocity_mps, double height_m,
                                                        const Eigen::Quaterniond& attitude,
                                                        const Eigen::Vector3d& body_rates_rad_s, bool motors_running) {
  const double r22 = attitude.toRotationMatrix()(2, 2);
  const bool low = height_m < params_.min_height_m;
  const bool near_ground = low && motors_running && params_.near_ground_error_sigma_px > 0.0;
  if (!params_.textured_floor || r22 <= 0.0 || (low && !near_ground)) {
    remainder_x_px_ = remainder_y_px_ = 0.0;  // tracking lost: nothing is carried over
    near_ground_ = false;
    return std::nullopt;
  }
  const double dt = period_s();
  const double k = dt * params_.npix / params_.theta_pix_rad;
  // Near the ground: the floored model's flow from the true motion, plus the episode's error.
  const double z = near_ground ? params_.min_height_m : height_m;
  double extra[2] = {0.0, 0.0};
  if (near_ground) {
    step_near_ground_error();
    extra[0] = ground_error_px_[0];
    extra[1] = ground_error_px_[1];
  } else {
    near_ground_ = false;
  }
  est::FlowMeasurement m;
  m.dt_s = static_cast<float>(dt);
  m.std_px = static_cast<float>(params_.reported_std_px);
  m.dpixel_x = count(k * (body_velocity_mps.x() * r22 / z - body_rates_rad_s.y()) + extra[0], remainder_x_px_);
  m.dpixel_y = count(k * (body_velocity_mps.y() * r22 / z + body_rates_rad_s.x()) + extra[1], remainder_y_px_);
  return m;
}

}  // namespace landloc::sim
