// SPDX-License-Identifier: MIT
// The filter's covariance steps (sparse H, in-place F P Fᵀ, symmetric updates, states that are
// off left out) against a straightforward dense implementation of the same equations, written
// here as the textbook states them: F P Fᵀ + Q with the whole 20 × 20 F, the Joseph form
// (I − K H) P (I − K H)ᵀ + K R Kᵀ with the whole row H, G P Gᵀ for the attitude reset. Every step
// of a flight with and without the bias states agrees within float tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/estimation/ekf/ekf_core.hpp"
#include "core/estimation/ekf/mm_bias.hpp"
#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tdoa.hpp"
#include "core/estimation/ekf/mm_tof.hpp"

namespace landloc::est {
namespace {

using Dense = Eigen::Matrix<double, kMaxStateDim, kMaxStateDim>;
using DenseRow = Eigen::Matrix<double, 1, kMaxStateDim>;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The reference: P indexed by state (StateIndex / ExtraStateIndex), rows of states that are off
// kept at zero.
struct Reference {
  Dense P = Dense::Zero();
  bool on[kMaxStateDim] = {};
  double rw[kMaxStateDim] = {};
  EkfNoise noise;
  MotionModel motion;

  void bound() {
    P = (0.5 * (P + P.transpose())).eval();
    for (int i = 0; i < kMaxStateDim; ++i) {
      for (int j = 0; j < kMaxStateDim; ++j) {
        if (!on[i] || !on[j]) {
          P(i, j) = 0;
          continue;
        }
        P(i, j) = i == j ? std::clamp(P(i, j), double(noise.min_variance), double(noise.max_variance))
                         : std::clamp(P(i, j), -double(noise.max_variance), double(noise.max_variance));
      }
    }
  }

  // x: the filter's state before the step.
  void predict(const Ekf& f, const ImuAverage& imu, double dt, bool flying) {
    const Eigen::Matrix3d R = f.state().attitude.toRotationMatrix().cast<double>();
    const Eigen::Vector3d v = f.state().velocity.cast<double>(), w = imu.gyro_rad_s.cast<double>();
    const Eigen::Vector3d g_body = R.transpose() * Eigen::Vector3d(0, 0, -kGravityMps2);
    Dense F = Dense::Identity();
    F.block<3, 3>(kPx, kVx) = R * dt;
    F.block<3, 3>(kPx, kDx) = -R * skew(v) * dt;
    F.block<3, 3>(kVx, kVx) -= skew(w) * dt;
    if (flying) {
      for (int i = 0; i < 3; ++i) F(kVx + i, kVx + i) -= motion.drag_per_s[i] * dt;
    }
    F.block<3, 3>(kVx, kDx) = skew(g_body) * dt;
    F.block<3, 3>(kDx, kDx) -= skew(w) * dt;
    for (int i = 0; i < 3; ++i) {
      if (on[kBax + i] && !(flying && i < 2)) F(kVx + i, kBax + i) = -dt;
    }
    P = F * P * F.transpose();
    const Eigen::Vector3d s2(noise.accel_xy_mps2 * noise.accel_xy_mps2, noise.accel_xy_mps2 * noise.accel_xy_mps2,
                             noise.accel_z_mps2 * noise.accel_z_mps2);
    const Eigen::Matrix3d S = s2.asDiagonal();
    P.block<3, 3>(kPx, kPx) += R * S * R.transpose() * (dt * dt * dt * dt / 4);
    P.block<3, 3>(kPx, kVx) += R * S * (dt * dt * dt / 2);
    P.block<3, 3>(kVx, kPx) += (R * S * (dt * dt * dt / 2)).transpose();
    P.block<3, 3>(kVx, kVx) += S * dt * dt;
    for (int i = kDx; i <= kDz; ++i) P(i, i) += std::pow(double(noise.gyro_rad_s) * dt, 2);
    for (int i = kStateDim; i < kMaxStateDim; ++i) P(i, i) += on[i] ? rw[i] * rw[i] * dt : 0.0;
    bound();
  }

