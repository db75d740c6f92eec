// SPDX-License-Identifier: MIT
#include "sim/uwb/flight_error.hpp"

#include <algorithm>
#include <cmath>

namespace landloc::sim {
namespace {
constexpr uint64_t kFlightKey = 0xF1167;
}

double FlightError::at(uint32_t a, uint32_t b, const Eigen::Vector3d& p_a, const Eigen::Vector3d& p_b) {
  if (params_.sigma_m <= 0.0) return 0.0;
  const uint32_t lo = std::min(a, b), hi = std::max(a, b);
  const Eigen::Vector3d& p_lo = a == lo ? p_a : p_b;
  const Eigen::Vector3d& p_hi = a == lo ? p_b : p_a;
  const uint64_t key = (uint64_t{lo} << 32) | hi;
  auto it = links_.find(key);
  if (it == links_.end()) it = links_.emplace(key, Link{p_lo, p_hi, 0.0, false, Rng::stream(seed_, {kFlightKey, lo, hi})}).first;
  Link& l = it->second;
  if (std::max(p_lo.z(), p_hi.z()) <= params_.min_height_m) {
    l.active = false;
    return 0.0;
  }
  if (!l.active) {
    l.value_m = params_.sigma_m * l.rng.normal();  // a fresh draw at take-off
    l.active = true;
  } else {
    const double travelled = (p_lo - l.p_lo).norm() + (p_hi - l.p_hi).norm();
    if (travelled > 0.0) {
      const double rho = std::exp(-travelled / params_.length_m);
      l.value_m = rho * l.value_m + std::sqrt(1.0 - rho * rho) * params_.sigma_m * l.rng.normal();
    }
  }
  l.p_lo = p_lo;
  l.p_hi = p_hi;
  return l.value_m;
}

}  // namespace landloc::sim
