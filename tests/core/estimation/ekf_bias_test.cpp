// SPDX-License-Identifier: MIT
// The optional bias states (Ekf extra states, BiasStateConfig): their Jacobians against central
// differences, that switched-off states change nothing, and that the estimated biases converge to
// offsets injected into synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/estimation/ekf/estimator.hpp"
#include "core/estimation/ekf/mm_bias.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tdoa.hpp"

namespace landloc::est {
namespace {

NavState sample_state() {
  NavState x;
  x.position = {0.7f, -1.2f, 0.85f};
  x.velocity = {0.6f, -0.4f, 0.1f};
  x.attitude = Eigen::Quaternionf(Eigen::AngleAxisf(0.4f, Eigen::Vector3f(0.2f, -0.3f, 1.0f).normalized()));
  return x;
}

// h over the augmented state: nav part perturbed like ekf_jacobian_test, bias part by value.
void expect_augmented_jacobian(const std::function<ScalarMeasurement(const NavState&)>& model, int id_plus,
                               int id_minus) {
  Ekf f;
  f.set_state(sample_state());
  for (int k = 0; k < kMaxBiasAnchors; ++k) f.enable_extra(kRangeBias0 + k, -0.3f + 0.05f * static_cast<float>(k), 0.1f, 0.0f);
  const ScalarMeasurement a = with_range_bias(model(f.state()), f, id_plus, id_minus);
  ASSERT_TRUE(a.valid);
  // The full row: nine nav entries, then ±1 on the biases of the ids in the measurement.
  const auto row = [&](int i) {
    if (i < kStateDim) return a.H(i);
    float h = 0.0f;
    for (const ExtraTerm& t : a.extra) h += t.index == i ? t.h : 0.0f;
    return h;
  };
  const float e = 1e-3f;
  for (int i = 0; i < kMaxStateDim; ++i) {
    const auto h = [&](float d) {
      Ekf g = f;
      if (i < kStateDim) {
        NavState x = f.state();
        if (i < 3) {
          x.position[i] += d;
        } else if (i < 6) {
          x.velocity[i - 3] += d;
        } else {
          Eigen::Vector3f axis = Eigen::Vector3f::Zero();
          axis[i - 6] = 1.0f;
          x.attitude = (x.attitude * Eigen::Quaternionf(Eigen::AngleAxisf(d, axis))).normalized();
        }
        g.set_state(x);
      } else if (i >= kRangeBias0) {
        g.enable_extra(i, f.extra(i) + d, 0.1f, 0.0f);
      }
      return with_range_bias(model(g.state()), g, id_plus, id_minus).predicted;
    };
    const float numeric = (h(e) - h(-e)) / (2 * e);
    EXPECT_NEAR(row(i), numeric, 2e-3f * std::max(1.0f, std::abs(numeric))) << "state " << i;
  }
}

TEST(EkfBiasJacobian, RangeWithBias) {
  RangeMeasurement r;
  r.anchor_m[0] = -2.0f;
  r.anchor_m[1] = 2.0f;
  r.anchor_m[2] = 0.17f;
  expect_augmented_jacobian([&](const NavState& x) { return range_model(x, r); }, 3, -1);
}

TEST(EkfBiasJacobian, TdoaWithBias) {
  TdoaMeasurement t;
  t.anchor0_m[0] = -3.0f;
  t.anchor0_m[1] = -4.0f;
  t.anchor1_m[0] = 4.1f;
  t.anchor1_m[2] = 3.2f;
  expect_augmented_jacobian([&](const NavState& x) { return tdoa_model(x, t); }, 5, 2);
}

// The accelerometer-bias column of F (∂v⁺/∂b_a = −dt·I, full model; z only, thrust-axis model)
// against a central difference of the mean propagation, and as it shows in P after one step.
TEST(EkfBiasJacobian, AccelBiasInThePrediction) {
  ImuAverage imu;
  imu.gyro_rad_s = {0.2f, -0.1f, 0.3f};
  imu.accel_mps2 = {0.4f, -0.3f, 9.9f};
  const float dt = 0.01f, e = 1e-2f;
  for (bool thrust_only : {false, true}) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto v_after = [&](float b) {
        Ekf f;
        f.set_state(sample_state());
        f.enable_extra(kBax + axis, b, 0.1f, 0.0f);
        f.predict(imu, dt, thrust_only);
        return f.state().velocity;
      };
      const Eigen::Vector3f numeric = (v_after(0.3f + e) - v_after(0.3f - e)) / (2 * e);
      const bool seen = !(thrust_only && axis < 2);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(numeric[i], (i == axis && seen) ? -dt : 0.0f, 2e-4f) << "axis " << axis << " row " << i;
      }
      Ekf f;
      f.set_state(sample_state());
      f.enable_extra(kBax + axis, 0.3f, 0.1f, 0.0f);
      f.predict(imu, dt, thrust_only);
      EXPECT_NEAR(f.covariance(kVx + axis, kBax + axis), seen ? -dt * 0.01f : 0.0f, 1e-7f);
    }
  }
}

