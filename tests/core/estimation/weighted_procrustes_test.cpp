// SPDX-License-Identifier: MIT
#include "core/estimation/mds/weighted_procrustes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sim/random.hpp"

namespace landloc::est {
namespace {

Eigen::Matrix3f yaw(float a) { return Eigen::AngleAxisf(a, Eigen::Vector3f::UnitZ()).toRotationMatrix(); }

// n anchors on the floor (dims 2) or in a room (dims 3), their estimates = R·source + t + noise.
void make_points(sim::Rng& rng, int n, int dims, const Eigen::Matrix3f& R, const Eigen::Vector3f& t, double sigma_m,
                 AlignmentPoint* pts) {
  for (int i = 0; i < n; ++i) {
    pts[i].source = Eigen::Vector3f(static_cast<float>(rng.uniform(-3, 3)), static_cast<float>(rng.uniform(-3, 3)),
                                    dims == 3 ? static_cast<float>(rng.uniform(0, 2)) : 0.0f);
    Eigen::Vector3f noise(static_cast<float>(rng.normal(0, sigma_m)), static_cast<float>(rng.normal(0, sigma_m)),
                          static_cast<float>(rng.normal(0, sigma_m)));
    pts[i].target = R * pts[i].source + t + noise;
    const float var = static_cast<float>(sigma_m * sigma_m) + 1e-8f;
    pts[i].covariance = Eigen::Matrix3f::Identity() * var;
  }
}

TEST(WeightedProcrustes, ExactPointsGiveTheTransformIn2DAnd3D) {
  sim::Rng rng(1);
  for (int dims : {2, 3}) {
    const Eigen::Matrix3f R = dims == 2 ? yaw(0.7f)
                                        : Eigen::Matrix3f(Eigen::AngleAxisf(0.9f, Eigen::Vector3f(1, -2, 0.5).normalized()));
    const Eigen::Vector3f t(1.5f, -0.4f, dims == 2 ? 0.05f : 0.3f);
    AlignmentPoint pts[6];
    make_points(rng, 6, dims, R, t, 0.0, pts);
    ProcrustesConfig c;
    c.dims = dims;
    const ProcrustesResult r = weighted_procrustes(pts, 6, c);
    ASSERT_EQ(r.status, ProcrustesStatus::Ok) << to_string(r.status);
    EXPECT_LT((r.rotation - R).norm(), 1e-4f) << dims;
    EXPECT_LT((r.translation - t).norm(), 1e-4f) << dims;
    EXPECT_FALSE(r.reflected);
    EXPECT_EQ(r.used, 6);
  }
}

TEST(WeightedProcrustes, TheMirrorImageIsFoundOnlyWhenAllowed) {
  sim::Rng rng(2);
  for (int dims : {2, 3}) {
    AlignmentPoint pts[5];
    make_points(rng, 5, dims, yaw(-1.1f), Eigen::Vector3f(0.3f, 0.2f, 0.0f), 0.0, pts);
    for (AlignmentPoint& p : pts) p.source.x() = -p.source.x();  // the MDS mirror image
    ProcrustesConfig c;
    c.dims = dims;
    c.max_rejected = 0;
    EXPECT_GT(weighted_procrustes(pts, 5, c).rms_residual_m, 0.3f);
    c.allow_reflection = true;
    const ProcrustesResult r = weighted_procrustes(pts, 5, c);
    ASSERT_EQ(r.status, ProcrustesStatus::Ok);
    EXPECT_TRUE(r.reflected);
    EXPECT_LT(r.rms_residual_m, 1e-4f) << dims;
    EXPECT_NEAR(r.rotation.determinant(), -1.0f, 1e-4f);
  }
}

TEST(WeightedProcrustes, AnAdWhoseEstimateIsWrongBy1mIsRejected) {
  // Every AD's own EKF estimate (σ 10 cm, as landed ADs see after ≈ 3 m of dead-reckoning) defines
  // the frame; one of them is 1 m off in a random direction. 4 and 8 ADs, 50 trials each.
  sim::Rng rng(3);
  for (int n : {4, 8}) {
    int rejected_right = 0;
    double worst_without = 0.0, worst_plain = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
      AlignmentPoint pts[8];
      const Eigen::Matrix3f R = yaw(static_cast<float>(rng.uniform(-3.1, 3.1)));
      const Eigen::Vector3f t(static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1)), 0.0f);
      make_points(rng, n, 2, R, t, 0.10, pts);
      const int bad = trial % n;
      const double a = rng.uniform(0, 6.283);
      pts[bad].target += Eigen::Vector3f(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
      ProcrustesConfig c;
      c.max_rejected = 0;
      const ProcrustesResult plain = weighted_procrustes(pts, n, c);
      c.max_rejected = 2;
      const ProcrustesResult r = weighted_procrustes(pts, n, c);
      ASSERT_EQ(r.status, ProcrustesStatus::Ok);
      rejected_right += r.rejected[bad];
      for (int i = 0; i < n; ++i) EXPECT_TRUE(i == bad || !r.rejected[i] || n == 4) << "a good AD rejected";
      // Frame error where the good ADs stand.
      for (int i = 0; i < n; ++i) {
        if (i == bad) continue;
        const Eigen::Vector3f truth = R * pts[i].source + t;
        worst_without = std::max(worst_without, static_cast<double>((r.apply(pts[i].source) - truth).head<2>().norm()));
        worst_plain = std::max(worst_plain, static_cast<double>((plain.apply(pts[i].source) - truth).head<2>().norm()));
      }
    }
    // With 4 ADs the gate has only 3 others to judge by: allow a few misses.
    EXPECT_GE(rejected_right, n == 4 ? 45 : 50) << n;
    EXPECT_LT(worst_without, worst_plain) << n;
    RecordProperty("rejected_of_50_n" + std::to_string(n), rejected_right);
  }
}

