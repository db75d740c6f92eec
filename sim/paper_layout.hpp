// SPDX-License-Identifier: MIT
// Where things stand in the paper's experiments (REFERENCE.md §1), in the global frame (m).
#pragma once

#include <Eigen/Core>

namespace landloc::sim {

// AD0 … AD3 target landing points, and their take-off points (automatic / self-localizing).
inline const Eigen::Vector2d kAdTargets[4] = {{-2, 2}, {2, -2}, {2, 2}, {-2, -2}};
inline const Eigen::Vector2d kAdTakeoffs[4] = {{-1, 0}, {1, 0}, {0, 1}, {0, -1}};
// The LPS baseline: the four corners and (±2, 0); three anchors at 2.13 m, three at 0.17 m.
inline const Eigen::Vector3d kLpsAnchors[6] = {{-2, 2, 2.13}, {2, -2, 2.13}, {2, 0, 2.13},
                                              {2, 2, 0.17},  {-2, -2, 0.17}, {-2, 0, 0.17}};

}  // namespace landloc::sim
