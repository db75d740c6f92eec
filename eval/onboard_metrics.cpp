// SPDX-License-Identifier: MIT
#include "eval/onboard_metrics.hpp"

#include <algorithm>
#include <vector>

#include <cmath>
#include <string>

namespace landloc::eval {

Result<double> round_period_s(std::span<const double> arrival_times_s) {
  if (arrival_times_s.size() < 2)
    return Result<double>::failure("need at least two range arrivals");
  for (std::size_t i = 0; i < arrival_times_s.size(); ++i) {
    if (!std::isfinite(arrival_times_s[i])) {
      return Result<double>::failure("non-finite arrival time at index " + std::to_string(i));
    }
    if (i > 0 && !(arrival_times_s[i] > arrival_times_s[i - 1])) {
      return Result<double>::failure("arrival times not strictly increasing at index " +
                                     std::to_string(i));
    }
  }
  // The median interval: a lost exchange makes one interval two rounds long, which is not a
  // longer round (the mean interval would be 3 % too long at 1 % frame loss).
  std::vector<double> dt;
  dt.reserve(arrival_times_s.size() - 1);
  for (std::size_t i = 1; i < arrival_times_s.size(); ++i) dt.push_back(arrival_times_s[i] - arrival_times_s[i - 1]);
  const auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  double m = *mid;
  if (dt.size() % 2 == 0) m = 0.5 * (m + *std::max_element(dt.begin(), mid));
  return Result<double>::success(m);
}

Result<double> mean_power_w(double energy_j, double duration_s) {
  if (!std::isfinite(energy_j) || energy_j < 0.0) {
    return Result<double>::failure("energy must be finite and non-negative");
  }
  if (!std::isfinite(duration_s) || duration_s <= 0.0) {
    return Result<double>::failure("duration must be finite and positive");
  }
  return Result<double>::success(energy_j / duration_s);
}

}  // namespace landloc::eval