TEST(WeightedProcrustes, ALargeCovarianceDownWeightsItsPoint) {
  sim::Rng rng(4);
  AlignmentPoint pts[5];
  make_points(rng, 5, 2, yaw(0.2f), Eigen::Vector3f::Zero(), 0.0, pts);
  pts[0].target += Eigen::Vector3f(0.5f, 0.0f, 0.0f);
  pts[0].covariance = Eigen::Matrix3f::Identity() * 1.0f;  // its EKF knows it is lost (σ 1 m)
  for (int i = 1; i < 5; ++i) pts[i].covariance = Eigen::Matrix3f::Identity() * 1e-4f;
  ProcrustesConfig c;
  c.max_rejected = 0;
  const ProcrustesResult r = weighted_procrustes(pts, 5, c);
  ASSERT_EQ(r.status, ProcrustesStatus::Ok);
  EXPECT_LT((r.rotation - yaw(0.2f)).norm(), 2e-3f);
  EXPECT_LT(r.translation.norm(), 2e-3f);
}

TEST(WeightedProcrustes, AbsentPointsAndBadInput) {
  sim::Rng rng(5);
  AlignmentPoint pts[4];
  make_points(rng, 4, 2, yaw(0.5f), Eigen::Vector3f(1, 0, 0), 0.0, pts);
  pts[1].present = false;
  pts[1].target = Eigen::Vector3f(100, 100, 0);  // a dead AD's stale estimate: ignored
  ProcrustesConfig c;
  ProcrustesResult r = weighted_procrustes(pts, 4, c);
  ASSERT_EQ(r.status, ProcrustesStatus::Ok);
  EXPECT_EQ(r.used, 3);
  EXPECT_LT((r.rotation - yaw(0.5f)).norm(), 1e-4f);
  pts[2].present = pts[3].present = false;
  EXPECT_EQ(weighted_procrustes(pts, 4, c).status, ProcrustesStatus::TooFewPoints);
  pts[2].present = pts[3].present = true;
  pts[0].covariance(0, 0) = -1.0f;
  EXPECT_EQ(weighted_procrustes(pts, 4, c).status, ProcrustesStatus::BadInput);
  pts[0].covariance = Eigen::Matrix3f::Identity();
  pts[0].target.x() = std::nanf("");
  EXPECT_EQ(weighted_procrustes(pts, 4, c).status, ProcrustesStatus::BadInput);
  c.dims = 4;
  EXPECT_EQ(weighted_procrustes(pts, 4, c).status, ProcrustesStatus::BadInput);
  EXPECT_STRNE(to_string(ProcrustesStatus::Degenerate), to_string(ProcrustesStatus::TooFewPoints));
}

}  // namespace
}  // namespace landloc::est
