// SPDX-License-Identifier: MIT
#include "eval/landing_metrics.hpp"

#include <string>

namespace landloc::eval {

Result<double> landing_error_m(const Eigen::Vector3d& actual_m,
                               const Eigen::Vector3d& announced_m) {
  if (!actual_m.head<2>().allFinite())
    return Result<double>::failure("non-finite actual landing position");
  if (!announced_m.head<2>().allFinite()) {
    return Result<double>::failure("non-finite announced landing position");
  }
  return Result<double>::success((actual_m - announced_m).head<2>().norm());
}

Result<double> mean_landing_error_m(std::span<const AnchorLanding> anchors) {
  if (anchors.empty()) return Result<double>::failure("no anchor-drones");
  double sum = 0.0;
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    const Result<double> e = landing_error_m(anchors[i].actual_m, anchors[i].announced_m);
    if (!e) return Result<double>::failure("anchor-drone " + std::to_string(i) + ": " + e.error());
    sum += *e;
  }
  return Result<double>::success(sum / static_cast<double>(anchors.size()));
}

}  // namespace landloc::eval
