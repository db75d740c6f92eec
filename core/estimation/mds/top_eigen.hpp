// SPDX-License-Identifier: MIT
// The k ≤ 3 eigenpairs of largest magnitude of a small symmetric matrix, by subspace (block
// power) iteration with a Rayleigh–Ritz step each iteration. Classical MDS needs only the top
// `dims` eigenpairs of the n × n double-centred matrix; the full cyclic Jacobi decomposition
// (symmetric_eigen.hpp) spends O(n³) per sweep on all n of them, subspace iteration O(n²·k) per
// iteration. The start is the pivoted Gram–Schmidt basis of the matrix's own columns, which spans
// the exact range of a noise-free MDS matrix (rank = dims), so a clean survey converges in one
// iteration and a noisy one at the rate |λ_{k+1}| / |λ_k| (the noise eigenvalues over the smallest
// layout eigenvalue). Float, fixed-size storage, no heap: runs on the anchor-drone's MCU.
#pragma once

#include <Eigen/Core>

#include "core/estimation/mds/symmetric_eigen.hpp"

namespace landloc::est {

inline constexpr int kMaxTopEigenpairs = 3;
using TopEigenValues = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxTopEigenpairs, 1>;
using TopEigenVectors = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxEigenSize, kMaxTopEigenpairs>;

struct TopEigen {
  TopEigenValues values;    // decreasing (algebraic) order; k of them
  TopEigenVectors vectors;  // n × k, orthonormal columns; column j belongs to values(j)
  int iterations = 0;
  bool converged = false;   // every residual ‖A v − λ v‖ ≤ tolerance · |λ_max|
};

// The iteration's three n × k blocks. On the drone the caller keeps them (MdsWorkspace), so the
// solve stays within the Loco deck task's small stack (ctest crazyflie_port_stack_budget).
struct TopEigenWork {
  float v[kMaxEigenSize][kMaxTopEigenpairs];
  float w[kMaxEigenSize][kMaxTopEigenpairs];
  float tmp[kMaxEigenSize][kMaxTopEigenpairs];
};

// k in 1..3 and k ≤ n ≤ 16; otherwise returns converged = false with no vectors.
void top_symmetric_eigen(const SymmetricMatrix& a, int k, TopEigenWork& work, TopEigen& out, int max_iterations = 60,
                         float tolerance = 3e-6f);
TopEigen top_symmetric_eigen(const SymmetricMatrix& a, int k, int max_iterations = 60,
                             float tolerance = 3e-6f);  // its workspace on the stack (host)

}  // namespace landloc::est