// Only the states switched on are in the filter: the range biases of anchors 0…3 on, a range to
// anchor 5 (whose bias is off) moves none of them, and the states that are off keep value and
// covariance 0.
TEST(EkfBias, StatesThatAreOffStayOutOfTheFilter) {
  Ekf f;
  f.reset({0.5f, 0.2f, 0.8f}, 0.3f, {0.1f, 0.1f, 0.1f});
  for (int k = 0; k < 4; ++k) f.enable_extra(kRangeBias0 + k, -0.2f, 0.1f, 0.001f);
  EXPECT_EQ(f.dimension(), kStateDim + 4);
  ImuAverage imu;
  imu.gyro_rad_s = {0.05f, -0.02f, 0.1f};
  imu.accel_mps2 = {0.1f, 0.05f, 9.85f};
  RangeMeasurement r;
  r.anchor_m[0] = 2.0f;
  r.anchor_m[2] = 2.5f;
  for (int k = 0; k < 200; ++k) {
    f.predict(imu, 0.01f);
    r.distance_m = 2.9f + 0.001f * static_cast<float>(k);
    EXPECT_EQ(f.fuse(with_range_bias(range_model(f.state(), r), f, 5, -1), 16.0f, nullptr, 0), FuseResult::Fused);
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(f.extra(kRangeBias0 + k), -0.2f);  // nothing measured it
    for (int j = 0; j < kStateDim; ++j) EXPECT_EQ(f.covariance(kRangeBias0 + k, j), 0.0f);
  }
  for (int i = kRangeBias0 + 4; i < kMaxStateDim; ++i) {
    EXPECT_EQ(f.extra(i), 0.0f);
    for (int j = 0; j < kMaxStateDim; ++j) EXPECT_EQ(f.covariance(i, j), 0.0f);
  }
  for (int i = kBax; i <= kBaz; ++i) EXPECT_FALSE(f.extra_enabled(i));
}

TEST(EkfBias, DefaultConfigurationRunsTheStockFilter) {
  Estimator e;
  EXPECT_FALSE(e.augmented());
  EstimatorConfig c;
  c.bias.range = true;
  EXPECT_TRUE(Estimator(c).augmented());
}

