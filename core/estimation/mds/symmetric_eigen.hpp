// SPDX-License-Identifier: MIT
// Eigen-decomposition of a small symmetric matrix by cyclic Jacobi rotations, in float with
// fixed-size storage. Eigen's SelfAdjointEigenSolver on runtime-sized (bounded) matrices pulls
// heap and double-precision symbols into the Cortex-M4 build; Jacobi needs neither, is exact to
// float precision for the ≤ 16×16 matrices of anchor self-localization, and is deterministic.
#pragma once

#include <Eigen/Core>

namespace landloc::est {

inline constexpr int kMaxEigenSize = 16;
using SymmetricMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxEigenSize, kMaxEigenSize>;
using EigenValues = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxEigenSize, 1>;

struct SymmetricEigen {
  EigenValues values;        // decreasing order
  SymmetricMatrix vectors;   // column k belongs to values(k)
  bool converged = false;
};

SymmetricEigen symmetric_eigen(const SymmetricMatrix& a, int max_sweeps = 30);
// The same into `out`, rotating a copy of `a` held in `work`: no matrix on the stack (the
// anchor-drone runs it on the Loco deck's task, whose stack is 1.8 kB: ports/crazyflie).
void symmetric_eigen(const SymmetricMatrix& a, SymmetricMatrix& work, SymmetricEigen& out, int max_sweeps = 30);

}  // namespace landloc::est
