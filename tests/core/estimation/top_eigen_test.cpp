// SPDX-License-Identifier: MIT
#include "core/estimation/mds/top_eigen.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/estimation/mds/classical_mds.hpp"
#include "core/estimation/mds/symmetric_eigen.hpp"
#include "sim/random.hpp"

namespace landloc::est {
namespace {

// The double-centred matrix of classical MDS for n random anchors (dims-D spread) with noisy distances.
SymmetricMatrix mds_matrix(sim::Rng& rng, int n, int dims, double noise_m) {
  MdsCoordinates p = MdsCoordinates::Zero(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < dims; ++a) p(i, a) = static_cast<float>(rng.uniform(a == 2 ? 0.0 : -4.0, a == 2 ? 2.0 : 4.0));
  }
  SymmetricMatrix sq(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const float d = i == j ? 0.0f : (p.row(i) - p.row(j)).norm() + static_cast<float>(rng.normal(0, noise_m));
      sq(i, j) = sq(j, i) = d * d;
    }
  }
  const Eigen::VectorXf mean = sq.rowwise().mean();
  const float all = mean.mean();
  SymmetricMatrix b(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) b(i, j) = -0.5f * (sq(i, j) - mean(i) - mean(j) + all);
  }
  return b;
}

TEST(TopEigen, MatchesFullJacobiOnNoisyMdsMatrices) {
  sim::Rng rng(15);
  for (int n : {4, 6, 8, 12, 16}) {
    for (int dims : {2, 3}) {
      if (n < dims + 1) continue;
      for (double noise : {0.0, 0.02, 0.10}) {
        const SymmetricMatrix b = mds_matrix(rng, n, dims, noise);
        const SymmetricEigen full = symmetric_eigen(b);
        const TopEigen top = top_symmetric_eigen(b, dims);
        ASSERT_TRUE(full.converged && top.converged) << n << " " << dims << " " << noise;
        if (noise <= 0.02) {
          EXPECT_LE(top.iterations, 12) << n << " " << dims << " " << noise;
        }
        for (int k = 0; k < dims; ++k) EXPECT_NEAR(top.values(k), full.values(k), 1e-4f * full.values(0)) << n << " " << k;
        // Same invariant subspace: the projectors agree (vectors themselves may differ in sign).
        const Eigen::MatrixXf p_top = top.vectors * top.vectors.transpose();
        const Eigen::MatrixXf p_full = full.vectors.leftCols(dims) * full.vectors.leftCols(dims).transpose();
        EXPECT_LT((p_top - p_full).norm(), 2e-3f) << n << " " << dims << " " << noise;
        // Residuals small and vectors orthonormal.
        const Eigen::MatrixXf gram = top.vectors.transpose() * top.vectors;
        EXPECT_LT((gram - Eigen::MatrixXf::Identity(dims, dims)).norm(), 1e-5f);
      }
    }
  }
}

TEST(TopEigen, EqualTopEigenvaluesStillGiveTheirSubspace) {
  // The paper's square (±2, ±2): λ1 = λ2, any basis of the plane is right.
  MdsCoordinates p = MdsCoordinates::Zero(4, 3);
  p << -2, 2, 0, 2, -2, 0, 2, 2, 0, -2, -2, 0;
  SymmetricMatrix b(4, 4);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) b(i, j) = p.row(i).head<2>().dot(p.row(j).head<2>());  // centred already
  }
  const TopEigen top = top_symmetric_eigen(b, 2);
  ASSERT_TRUE(top.converged);
  EXPECT_NEAR(top.values(0), 16.0f, 1e-4f);
  EXPECT_NEAR(top.values(1), 16.0f, 1e-4f);
  EXPECT_LT((b * top.vectors - top.vectors * top.values.asDiagonal()).norm(), 1e-4f);
}

TEST(TopEigen, BadArgumentsAreRefused) {
  SymmetricMatrix b = SymmetricMatrix::Identity(4, 4);
  EXPECT_FALSE(top_symmetric_eigen(b, 0).converged);
  EXPECT_FALSE(top_symmetric_eigen(b, 4).converged);
  EXPECT_FALSE(top_symmetric_eigen(SymmetricMatrix::Identity(2, 2), 3).converged);
  EXPECT_FALSE(top_symmetric_eigen(SymmetricMatrix::Zero(4, 4), 2).converged);  // nothing to find
}

TEST(TopEigen, ClassicalMdsGivesTheJacobiCoordinates) {
  // classical_mds now uses top_symmetric_eigen; the coordinates equal those from the full Jacobi
  // decomposition (the previous implementation) to 0.1 mm (2D) / 0.5 mm (3D) after the paper's gauge.
  sim::Rng rng(16);
  for (int n : {4, 8, 16}) {
    for (int dims : {2, 3}) {
      MdsCoordinates p = MdsCoordinates::Zero(n, 3);
      for (int i = 0; i < n; ++i) {
        for (int a = 0; a < dims; ++a) p(i, a) = static_cast<float>(rng.uniform(a == 2 ? 0.0 : -4.0, a == 2 ? 2.0 : 4.0));
      }
      DistanceMatrix d(n, n);
      for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
          d(i, j) = d(j, i) = i == j ? 0.0f : (p.row(i) - p.row(j)).norm() + static_cast<float>(rng.normal(0, 0.02));
        }
      }
      MdsResult r = classical_mds(d, dims);
      ASSERT_EQ(r.status, MdsStatus::Ok);
      // Reference: the full decomposition of the same double-centred matrix.
      DistanceMatrix sq = d.cwiseProduct(d);
      const Eigen::VectorXf mean = sq.rowwise().mean();
      SymmetricMatrix b(n, n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) b(i, j) = -0.5f * (sq(i, j) - mean(i) - mean(j) + mean.mean());
      }
      const SymmetricEigen full = symmetric_eigen(b);
      MdsCoordinates ref = MdsCoordinates::Zero(n, 3);
      for (int k = 0; k < dims; ++k) ref.col(k) = full.vectors.col(k) * std::sqrt(full.values(k));
      ASSERT_TRUE(fix_gauge(r.coordinates, dims) && fix_gauge(ref, dims));
      // (3D: the third eigenvalue is small beside the first, so float round-off in either solver
      // moves its eigenvector more: 0.5 mm, against the 2 cm noise of the distances.)
      EXPECT_LT((r.coordinates - ref).rowwise().norm().maxCoeff(), dims == 2 ? 1e-4f : 5e-4f) << n << " " << dims;
    }
  }
}

}  // namespace
}  // namespace landloc::est