// A drone flying a circle (level, yaw 0) among six LPS-like anchors: TWR ranges carrying a known
// offset per anchor, an accelerometer with a known offset, ToF height. Full-accelerometer model
// with both bias states: the estimates converge to the injected values.
TEST(EkfBias, InjectedOffsetsAreRecovered) {
  const Eigen::Vector3f anchors[6] = {{-3.0f, -4.0f, 0.2f}, {-3.2f, 3.8f, 2.9f}, {4.1f, -4.3f, 3.2f},
                                      {-3.0f, -4.4f, 3.0f}, {4.1f, 3.9f, 3.1f},  {-3.2f, 3.3f, 0.2f}};
  const float range_offset[6] = {-0.25f, -0.30f, -0.15f, -0.40f, -0.20f, -0.35f};
  const Eigen::Vector3f accel_offset(0.15f, -0.10f, 0.20f);
  EstimatorConfig c;
  c.motion.ground_attitude_reversion = 0.0f;  // the plain full-accelerometer model (never flying)
  c.bias.accel = true;
  c.bias.range = true;
  c.bias.range_prior_m = -0.26f;  // a calibrated common offset; the per-anchor rest is estimated
  Estimator e(c);
  const float radius = 1.5f, height = 1.0f, omega = 2.0f * 3.14159265f / 10.0f;
  const auto position = [&](float t) {
    return Eigen::Vector3f(radius * std::cos(omega * t), radius * std::sin(omega * t), height);
  };
  e.reset_known(position(0.0f), 0.0f, 0.05f);
  NavState x0 = e.ekf().state();
  x0.velocity = {0.0f, radius * omega, 0.0f};  // start on the circle: the biases, not a transient
  e.ekf().set_state(x0);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  int next_anchor = 0;
  for (uint32_t t_us = 1000; t_us <= 90000000u; t_us += 1000) {
    const float t = static_cast<float>(t_us) * 1e-6f;
    ImuSample imu;
    const Eigen::Vector3f a = -omega * omega * (position(t) - Eigen::Vector3f(0, 0, height));
    for (int k = 0; k < 3; ++k) imu.accel_mps2[k] = a[k] + (k == 2 ? kGravityMps2 : 0.0f) + accel_offset[k];
    e.add_imu(imu, t_us);
    if (t_us % 12500 == 0) {  // 80 Hz round robin, as log00's TWR
      const int k = next_anchor;
      next_anchor = (next_anchor + 1) % 6;
      RangeMeasurement m;
      for (int i = 0; i < 3; ++i) m.anchor_m[i] = anchors[k][i];
      m.distance_m = (position(t) - anchors[k]).norm() + range_offset[k] + noise(rng);
      m.std_m = 0.05f;
      m.anchor_id = static_cast<uint8_t>(k);
      e.add_range(m, t_us);
    }
    if (t_us % 40000 == 0) {
      TofMeasurement m;
      m.distance_m = height + noise(rng) * 0.1f;
      m.std_m = 0.005f;
      e.add_tof(m, t_us);
    }
  }
  float worst_range = 0.0f;
  for (int k = 0; k < 6; ++k) worst_range = std::fmax(worst_range, std::abs(e.range_bias(k) - range_offset[k]));
  RecordProperty("worst_range_bias_error_m", std::to_string(worst_range));
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(e.range_bias(k), range_offset[k], 0.03f) << "anchor " << k;  // 0.005 m
  // b_z is seen directly (measured error < 1 mm). A horizontal bias trades against roll/pitch
  // (g·tilt looks like a bias when the drone never turns), so b_x, b_y alone are only partly
  // recovered (0.109 / −0.081 for 0.15 / −0.10); what is observable is the specific force they
  // leave in the world frame, R̂·(f − b̂), which must match the truth f − b.
  const Eigen::Vector3f f = Eigen::Vector3f(0.0f, 0.0f, kGravityMps2) + accel_offset;  // level hover reading
  const Eigen::Vector3f world_error = e.state().attitude * (f - e.accel_bias()) - (f - accel_offset);
  RecordProperty("accel_bias", std::to_string(e.accel_bias().x()) + " " + std::to_string(e.accel_bias().y()) + " " +
                                   std::to_string(e.accel_bias().z()));
  RecordProperty("world_specific_force_error_mps2", std::to_string(world_error.norm()));
  EXPECT_NEAR(e.accel_bias().z(), accel_offset.z(), 0.01f);
  EXPECT_LT(world_error.norm(), 0.02f);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(e.accel_bias()[k], accel_offset[k], 0.08f) << "axis " << k;
  EXPECT_LT((e.state().position - position(90.0f)).norm(), 0.1f);
}