  // Returns the state correction K·y (by state); `gate` as Ekf::fuse, no Huber here.
  DenseRow fuse(const ScalarMeasurement& m, double gate, bool* fused) {
    DenseRow H = DenseRow::Zero();
    for (int i = 0; i < kStateDim; ++i) H(i) = m.H(i);
    for (const ExtraTerm& t : m.extra) {
      if (t.index >= 0 && on[t.index]) H(t.index) += t.h;
    }
    const double S = (H * P * H.transpose())(0, 0) + m.variance;
    const double y = double(m.observation) - double(m.predicted);
    *fused = !(gate > 0 && y * y > gate * S);
    if (!*fused) return DenseRow::Zero();
    const Eigen::Matrix<double, kMaxStateDim, 1> K = P * H.transpose() / S;
    const Dense IKH = Dense::Identity() - K * H;
    P = IKH * P * IKH.transpose() + K * m.variance * K.transpose();
    return (K * y).transpose();
  }

  void reset_attitude(const Eigen::Vector3d& d) {
    Dense G = Dense::Identity();
    G.block<3, 3>(kDx, kDx) -= 0.5 * skew(d);
    P = G * P * G.transpose();
    bound();
  }

  void expect_equal(const Ekf& f, const char* step, int k) const {
    double worst = 0;
    for (int i = 0; i < kMaxStateDim; ++i) {
      for (int j = 0; j < kMaxStateDim; ++j) {
        const double scale = std::sqrt(std::abs(P(i, i) * P(j, j))) + 1e-9;
        worst = std::max(worst, std::abs(double(f.covariance(i, j)) - P(i, j)) / scale);
      }
    }
    // Float against double over one step from the same P: relative to the states' σ.
    EXPECT_LT(worst, 2e-4) << step << " at step " << k;
  }
};

void fly_and_compare(bool with_biases, bool flying) {
  MotionModel motion;
  motion.drag_per_s[0] = 0.2f;  // a non-zero drag, so its column is checked too
  motion.drag_per_s[1] = 0.3f;
  Ekf f(EkfNoise{}, motion);
  Reference ref;
  ref.motion = motion;
  f.reset({0.5f, 0.2f, 0.8f}, 0.4f, {0.3f, 0.3f, 0.05f});
  if (with_biases) {
    // Switched on in an order that is not the index order, with one anchor's bias left off.
    f.enable_extra(kRangeBias0 + 2, -0.2f, 0.1f, 0.001f);
    for (int i = 0; i < 3; ++i) f.enable_extra(kBax + i, 0.0f, 0.2f, 0.002f);
    for (int k = 0; k < kMaxBiasAnchors; ++k) {
      if (k != 5) f.enable_extra(kRangeBias0 + k, -0.2f, 0.1f, 0.001f);
    }
  }
  for (int i = 0; i < kMaxStateDim; ++i) {
    ref.on[i] = i < kStateDim || f.extra_enabled(i);
    ref.rw[i] = i >= kRangeBias0 ? 0.001 : (i >= kBax ? 0.002 : 0.0);
    for (int j = 0; j < kMaxStateDim; ++j) ref.P(i, j) = f.covariance(i, j);
  }
  ASSERT_EQ(f.dimension(), with_biases ? kMaxStateDim - 1 : kStateDim);
  const Eigen::Vector3f anchors[4] = {{-3.0f, -4.0f, 0.2f}, {4.1f, -4.3f, 3.2f}, {4.1f, 3.9f, 3.1f}, {-3.2f, 3.3f, 0.2f}};
  ImuAverage imu;
  imu.accel_mps2 = {0.3f, -0.2f, 9.9f};
  imu.gyro_rad_s = {0.05f, -0.03f, 0.2f};
  for (int k = 0; k < 60; ++k) {
    ref.predict(f, imu, 0.01, flying);
    f.predict(imu, 0.01f, flying);
    ref.expect_equal(f, "predict", k);
    ScalarMeasurement m;
    switch (k % 4) {
      case 0: {
        RangeMeasurement r;
        for (int a = 0; a < 3; ++a) r.anchor_m[a] = anchors[k / 4 % 4][a];
        r.distance_m = (f.state().position - anchors[k / 4 % 4]).norm() + 0.05f;
        r.anchor_id = static_cast<uint8_t>(k / 4 % 4);
        m = with_range_bias(range_model(f.state(), r), f, r.anchor_id, -1);
        break;
      }
      case 1: {
        FlowMeasurement fl;
        fl.dpixel_x = 0.4f;
        fl.dpixel_y = -0.3f;
        m = flow_model(f.state(), fl, imu.gyro_rad_s, k / 4 % 2);
        break;
      }
      case 2: {
        TofMeasurement t;
        t.distance_m = f.state().position.z() + 0.02f;
        m = tof_model(f.state(), t);
        break;
      }
      case 3: {
        TdoaMeasurement t;
        for (int a = 0; a < 3; ++a) {
          t.anchor0_m[a] = anchors[0][a];
          t.anchor1_m[a] = anchors[2][a];
        }
        t.id0 = 0;
        t.id1 = 2;
        t.distance_diff_m = 0.3f;
        m = with_range_bias(tdoa_model(f.state(), t), f, t.id1, t.id0);
        break;
      }
    }
    ASSERT_TRUE(m.valid);
    const NavState before = f.state();
    const Eigen::Vector3f extra_before(f.extra(kBax), f.extra(kRangeBias0), f.extra(kRangeBias0 + 2));
    bool fused = false;
    const DenseRow dx = ref.fuse(m, 100.0, &fused);
    const bool filter_fused = f.fuse(m, 100.0f, nullptr, 0) == FuseResult::Fused;
    ASSERT_EQ(filter_fused, fused) << k;
    if (!fused) continue;
    // The correction: position and velocity directly, the attitude through the reset, biases.
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(f.state().position[i] - before.position[i], dx(kPx + i), 1e-5) << k;
      EXPECT_NEAR(f.state().velocity[i] - before.velocity[i], dx(kVx + i), 1e-5) << k;
    }
    const Eigen::Vector3d d = dx.segment<3>(kDx).transpose();
    const Eigen::Quaternionf expected_q =
        (before.attitude * Eigen::Quaternionf(Eigen::AngleAxisf(float(d.norm()), d.cast<float>().normalized())));
    if (d.norm() > 1e-7) {
      EXPECT_LT(f.state().attitude.angularDistance(expected_q), 1e-5f) << k;
    }
    if (with_biases) {
      EXPECT_NEAR(f.extra(kBax) - extra_before[0], dx(kBax), 1e-5) << k;
      EXPECT_NEAR(f.extra(kRangeBias0) - extra_before[1], dx(kRangeBias0), 1e-5) << k;
      EXPECT_NEAR(f.extra(kRangeBias0 + 2) - extra_before[2], dx(kRangeBias0 + 2), 1e-5) << k;
    }
    ref.reset_attitude(d);
    ref.expect_equal(f, "update", k);
  }
}

TEST(EkfReference, NineStatesOnTheGround) { fly_and_compare(false, false); }
TEST(EkfReference, NineStatesFlying) { fly_and_compare(false, true); }
TEST(EkfReference, WithTheBiasStatesOnTheGround) { fly_and_compare(true, false); }
TEST(EkfReference, WithTheBiasStatesFlying) { fly_and_compare(true, true); }

// Huber as an option of fuse(): beyond k·√S the step is the one of an innovation of k·√S.
TEST(EkfReference, HuberPullsLinearlyBeyondK) {
  Ekf a, b;
  a.reset({0, 0, 1}, 0.0f, {0.3f, 0.3f, 0.3f});
  b = a;
  ScalarMeasurement m;
  m.H(kPx) = 1.0f;
  m.predicted = 0.0f;
  m.variance = 0.09f;
  m.valid = true;
  const float S = 0.09f + 0.09f, k = 1.5f;
  m.observation = 10.0f * std::sqrt(S);  // 10σ of the innovation
  SourceStatus st;
  ASSERT_EQ(a.fuse(m, 0.0f, &st, 0, k), FuseResult::Fused);
  EXPECT_NEAR(st.test_ratio, 0.0f, 1e-9f);  // no gate
  // The weighted update: S → S·|y|/(k√S), step = P Hᵀ / S' · y = 0.09 · k√S / S.
  EXPECT_NEAR(a.state().position.x(), 0.09f * k * std::sqrt(S) / S, 1e-4f);
  // Within k·√S: the plain update.
  m.observation = 0.5f * std::sqrt(S);
  ASSERT_EQ(b.fuse(m, 0.0f, nullptr, 0, k), FuseResult::Fused);
  EXPECT_NEAR(b.state().position.x(), 0.09f * m.observation / S, 1e-5f);
  // The gate still judges the raw innovation.
  Ekf c;
  c.reset({0, 0, 1}, 0.0f, {0.3f, 0.3f, 0.3f});
  m.observation = 10.0f * std::sqrt(S);
  EXPECT_EQ(c.fuse(m, 16.0f, nullptr, 0, k), FuseResult::Rejected);
}

}  // namespace
}  // namespace landloc::est
