// SPDX-License-Identifier: MIT
// Anchor-drone landing error (paper §V-A, Fig. 5B): the distance |p^A_ADi − p~^T_ADi| between where
// an AD really landed and the position it believes it is at and announces to the MDs as its anchor
// coordinates. Horizontal only: ADs land on the floor, so the height carries no landing error.
#pragma once

#include <Eigen/Core>
#include <span>

#include "eval/result.hpp"

namespace landloc::eval {

// ‖(actual − announced)_xy‖ in metres; z is ignored. Fails on a non-finite coordinate (x or y).
Result<double> landing_error_m(const Eigen::Vector3d& actual_m, const Eigen::Vector3d& announced_m);

struct AnchorLanding {
  Eigen::Vector3d actual_m = Eigen::Vector3d::Zero();     // real landing position (truth)
  Eigen::Vector3d announced_m = Eigen::Vector3d::Zero();  // what the AD estimated / broadcasts
};

// Mean of landing_error_m over the ADs (the paper's "average landing error"). Fails on an empty
// list or any AD whose error fails (the message names it).
Result<double> mean_landing_error_m(std::span<const AnchorLanding> anchors);

}  // namespace landloc::eval
