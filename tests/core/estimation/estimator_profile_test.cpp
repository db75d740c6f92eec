// SPDX-License-Identifier: MIT
// The named estimator profiles (estimator_profile.hpp) and the stock deck drivers' outlier rules
// they switch on (twr_outlier_filter, tdoa_outlier_filter).
#include "core/estimation/ekf/estimator_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace landloc::est {
namespace {

TEST(EstimatorProfile, NamesRoundTripAndUnknownNamesAreRefused) {
  for (int i = 0; i < kEstimatorProfileCount; ++i) {
    const auto p = static_cast<EstimatorProfile>(i);
    EstimatorProfile back = EstimatorProfile::Landloc;
    ASSERT_TRUE(parse_estimator_profile(to_string(p), &back)) << to_string(p);
    EXPECT_EQ(back, p);
  }
  EstimatorProfile out = EstimatorProfile::CrazyflieStock;
  EXPECT_FALSE(parse_estimator_profile("crazyflie", &out));
  EXPECT_FALSE(parse_estimator_profile("", &out));
  EXPECT_FALSE(parse_estimator_profile(nullptr, &out));
  EXPECT_EQ(out, EstimatorProfile::CrazyflieStock);  // untouched
}

TEST(EstimatorProfile, LandlocIsTheDefaultConfiguration) {
  const EstimatorSettings s = make_estimator_settings(EstimatorProfile::Landloc);
  const EstimatorConfig d{};
  EXPECT_EQ(s.estimator.predict_before_update, d.predict_before_update);
  EXPECT_EQ(s.estimator.range_gate, d.range_gate);
  EXPECT_EQ(s.estimator.noise.process_noise_step_s, 0.0f);
  EXPECT_FALSE(s.estimator.twr_outlier_history);
  EXPECT_EQ(s.measurements.range_std_m, 0.0f);  // the caller's own σ's
  EXPECT_LT(s.measurements.tdoa_min_tof_height_m, 0.0f);
}

TEST(EstimatorProfile, StockProfilesCarryTheFirmwareValues) {
  for (auto p : {EstimatorProfile::CrazyflieStock, EstimatorProfile::CrazyflieGeneralPurpose}) {
    const EstimatorSettings s = make_estimator_settings(p);
    const bool gp = p == EstimatorProfile::CrazyflieGeneralPurpose;
    EXPECT_EQ(s.profile, p);
    EXPECT_FALSE(s.estimator.predict_before_update);
    EXPECT_EQ(s.estimator.use_flying_model, !gp);
    EXPECT_FLOAT_EQ(s.estimator.noise.accel_xy_mps2, 0.5f);
    EXPECT_FLOAT_EQ(s.estimator.noise.accel_z_mps2, gp ? 0.5f : 1.0f);
    EXPECT_FLOAT_EQ(s.estimator.noise.gyro_rad_s, 0.1f);
    EXPECT_FLOAT_EQ(s.estimator.noise.process_noise_step_s, 0.001f);
    EXPECT_EQ(s.estimator.range_gate, 0.0f);
    EXPECT_EQ(s.estimator.tdoa_gate, 0.0f);
    EXPECT_EQ(s.estimator.tdoa_huber_k, 0.0f);
    EXPECT_EQ(s.estimator.range_reset_window, 0u);
    EXPECT_EQ(s.estimator.range_huber_k, 0.0f);
    EXPECT_FALSE(s.estimator.range_curvature_noise);
    EXPECT_TRUE(s.estimator.twr_outlier_history);
    EXPECT_TRUE(s.estimator.tdoa_outlier_integrator);
    EXPECT_FLOAT_EQ(s.measurements.range_std_m, 0.25f);
    EXPECT_FLOAT_EQ(s.measurements.tdoa_std_m, 0.15f);
    EXPECT_FLOAT_EQ(s.measurements.flow_std_px, 0.2f);
    EXPECT_EQ(s.measurements.tdoa_min_tof_height_m, 0.0f);
  }
  // The ToF law: 2.5 mm near, 0.2 m at 4 m (the zranger2 driver's two points).
  EXPECT_NEAR(stock_tof_std_m(0.0f), 0.0025f, 1e-5f);
  EXPECT_NEAR(stock_tof_std_m(4.0f), 0.2f, 0.005f);
}

TEST(EstimatorProfile, StockProcessNoiseIsAddedPerMillisecond) {
  // The same prediction with and without noise: the difference is Q alone (added after F P Fᵀ).
  EkfNoise n, silent;
  n.process_noise_step_s = silent.process_noise_step_s = 0.001f;
  silent.accel_xy_mps2 = silent.accel_z_mps2 = silent.gyro_rad_s = 0.0f;
  Ekf a(n), b(silent);
  ImuAverage imu;
  imu.accel_mps2 = Eigen::Vector3f(0, 0, kGravityMps2);
  for (Ekf* e : {&a, &b}) {
    e->reset(Eigen::Vector3f::Zero(), 0.0f, Eigen::Vector3f::Constant(1.0f));
    e->predict(imu, 0.01f, true);
  }
  // Ten 1 ms loops of (σ·1 ms)²: 10 · (0.5e-3)², 10 · (1e-3)², 10 · (0.1e-3)²; position (σ·1 ms²)².
  EXPECT_NEAR(a.covariance(kVx, kVx) - b.covariance(kVx, kVx), 2.5e-6f, 1e-8f);
  EXPECT_NEAR(a.covariance(kVz, kVz) - b.covariance(kVz, kVz), 1e-5f, 1e-8f);
  EXPECT_NEAR(a.covariance(kDz, kDz) - b.covariance(kDz, kDz), 1e-7f, 1e-9f);
  EXPECT_NEAR(a.covariance(kPx, kPx) - b.covariance(kPx, kPx), 10.0f * 0.25f * 1e-12f, 1e-9f);
  EXPECT_EQ(a.covariance(kPx, kVx), b.covariance(kPx, kVx));  // diagonal only: no cross terms
}

TEST(TwrOutlierFilter, HistoryFillsThenFourSigmaRuleApplies) {
  TwrOutlierFilter f;
  // A fresh history is zeros: the first ranges lie far from its mean and are dropped.
  EXPECT_FALSE(f.accept(2, 5.0f));
  int accepted = 0;
  float d = 5.0f;
  for (int i = 0; i < 64; ++i) {
    d = 5.0f + 0.05f * static_cast<float>((i * 7) % 5 - 2);  // ±0.1 m around 5 m
    if (f.accept(2, d)) ++accepted;
  }
  EXPECT_GT(accepted, 30);  // once the history holds the anchor's ranges, they pass
  EXPECT_TRUE(f.accept(2, 5.05f));
  EXPECT_FALSE(f.accept(2, 6.0f));  // 1 m off with σ ≈ 0.07 m
  EXPECT_FALSE(f.accept(3, 5.0f));  // another anchor has its own (empty) history
  EXPECT_TRUE(f.accept(9, 100.0f));  // no history beyond the Loco deck's ids 0–7
  f.reset();
  EXPECT_FALSE(f.accept(2, 5.0f));
}

TdoaMeasurement tdoa(float diff) {
  TdoaMeasurement m;
  m.anchor1_m[0] = 4.0f;  // 4 m baseline
  m.distance_diff_m = diff;
  m.std_m = 0.15f;
  return m;
}

TEST(TdoaOutlierFilter, OpenPassesAllClosesOnGoodSamplesReopensOnBadOnes) {
  TdoaOutlierFilter f;
  uint32_t t = 1000;
  EXPECT_FALSE(f.accept(tdoa(4.5f), 0.0f, t));  // longer than the baseline: impossible
  EXPECT_TRUE(f.open());
  EXPECT_TRUE(f.accept(tdoa(1.0f), 2.0f, t += 10));  // open: anything passes
  for (int i = 0; i < 40; ++i) f.accept(tdoa(1.0f), 0.05f, t += 10);  // 400 ms of good samples
  EXPECT_FALSE(f.open());
  EXPECT_TRUE(f.accept(tdoa(1.0f), 0.30f, t += 10));   // < 2.5σ = 0.375 m
  EXPECT_FALSE(f.accept(tdoa(1.0f), 0.40f, t += 10));  // beyond it
  int passed = 0;
  for (int i = 0; i < 40; ++i) passed += f.accept(tdoa(1.0f), 1.0f, t += 10) ? 1 : 0;
  EXPECT_TRUE(f.open());  // the integrator ran down: open again to recover
  EXPECT_GT(passed, 0);
}

}  // namespace
}  // namespace landloc::est
