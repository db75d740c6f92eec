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

std::optional<est::FlowMeasurement> FlowSensor::measure(const Eigen::Vector3d& body_velocity_mps, double height_m,
                                                        const Eigen::Quaterniond& attitude,
                                                        const Eigen::Vector3d& body_rates_rad_s) {
  const double r22 = attitude.toRotationMatrix()(2, 2);
  if (!params_.textured_floor || height_m < params_.min_height_m || r22 <= 0.0) {
    remainder_x_px_ = remainder_y_px_ = 0.0;  // tracking lost: nothing is carried over
    return std::nullopt;
  }
  const double dt = period_s();
  const double k = dt * params_.npix / params_.theta_pix_rad;
  est::FlowMeasurement m;
  m.dt_s = static_cast<float>(dt);
  m.std_px = static_cast<float>(params_.reported_std_px);
  m.dpixel_x = count(k * (body_velocity_mps.x() * r22 / height_m - body_rates_rad_s.y()), remainder_x_px_);
  m.dpixel_y = count(k * (body_velocity_mps.y() * r22 / height_m + body_rates_rad_s.x()), remainder_y_px_);
  return m;
}

}  // namespace landloc::sim
