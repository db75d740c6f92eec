// SPDX-License-Identifier: MIT
#include "core/estimation/mds/classical_mds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/random.hpp"

namespace landloc::est {
namespace {

DistanceMatrix distances_of(const MdsCoordinates& p) {
  const int n = static_cast<int>(p.rows());
  DistanceMatrix d(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) d(i, j) = (p.row(i) - p.row(j)).norm();
  }
  return d;
}

MdsCoordinates paper_targets() {
  MdsCoordinates p = MdsCoordinates::Zero(4, 3);
  p << -2, 2, 0, 2, -2, 0, 2, 2, 0, -2, -2, 0;  // AD0..AD3 target landing points (REFERENCE §1)
  return p;
}

float max_error(const MdsCoordinates& a, const MdsCoordinates& b) { return (a - b).rowwise().norm().maxCoeff(); }

TEST(ClassicalMds, ExactDistancesRecoverThePaperGeometryTo1mm) {
  const MdsCoordinates truth = paper_targets();
  MdsResult r = classical_mds(distances_of(truth), 2);
  ASSERT_EQ(r.status, MdsStatus::Ok);
  ASSERT_TRUE(fix_gauge(r.coordinates, 2));
  MdsCoordinates expected = truth;
  ASSERT_TRUE(fix_gauge(expected, 2));
  EXPECT_LT(max_error(r.coordinates, expected), 1e-3f);
  EXPECT_LT(r.stress, 1e-3f);
  // The gauge of the paper: AD0 at the origin, AD1 on +x, AD2 at y > 0.
  EXPECT_NEAR(r.coordinates.row(0).norm(), 0.0f, 1e-5f);
  EXPECT_GT(r.coordinates(1, 0), 0.0f);
  EXPECT_NEAR(r.coordinates(1, 1), 0.0f, 1e-4f);
  EXPECT_GT(r.coordinates(2, 1), 0.0f);
  EXPECT_NEAR(r.coordinates(1, 0), std::sqrt(32.0f), 1e-3f);  // |AD0 − AD1| = 4√2
}

TEST(ClassicalMds, TheReflectionIsResolvedWhateverTheInputOrientation) {
  MdsCoordinates truth = paper_targets();
  MdsCoordinates mirrored = truth;
  mirrored.col(0) = -mirrored.col(0);  // same distances, mirror image
  MdsResult a = classical_mds(distances_of(truth), 2), b = classical_mds(distances_of(mirrored), 2);
  ASSERT_TRUE(fix_gauge(a.coordinates, 2) && fix_gauge(b.coordinates, 2));
  EXPECT_LT(max_error(a.coordinates, b.coordinates), 1e-4f);
  EXPECT_GT(a.coordinates(2, 1), 0.0f);
}

TEST(ClassicalMds, EightAndSixteenAnchorsIn3D) {
  sim::Rng rng(3);
  for (int n : {8, 16}) {
    MdsCoordinates truth = MdsCoordinates::Zero(n, 3);
    for (int i = 0; i < n; ++i) {
      truth.row(i) << static_cast<float>(rng.uniform(-4, 4)), static_cast<float>(rng.uniform(-4, 4)),
          static_cast<float>(rng.uniform(0, 2.5));
    }
    MdsResult r = classical_mds(distances_of(truth), 3);
    ASSERT_EQ(r.status, MdsStatus::Ok) << n;
    ASSERT_TRUE(fix_gauge(r.coordinates, 3));
    ASSERT_TRUE(fix_gauge(truth, 3));
    EXPECT_LT(max_error(r.coordinates, truth), 1e-3f) << n;
  }
}

TEST(ClassicalMds, AveragedNoiseGivesTheExpectedAnchorError) {
  // REFERENCE §6: 4 anchors at (±2, ±2), σ = 10 cm averaged over n = 100 → ≈ 0.8 cm after alignment.
  sim::Rng rng(4);
  const MdsCoordinates truth = paper_targets();
  const DistanceMatrix exact = distances_of(truth);
  MdsCoordinates aligned_truth = truth;
  fix_gauge(aligned_truth, 2);
  double sum = 0;
  int count = 0;
  for (int trial = 0; trial < 300; ++trial) {
    DistanceMatrix d = exact;
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        d(i, j) = d(j, i) = exact(i, j) + static_cast<float>(rng.normal(0, 0.10 / std::sqrt(100.0)));
      }
    }
    MdsResult r = classical_mds(d, 2);
    ASSERT_EQ(r.status, MdsStatus::Ok);
    fix_gauge(r.coordinates, 2);
    for (int i = 0; i < 4; ++i) {
      sum += (r.coordinates.row(i) - aligned_truth.row(i)).norm();
      ++count;
    }
  }
  const double mean_error = sum / count;
  EXPECT_GT(mean_error, 0.002);
  EXPECT_LT(mean_error, 0.015);
  RecordProperty("mean_anchor_error_m", std::to_string(mean_error));
}

TEST(ClassicalMds, BadInputGetsItsOwnStatus) {
  DistanceMatrix d = distances_of(paper_targets());
  EXPECT_EQ(classical_mds(d.topLeftCorner(2, 2), 2).status, MdsStatus::BadSize);
  EXPECT_EQ(classical_mds(d, 4).status, MdsStatus::BadSize);
  DistanceMatrix asym = d;
  asym(0, 1) += 0.5f;
  EXPECT_EQ(classical_mds(asym, 2).status, MdsStatus::BadDistances);
  DistanceMatrix neg = d;
  neg(0, 1) = neg(1, 0) = -1.0f;
  EXPECT_EQ(classical_mds(neg, 2).status, MdsStatus::BadDistances);
  DistanceMatrix nan = d;
  nan(2, 3) = nan(3, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(classical_mds(nan, 2).status, MdsStatus::BadDistances);
  MdsCoordinates line = MdsCoordinates::Zero(4, 3);
  line << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
  EXPECT_EQ(classical_mds(distances_of(line), 2).status, MdsStatus::Degenerate);
  EXPECT_STRNE(to_string(MdsStatus::Degenerate), to_string(MdsStatus::BadDistances));
}

}  // namespace
}  // namespace landloc::est
