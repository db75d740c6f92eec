// SPDX-License-Identifier: MIT
#include "sim/sensors/tof_sensor.hpp"

#include <algorithm>
#include <cmath>

namespace landloc::sim {

TofSensor::TofSensor(const TofSensorParams& params, Rng rng) : params_(params), rng_(rng) {}

double TofSensor::sigma_m(double distance_m) const {
  return params_.sigma_base_m * (1.0 + std::exp(params_.sigma_growth_per_m * (distance_m - params_.sigma_knee_m)));
}

std::optional<est::TofMeasurement> TofSensor::measure(double height_m, const Eigen::Quaterniond& attitude) {
  const double r22 = attitude.toRotationMatrix()(2, 2);
  if (r22 <= 0.0) return std::nullopt;
  const double d = std::max(0.0, height_m) / r22;
  if (d > params_.max_range_m) return std::nullopt;
  const double sigma = sigma_m(d);
  double reading = std::max(0.0, d + rng_.normal(0.0, sigma));  // the chip reports unsigned mm
  if (params_.millimetre_counts) reading = std::round(reading * 1000.0) / 1000.0;
  est::TofMeasurement m;
  m.distance_m = static_cast<float>(reading);
  m.std_m = static_cast<float>(sigma);
  return m;
}

}  // namespace landloc::sim
