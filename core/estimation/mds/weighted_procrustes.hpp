// SPDX-License-Identifier: MIT
// Weighted rigid (Procrustes) alignment of a surveyed anchor shape onto independent estimates of
// the same anchors: find R, t minimising Σ w_i ‖R·s_i + t − e_i‖², w_i from each point's
// covariance, then reject (leave-one-out, Mahalanobis gate) the points that disagree. "All ADs
// define the frame": the targets e_i are every AD's own EKF estimate with its covariance (or the
// nominal layout, where that is what the system assumes), so no single AD's error fixes the frame.
//   dims 2: rotation about z (anchors on the floor or at one height) + translation in x, y, z
//   dims 3: full rotation (Horn's quaternion method: the top eigenvector of a 4 × 4 matrix)
// With allow_reflection the mirror image of the source is tried too and kept if it fits better:
// that is how a survey's MDS reflection is resolved by the commanded layout.
// Float, fixed sizes (≤ 16 points), no heap.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/estimation/mds/classical_mds.hpp"

namespace landloc::est {

struct AlignmentPoint {
  Eigen::Vector3f source = Eigen::Vector3f::Zero();         // in the shape's frame
  Eigen::Vector3f target = Eigen::Vector3f::Zero();         // in the frame to align to
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Identity();  // of target − R·source (m²): target + rotated source
  bool present = true;                                       // false: not used (a dead AD, no estimate)
};

struct ProcrustesConfig {
  int dims = 2;
  bool allow_reflection = false;
  // Leave-one-out gate on the squared Mahalanobis distance of a point from the fit of the others:
  // χ² 99.9 % with 2 (dims 2: x, y) or 3 degrees of freedom.
  float gate_chi2 = 13.8f;
  int max_rejected = 4;
};

enum class ProcrustesStatus : uint8_t {
  Ok = 0,
  BadInput,       // dims not 2 or 3, n > 16, a covariance not positive definite
  TooFewPoints,   // fewer than 2 (dims 2) or 3 (dims 3) present points
  Degenerate,     // the present points do not fix a rotation (coincident or collinear in 3D)
};
const char* to_string(ProcrustesStatus status);

struct ProcrustesResult {
  ProcrustesStatus status = ProcrustesStatus::BadInput;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // det −1 when reflected
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  bool reflected = false;
  int used = 0;                          // points present and not rejected
  bool rejected[kMaxMdsAnchors] = {};    // rejected by the gate
  float mahalanobis2[kMaxMdsAnchors] = {};  // of each present point's residual: a rejected point's
                                            // from the fit of the others, the rest from the final fit
  float rms_residual_m = 0.0f;           // over the used points, final fit

  Eigen::Vector3f apply(const Eigen::Vector3f& source) const { return rotation * source + translation; }
};

ProcrustesResult weighted_procrustes(const AlignmentPoint* points, int n, const ProcrustesConfig& config);

}  // namespace landloc::est
