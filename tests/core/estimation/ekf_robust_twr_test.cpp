// SPDX-License-Identifier: MIT
// Robust TWR fusion (issue 13 item 3): Huber weighting of what passes the gate, re-acquisition on
// a running rejection fraction (not on rejections in a row), and the per-anchor status that names
// a bad anchor.
#include <gtest/gtest.h>

#include <cmath>

#include "core/estimation/ekf/estimator.hpp"
#include "core/estimation/ekf/estimator_profile.hpp"
#include "sim/paper_layout.hpp"
#include "sim/random.hpp"

namespace landloc::est {
namespace {

Eigen::Vector3f lps(int k) { return sim::kLpsAnchors[k].cast<float>(); }

ImuSample at_rest() {
  ImuSample s;
  s.accel_mps2[2] = kGravityMps2;
  return s;
}

RangeMeasurement range_to(int anchor, const Eigen::Vector3f& p, float error_m, float std_m) {
  RangeMeasurement r;
  for (int i = 0; i < 3; ++i) r.anchor_m[i] = lps(anchor)[i];
  r.distance_m = (p - lps(anchor)).norm() + error_m;
  r.std_m = std_m;
  r.anchor_id = static_cast<uint8_t>(anchor);
  return r;
}

// A static tag among the six LPS anchors, 80 Hz round robin, σ 0.1 m core; 10 % of the ranges
// carry a positive NLOS excess ~ Exp(0.8 m) (longer path, never shorter). RMS error over the last
// 20 s of 40.
double static_twr_error(float huber_k, uint64_t seed) {
  EstimatorConfig c;
  c.range_huber_k = huber_k;
  Estimator e(c);
  const Eigen::Vector3f truth(0.4f, -0.3f, 0.1f);
  e.reset_known(truth + Eigen::Vector3f(0.2f, 0.1f, 0.0f), 0.0f, 0.3f);
  sim::Rng rng(seed);
  double sq = 0;
  int n = 0;
  for (uint32_t k = 0; k < 40000; ++k) {
    const uint32_t t = k * 1000;
    e.add_imu(at_rest(), t);
    if (k % 100 == 0) e.add_at_rest(t);
    if (k % 12 != 0) continue;
    double err = rng.normal(0, 0.1);
    if (rng.uniform() < 0.10) err += rng.exponential(0.8);
    e.add_range(range_to(static_cast<int>(k / 12 % 6), truth, static_cast<float>(err), 0.1f), t);
    if (k >= 20000) {
      sq += (e.state().position - truth).head<2>().squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sq / n);
}

TEST(EkfRobustTwr, HuberWeightingHoldsAStaticTagUnderNlosTails) {
  double huber = 0, plain = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    huber += static_twr_error(1.0f, seed) / 3;
    plain += static_twr_error(0.0f, seed) / 3;
  }
  RecordProperty("huber_xy_m", std::to_string(huber));
  RecordProperty("gate_only_xy_m", std::to_string(plain));
  EXPECT_LT(huber, 0.9 * plain);  // measured 0.0073 vs 0.0093 m
  EXPECT_LT(huber, 0.02);
}

// A filter confidently 1.25 m off (σ 2 cm), horizontally and across the line of sight to anchor 0:
// that anchor's ranges barely change and pass the gate, every sixth range, so rejections never come
// more than five in a row (a rule counting them in a row would never fire); the running fraction
// resets it.
TEST(EkfRobustTwr, AFilterHeldOffWhileSomeRangesStillPassReacquires) {
  Estimator e;
  const Eigen::Vector3f truth(0.5f, -0.5f, 0.1f);
  const Eigen::Vector3f to0 = (lps(0) - truth).normalized();
  const Eigen::Vector3f off = 1.25f * to0.cross(Eigen::Vector3f::UnitZ()).normalized();
  e.reset_known(truth + off, 0.0f, 0.02f);
  sim::Rng rng(8);
  uint32_t longest_run = 0, run = 0, first_reset_ms = 0, fused_before = 0;
  for (uint32_t k = 0; k < 6000; ++k) {
    const uint32_t t = k * 1000;
    e.add_imu(at_rest(), t);
    if (k % 100 == 0) e.add_at_rest(t);
    if (k % 12 != 0) continue;
    const bool locked = e.position_resets() == 0;
    const FuseResult r = e.add_range(range_to(static_cast<int>(k / 12 % 6), truth, static_cast<float>(rng.normal(0, 0.05)), 0.05f), t);
    if (locked) {
      run = r == FuseResult::Rejected ? run + 1 : 0;
      longest_run = std::max(longest_run, run);
      if (r == FuseResult::Fused) ++fused_before;
      if (e.position_resets() > 0) first_reset_ms = k;
    }
  }
  RecordProperty("longest_rejection_run_before_reset", std::to_string(longest_run));
  RecordProperty("fused_before_reset", std::to_string(fused_before));
  RecordProperty("first_reset_ms", std::to_string(first_reset_ms));
  EXPECT_GT(fused_before, 0u);    // the ranges across the error did pass
  EXPECT_LT(longest_run, 40u);    // so 40 in a row never came
  EXPECT_GE(e.position_resets(), 1u);
  EXPECT_LT(first_reset_ms, 1000u);  // within a second, not the 6 s of the locked MD
  EXPECT_LT((e.state().position - truth).head<2>().norm(), 0.1f);
}

TEST(EkfRobustTwr, ResetIsNotTriggeredByAHealthyFilter) {
  Estimator e;
  const Eigen::Vector3f truth(0.5f, -0.5f, 0.1f);
  e.reset_known(truth, 0.0f, 0.05f);
  sim::Rng rng(3);
  for (uint32_t k = 0; k < 20000; ++k) {
    e.add_imu(at_rest(), k * 1000);
    if (k % 12 == 0) e.add_range(range_to(static_cast<int>(k / 12 % 6), truth, static_cast<float>(rng.normal(0, 0.1)), 0.1f), k * 1000);
  }
  EXPECT_EQ(e.position_resets(), 0u);
}

// Anchor 3's ranges are 0.6 m long (NLOS behind a wall): its per-anchor status stands out by
// innovation RMS, normalised innovation and rejections; the counts add up to the source's.
TEST(EkfRobustTwr, PerAnchorStatusNamesTheBadAnchor) {
  Estimator e;
  const Eigen::Vector3f truth(0.5f, -0.5f, 0.1f);
  e.reset_known(truth, 0.0f, 0.05f);
  sim::Rng rng(4);
  for (uint32_t k = 0; k < 20000; ++k) {
    e.add_imu(at_rest(), k * 1000);
    if (k % 100 == 0) e.add_at_rest(k * 1000);
    if (k % 12 != 0) continue;
    const int a = static_cast<int>(k / 12 % 6);
    e.add_range(range_to(a, truth, static_cast<float>(rng.normal(0, 0.05) + (a == 3 ? 0.6 : 0.0)), 0.1f), k * 1000);
  }
  uint32_t fused = 0, rejected = 0;
  int worst_rms = -1, worst_nis = -1;
  for (int a = 0; a < 6; ++a) {
    const AnchorStatus& s = e.anchor_status(a);
    fused += s.fused_count;
    rejected += s.rejected_count;
    EXPECT_EQ(s.innovations, s.fused_count + s.rejected_count);
    if (worst_rms < 0 || s.innovation_rms_m() > e.anchor_status(worst_rms).innovation_rms_m()) worst_rms = a;
    if (worst_nis < 0 || s.mean_normalised_sq() > e.anchor_status(worst_nis).mean_normalised_sq()) worst_nis = a;
  }
  EXPECT_EQ(fused, e.status(Source::Range).fused_count);
  EXPECT_EQ(rejected, e.status(Source::Range).rejected_count);
  EXPECT_EQ(worst_rms, 3);
  EXPECT_EQ(worst_nis, 3);
  EXPECT_GT(e.anchor_status(3).innovation_rms_m(), 0.3f);
  EXPECT_GT(e.anchor_status(3).max_test_ratio, e.anchor_status(0).max_test_ratio);
  EXPECT_EQ(e.anchor_status(kMaxStatusAnchors).fused_count, 0u);  // out of range: an empty record
}

// TDoA counts for both anchors of a pair; the stock TDoA outlier rule's drops count as rejections.
TEST(EkfRobustTwr, TdoaCountsForBothAnchors) {
  Estimator e;
  const Eigen::Vector3f truth(0.5f, -0.5f, 1.0f);
  e.reset_known(truth, 0.0f, 0.05f);
  for (uint32_t k = 0; k < 2000; ++k) {
    e.add_imu(at_rest(), k * 1000);
    if (k % 10 != 0) continue;
    TdoaMeasurement m;
    for (int i = 0; i < 3; ++i) {
      m.anchor0_m[i] = lps(1)[i];
      m.anchor1_m[i] = lps(4)[i];
    }
    m.id0 = 1;
    m.id1 = 4;
    m.distance_diff_m = (truth - lps(4)).norm() - (truth - lps(1)).norm();
    e.add_tdoa(m, k * 1000);
  }
  EXPECT_EQ(e.anchor_status(1).fused_count, e.status(Source::Tdoa).fused_count);
  EXPECT_EQ(e.anchor_status(4).fused_count, e.status(Source::Tdoa).fused_count);
  EXPECT_EQ(e.anchor_status(0).innovations, 0u);
}

}  // namespace
}  // namespace landloc::est
