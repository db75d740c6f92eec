// SPDX-License-Identifier: MIT
// Classical multidimensional scaling (Torgerson): coordinates from a matrix of pairwise
// distances, then the paper's gauge (§IV-C): anchor 0 at the origin, anchor 1 on +x, anchor 2 at
// y > 0. Fixed maximum size, no heap: runs on the anchor-drone's MCU (the paper reports < 1 ms).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "core/estimation/mds/top_eigen.hpp"

namespace landloc::est {

inline constexpr int kMaxMdsAnchors = 16;

using DistanceMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMdsAnchors, kMaxMdsAnchors>;
using MdsCoordinates = Eigen::Matrix<float, Eigen::Dynamic, 3, 0, kMaxMdsAnchors, 3>;

enum class MdsStatus : uint8_t {
  Ok = 0,
  BadSize,        // fewer than dims + 1 anchors or more than 16
  BadDistances,   // not symmetric, negative, non-finite or a non-zero diagonal
  Degenerate,     // the anchors do not span `dims` dimensions (e.g. all on a line)
};
const char* to_string(MdsStatus status);

struct MdsResult {
  MdsStatus status = MdsStatus::BadSize;
  MdsCoordinates coordinates;  // one row per anchor; columns beyond `dims` are 0
  float stress = 0.0f;         // RMS of (‖p_i − p_j‖ − d_ij) over pairs, m
};

// Scratch for classical_mds, kept by the caller (an AslRole member on the drone) so that no
// 16 × 16 matrix lives on the stack: the anchor-drone solves on the Loco deck's task, whose
// stack is 1.8 kB (ports/crazyflie, ctest crazyflie_port_stack_budget).
struct MdsWorkspace {
  DistanceMatrix squared;
  DistanceMatrix centred;
  TopEigen eigen;  // the top `dims` eigenpairs (top_eigen.hpp)
  TopEigenWork eigen_work;
};

// `dims` is 2 (anchors at one height: the paper's hovering ADs) or 3.
void classical_mds(const DistanceMatrix& distances, int dims, MdsWorkspace& work, MdsResult& out);
MdsResult classical_mds(const DistanceMatrix& distances, int dims);  // its workspace on the stack (host)

// Gauge of the paper: translate anchor 0 to the origin, rotate anchor 1 onto +x, reflect so that
// anchor 2 has y > 0 (and, in 3D, anchor 3 z > 0). Returns false when anchors 0 and 1 coincide
// or anchor 2 lies on their line.
bool fix_gauge(MdsCoordinates& coordinates, int dims);

}  // namespace landloc::est