// The same circle with TDoA (8 LPS-like anchors, each anchor paired with its next and the one after,
// 200 Hz) carrying a known bias per anchor: a pair A→B sees b_B − b_A, so only the biases about
// their mean are observable; those converge within 3 cm.
TEST(EkfBias, InjectedTdoaAnchorBiasesAreRecoveredAboutTheirMean) {
  const Eigen::Vector3f anchors[8] = {{-3.0f, -4.0f, 0.2f}, {-3.2f, 3.8f, 2.9f}, {3.7f, 3.7f, 0.2f}, {4.1f, -4.3f, 3.2f},
                                      {-3.0f, -4.4f, 3.0f}, {3.9f, -3.8f, 0.2f}, {4.1f, 3.9f, 3.1f},  {-3.2f, 3.3f, 0.2f}};
  const float bias[8] = {0.12f, -0.05f, 0.20f, 0.00f, -0.15f, 0.06f, -0.10f, 0.03f};
  EstimatorConfig c;
  c.motion.ground_attitude_reversion = 0.0f;
  c.bias.range = true;
  Estimator e(c);
  const float radius = 1.5f, height = 1.0f, omega = 2.0f * 3.14159265f / 10.0f;
  const auto position = [&](float t) {
    return Eigen::Vector3f(radius * std::cos(omega * t), radius * std::sin(omega * t), height);
  };
  e.reset_known(position(0.0f), 0.0f, 0.05f);
  NavState x0 = e.ekf().state();
  x0.velocity = {0.0f, radius * omega, 0.0f};
  e.ekf().set_state(x0);
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  int pair = 0;
  for (uint32_t t_us = 1000; t_us <= 90000000u; t_us += 1000) {
    const float t = static_cast<float>(t_us) * 1e-6f;
    ImuSample imu;
    const Eigen::Vector3f a = -omega * omega * (position(t) - Eigen::Vector3f(0, 0, height));
    for (int k = 0; k < 3; ++k) imu.accel_mps2[k] = a[k] + (k == 2 ? kGravityMps2 : 0.0f);
    e.add_imu(imu, t_us);
    if (t_us % 5000 == 0) {
      const int i0 = pair % 8, i1 = (i0 + 1 + pair / 8 % 2) % 8;
      pair = (pair + 1) % 16;
      TdoaMeasurement m;
      for (int i = 0; i < 3; ++i) {
        m.anchor0_m[i] = anchors[i0][i];
        m.anchor1_m[i] = anchors[i1][i];
      }
      m.id0 = static_cast<uint8_t>(i0);
      m.id1 = static_cast<uint8_t>(i1);
      m.distance_diff_m = (position(t) - anchors[i1]).norm() - (position(t) - anchors[i0]).norm() + bias[i1] - bias[i0] + noise(rng);
      m.std_m = 0.05f;
      e.add_tdoa(m, t_us);
    }
    if (t_us % 40000 == 0) {
      TofMeasurement m;
      m.distance_m = height;
      m.std_m = 0.005f;
      e.add_tof(m, t_us);
    }
  }
  float true_mean = 0.0f, est_mean = 0.0f;
  for (int k = 0; k < 8; ++k) {
    true_mean += bias[k] / 8;
    est_mean += e.range_bias(k) / 8;
  }
  float worst = 0.0f;
  for (int k = 0; k < 8; ++k) worst = std::fmax(worst, std::abs((e.range_bias(k) - est_mean) - (bias[k] - true_mean)));
  RecordProperty("worst_tdoa_bias_error_m", std::to_string(worst));
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(e.range_bias(k) - est_mean, bias[k] - true_mean, 0.03f) << "anchor " << k;
  EXPECT_LT((e.state().position - position(90.0f)).norm(), 0.1f);
}

}  // namespace
}  // namespace landloc::est
