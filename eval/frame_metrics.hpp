// SPDX-License-Identifier: MIT
// How well a swarm's frame sits on the truth, apart from how well the MDs localize in it
// (issue 15). Without infrastructure the frame's origin and heading are only as good as what
// fixed them (the ADs' dead-reckoning and announced positions); these separate the two:
//   anchor_frame_error_m  RMS over the live ADs of ‖announced − true position‖ (mocap origin):
//                         how far the anchors the MDs range to are from where they say they are
//   aligned l-RMSE        l-RMSE after the best rigid alignment of the estimates onto the truth:
//                         a rotation about the vertical and a 3D translation, fitted by least
//                         squares over all the samples pooled (gravity fixes roll and pitch in
//                         every system, so a frame can only be off in heading and position);
//                         the accuracy that does not depend on where the frame sits.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/result.hpp"
#include "eval/trajectory.hpp"

namespace landloc::eval {

struct AnchorPlacement {
  Eigen::Vector3d truth_m;
  Eigen::Vector3d announced_m;
};

// Error when `anchors` is empty.
Result<double> anchor_frame_error_m(const std::vector<AnchorPlacement>& anchors);

struct FrameAlignment {
  double yaw_rad = 0.0;                             // rotation of the estimates about z
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  double aligned_rmse_m = 0.0;                      // 3D RMS of R·estimate + t − truth
  std::size_t samples = 0;
};

// Over the samples of every trajectory inside its window (windows[i] for trajectories[i]).
// Error when there are fewer than 2 samples or they do not fix a heading (all at one point).
Result<FrameAlignment> best_rigid_alignment(const std::vector<Trajectory>& trajectories, const std::vector<TimeWindow>& windows);

}  // namespace landloc::eval
