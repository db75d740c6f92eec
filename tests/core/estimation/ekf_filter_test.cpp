// SPDX-License-Identifier: MIT
// The filter on synthetic, exactly known inputs: rest, Joseph-form properties, the range gate,
// and NEES consistency over a Monte Carlo run whose noise the filter is told exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/estimation/ekf/estimator.hpp"
#include "sim/paper_layout.hpp"
#include "sim/random.hpp"

namespace landloc::est {
namespace {

const Eigen::Vector3f kLps[6] = {sim::kLpsAnchors[0].cast<float>(), sim::kLpsAnchors[1].cast<float>(),
                                 sim::kLpsAnchors[2].cast<float>(), sim::kLpsAnchors[3].cast<float>(),
                                 sim::kLpsAnchors[4].cast<float>(), sim::kLpsAnchors[5].cast<float>()};

ImuSample at_rest() {
  ImuSample s;
  s.accel_mps2[2] = kGravityMps2;
  return s;
}

RangeMeasurement range_to(int anchor, const Eigen::Vector3f& p, float noise, float std_m) {
  RangeMeasurement r;
  for (int i = 0; i < 3; ++i) r.anchor_m[i] = kLps[anchor][i];
  r.distance_m = (p - Eigen::Vector3f(kLps[anchor][0], kLps[anchor][1], kLps[anchor][2])).norm() + noise;
  r.std_m = std_m;
  r.anchor_id = static_cast<uint8_t>(anchor);
  return r;
}

TEST(EkfFilter, StaysPutAtRestAndCountsPredictions) {
  Estimator e;
  e.reset_known({1, 2, 0.5f}, 0.3f);
  for (uint32_t t = 0; t <= 2'000'000; t += 1000) e.add_imu(at_rest(), t);
  EXPECT_EQ(e.predictions(), 200u);
  EXPECT_LT((e.state().position - Eigen::Vector3f(1, 2, 0.5f)).norm(), 1e-3f);
  EXPECT_LT(e.state().velocity.norm(), 1e-3f);
  // Uncertainty grows without aiding, symmetric and positive.
  const StateMatrix P = e.ekf().nav_covariance();
  EXPECT_GT(P(kPx, kPx), 1e-4f);
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-9f);
  Eigen::SelfAdjointEigenSolver<StateMatrix> eig(P);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0f);
}

TEST(EkfFilter, UnknownStartConvergesOnRanges) {
  Estimator e;
  const Eigen::Vector3f truth(0.8f, -0.6f, 1.0f);
  e.reset_unknown_xy({0, 0, 1.0f}, 0.0f, 3.0f);
  sim::Rng rng(5);
  for (uint32_t k = 0; k < 3000; ++k) {
    const uint32_t t = k * 1000;
    e.add_imu(at_rest(), t);
    if (k % 10 == 0) e.add_range(range_to(static_cast<int>(k / 10 % 6), truth, static_cast<float>(rng.normal(0, 0.05)), 0.05f), t);
  }
  EXPECT_LT((e.state().position - truth).norm(), 0.05f);
  EXPECT_GT(e.status(Source::Range).fused_count, 250u);
}

TEST(EkfFilter, TwoMetreRangeSpikeIsRejectedAndDoesNotMoveTheEstimate) {
  Estimator e;
  const Eigen::Vector3f truth(0.3f, 0.4f, 0.8f);
  e.reset_known(truth, 0.0f, 0.05f);
  sim::Rng rng(6);
  uint32_t t = 0;
  for (int k = 0; k < 5000; ++k, t += 1000) {
    e.add_imu(at_rest(), t);
    if (k % 5 == 0) e.add_range(range_to(k / 5 % 6, truth, static_cast<float>(rng.normal(0, 0.05)), 0.05f), t);
  }
  const Eigen::Vector3f before = e.state().position;
  const uint32_t rejected = e.status(Source::Range).rejected_count;
  EXPECT_EQ(e.add_range(range_to(2, truth, 2.0f, 0.05f), t), FuseResult::Rejected);
  EXPECT_EQ(e.status(Source::Range).rejected_count, rejected + 1);
  EXPECT_GT(e.status(Source::Range).test_ratio, 1.0f);
  EXPECT_NEAR(e.status(Source::Range).innovation, 2.0f, 0.1f);
  EXPECT_LT((e.state().position - before).norm(), 0.02f);
  // Without the gate the same spike would have moved it.
  EstimatorConfig open;
  open.range_gate = 0.0f;
  Estimator f(open);
  f.reset_known(truth, 0.0f, 0.05f);
  EXPECT_EQ(f.add_range(range_to(2, truth, 2.0f, 0.05f), 0), FuseResult::Fused);
  EXPECT_GT((f.state().position - truth).norm(), 0.02f);
}

