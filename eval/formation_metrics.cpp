// SPDX-License-Identifier: MIT
#include "eval/formation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace landloc::eval {

Result<RelativeDistanceError> relative_distance_error(std::span<const Trajectory> mission_drones,
                                                      TimeWindow window) {
  using R = Result<RelativeDistanceError>;
  if (mission_drones.size() < 2) return R::failure("need at least two mission-drones");
  std::vector<SampleRange> ranges;
  ranges.reserve(mission_drones.size());
  for (std::size_t i = 0; i < mission_drones.size(); ++i) {
    const Result<SampleRange> range = select_window(mission_drones[i], window, {Field::Truth});
    if (!range) return R::failure("mission-drone " + std::to_string(i) + ": " + range.error());
    ranges.push_back(*range);
  }
  const std::size_t n = ranges[0].size();
  if (n < 2) return R::failure("window holds fewer than two samples");
  for (std::size_t i = 1; i < mission_drones.size(); ++i) {
    if (ranges[i].size() != n) {
      return R::failure("mission-drone " + std::to_string(i) + " has " +
                        std::to_string(ranges[i].size()) + " samples in the window, drone 0 has " +
                        std::to_string(n));
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double t0 = mission_drones[0].t_s[ranges[0].begin + k];
      const double ti = mission_drones[i].t_s[ranges[i].begin + k];
      if (std::abs(ti - t0) > kSampleTimeToleranceS) {
        return R::failure("mission-drone " + std::to_string(i) + " sample " + std::to_string(k) +
                          " of the window is at a different time than drone 0's");
      }
    }
  }

  const auto position = [&](std::size_t drone, std::size_t k) -> const Eigen::Vector3d& {
    return mission_drones[drone].truth_m[ranges[drone].begin + k];
  };
  RelativeDistanceError out;
  double sum_abs = 0.0;
  double sum_relative = 0.0;
  for (std::size_t i = 0; i < mission_drones.size(); ++i) {
    for (std::size_t j = i + 1; j < mission_drones.size(); ++j) {
      const double reference = (position(i, 0) - position(j, 0)).norm();
      if (reference < kMinReferenceDistanceM) {
        return R::failure("mission-drones " + std::to_string(i) + " and " + std::to_string(j) +
                          " start the window at the same position");
      }
      for (std::size_t k = 1; k < n; ++k) {
        const double e = std::abs((position(i, k) - position(j, k)).norm() - reference);
        sum_abs += e;
        sum_relative += e / reference;
        out.max_abs_error_m = std::max(out.max_abs_error_m, e);
        out.max_relative_error_pct = std::max(out.max_relative_error_pct, 100.0 * e / reference);
      }
      ++out.pairs;
    }
  }
  out.samples_per_pair = n - 1;
  const double count = static_cast<double>(out.pairs * out.samples_per_pair);
  out.mean_abs_error_m = sum_abs / count;
  out.mean_relative_error_pct = 100.0 * sum_relative / count;
  return R::success(out);
}

}  // namespace landloc::eval