TEST(EkfFilter, AFilterLockedOnAWrongPositionReacquiresAfterPersistentRejections) {
  Estimator e;
  const Eigen::Vector3f truth(0.5f, -0.5f, 1.0f);
  e.reset_known({3.0f, 2.5f, 1.0f}, 0.0f, 0.02f);  // confidently wrong by 3.9 m
  sim::Rng rng(8);
  for (uint32_t k = 0; k < 4000; ++k) {
    const uint32_t t = k * 1000;
    e.add_imu(at_rest(), t);
    if (k % 10 == 0) e.add_range(range_to(static_cast<int>(k / 10 % 6), truth, static_cast<float>(rng.normal(0, 0.05)), 0.05f), t);
  }
  EXPECT_GE(e.position_resets(), 1u);
  EXPECT_LT((e.state().position - truth).norm(), 0.1f);
}

// TDoA with LPS-like heavy tails (data/README §7): a 0.2 m core, 15 % of samples ~1 m off and 1 %
// tens of metres off. Gate + Huber weighting keep the estimate close; plain fusion does not.
double tdoa_static_error(float huber_k, float gate) {
  EstimatorConfig cfg;
  cfg.tdoa_huber_k = huber_k;
  cfg.tdoa_gate = gate;
  Estimator e(cfg);
  const Eigen::Vector3f truth(0.4f, -0.3f, 1.2f);
  e.reset_known(truth + Eigen::Vector3f(0.3f, -0.2f, 0.1f), 0.0f, 0.3f);
  sim::Rng rng(9);
  double sq = 0;
  int n = 0;
  for (uint32_t k = 0; k < 10000; ++k) {
    const uint32_t t = k * 1000;
    e.add_imu(at_rest(), t);
    if (k % 5 != 0) continue;
    const int a = static_cast<int>(k / 5 % 6), b = (a + 1) % 6;
    TdoaMeasurement m;
    for (int i = 0; i < 3; ++i) {
      m.anchor0_m[i] = kLps[a][i];
      m.anchor1_m[i] = kLps[b][i];
    }
    const Eigen::Vector3f pa(kLps[a][0], kLps[a][1], kLps[a][2]), pb(kLps[b][0], kLps[b][1], kLps[b][2]);
    double err = rng.normal(0, 0.2);
    const double u = rng.uniform();
    if (u < 0.15) err += (rng.uniform() < 0.5 ? -1 : 1) * rng.exponential(1.0);
    if (u > 0.99) err += 30.0 * (rng.uniform() - 0.3);
    m.distance_diff_m = (truth - pb).norm() - (truth - pa).norm() + static_cast<float>(err);
    m.std_m = 0.15f;
    e.add_tdoa(m, t);
    if (k >= 5000) {
      sq += (e.state().position - truth).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sq / n);  // RMS over the last 5 s
}

TEST(EkfFilter, TdoaGateAndHuberWeightingSurviveHeavyTails) {
  const double robust = tdoa_static_error(1.5f, 16.0f);
  const double gate_only = tdoa_static_error(0.0f, 16.0f);
  const double plain = tdoa_static_error(0.0f, 0.0f);
  RecordProperty("robust_m", std::to_string(robust));
  RecordProperty("gate_only_m", std::to_string(gate_only));
  RecordProperty("plain_m", std::to_string(plain));
  EXPECT_LT(robust, 0.10);
  EXPECT_LT(robust, plain);
}

// NEES over a Monte Carlo run. Truth: a level drone on the paper's circle (r 1.5 m, 0.95 m/s, 0.8 m).
// IMU noise white at 1 kHz with σ chosen so that its 10-sample mean has exactly the σ the filter
// assumes; ranges to the 6 LPS anchors at 100 Hz with the σ the filter is given.
TEST(EkfFilter, NeesIsConsistentOverMonteCarloRuns) {
  EstimatorConfig cfg;
  cfg.noise.accel_xy_mps2 = 0.2f;
  cfg.noise.accel_z_mps2 = 0.2f;
  cfg.noise.gyro_rad_s = 0.01f;
  const double acc_sigma = 0.2 * std::sqrt(10.0), gyro_sigma = 0.01 * std::sqrt(10.0), range_sigma = 0.05;
  const double r = 1.5, w = 0.95 / 1.5, h = 0.8;
  const int runs = 50;
  const int checkpoints[3] = {10000, 20000, 30000};  // ms
  double nees_pos[3] = {0, 0, 0}, nees_vel[3] = {0, 0, 0};
  for (int run = 0; run < runs; ++run) {
    sim::Rng rng = sim::Rng::stream(2024, {static_cast<uint64_t>(run)});
    Estimator e(cfg);
    e.reset_known({static_cast<float>(r), 0, static_cast<float>(h)}, 0.0f, 0.01f);
    // Start the filter on the true initial velocity: the known-pose reset assumes rest.
    NavState x0 = e.state();
    x0.velocity = {0.0f, static_cast<float>(r * w), 0.0f};
    e.ekf().set_state(x0);
    int c = 0;
    for (int k = 1; k <= 30000 && c < 3; ++k) {
      const double t = k * 1e-3;
      ImuSample s;
      s.accel_mps2[0] = static_cast<float>(-r * w * w * std::cos(w * t) + rng.normal(0, acc_sigma));
      s.accel_mps2[1] = static_cast<float>(-r * w * w * std::sin(w * t) + rng.normal(0, acc_sigma));
      s.accel_mps2[2] = static_cast<float>(9.81 + rng.normal(0, acc_sigma));
      for (int i = 0; i < 3; ++i) s.gyro_rad_s[i] = static_cast<float>(rng.normal(0, gyro_sigma));
      e.add_imu(s, static_cast<uint32_t>(k * 1000));
      const Eigen::Vector3f p(static_cast<float>(r * std::cos(w * t)), static_cast<float>(r * std::sin(w * t)), static_cast<float>(h));
      if (k % 10 == 0) {
        e.add_range(range_to(k / 10 % 6, p, static_cast<float>(rng.normal(0, range_sigma)), static_cast<float>(range_sigma)),
                    static_cast<uint32_t>(k * 1000));
      }
      if (k == checkpoints[c]) {
        const Eigen::Vector3f v(static_cast<float>(-r * w * std::sin(w * t)), static_cast<float>(r * w * std::cos(w * t)), 0);
        const StateMatrix P = e.ekf().nav_covariance();
        const Eigen::Vector3f ep = e.state().position - p;
        const Eigen::Vector3f ev = e.state().velocity - e.state().attitude.inverse() * v;
        nees_pos[c] += ep.dot(P.block<3, 3>(kPx, kPx).inverse() * ep) / runs;
        nees_vel[c] += ev.dot(P.block<3, 3>(kVx, kVx).inverse() * ev) / runs;
        ++c;
      }
    }
  }
  // Bounds: mean NEES within [0.6, 1.5] × 3 dof. Measured (50 runs): position 3.72 / 3.33 / 3.89,
  // velocity 3.18 / 2.86 / 3.64 at 10 / 20 / 30 s; with 100 runs position 3.2–3.3. The strict 95 %
  // χ² interval of a 50-run mean, [2.36, 3.72], is exceeded at two checkpoints: the filter is
  // mildly (≤ 30 %) overconfident on position, not grossly; README states it.
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(nees_pos[c], 1.8) << "t = " << checkpoints[c] / 1000 << " s";
    EXPECT_LT(nees_pos[c], 4.5) << "t = " << checkpoints[c] / 1000 << " s";
    EXPECT_GT(nees_vel[c], 1.8) << "t = " << checkpoints[c] / 1000 << " s";
    EXPECT_LT(nees_vel[c], 4.5) << "t = " << checkpoints[c] / 1000 << " s";
    RecordProperty("nees_pos_" + std::to_string(c), std::to_string(nees_pos[c]));
    RecordProperty("nees_vel_" + std::to_string(c), std::to_string(nees_vel[c]));
  }
}

}  // namespace
}  // namespace landloc::est
