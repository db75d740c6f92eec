// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/ekf_core.hpp"

#include <cmath>

#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {
namespace {

// 9×9 products are written as lazyProduct (coefficient-wise loops): Eigen's blocked GEMM path,
// chosen for fixed sizes ≥ 8, references malloc/free even when it never calls them, and the
// Cortex-M4 build rejects any heap symbol.

Eigen::Matrix3f skew(const Eigen::Vector3f& v) {
  Eigen::Matrix3f m;
  m << 0.0f, -v.z(), v.y(), v.z(), 0.0f, -v.x(), -v.y(), v.x(), 0.0f;
  return m;
}

// Rotation by the small angle vector `theta` as a quaternion (exact exponential map).
Eigen::Quaternionf small_rotation(const Eigen::Vector3f& theta) {
  const float angle = theta.norm();
  if (angle < 1e-9f) return Eigen::Quaternionf(1.0f, 0.5f * theta.x(), 0.5f * theta.y(), 0.5f * theta.z()).normalized();
  const Eigen::Vector3f axis = theta / angle;
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis));
}

constexpr float kMaxPositionM = 100.0f;  // state bounds, as the Crazyflie's
constexpr float kMaxVelocityMps = 10.0f;

}  // namespace

template <int N>
void EkfT<N>::reset(const Eigen::Vector3f& position, float yaw_rad, const Eigen::Vector3f& position_std_m) {
  x_ = NavState{};
  for (int k = 0; k < kExtraStorage; ++k) {
    extra_[k] = 0.0f;
    extra_rw_[k] = 0.0f;
    extra_on_[k] = false;
  }
  x_.position = position;
  x_.attitude = Eigen::Quaternionf(Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()));
  initial_attitude_ = x_.attitude;
  P_.setZero();
  for (int i = 0; i < 3; ++i) {
    P_(kPx + i, kPx + i) = position_std_m[i] * position_std_m[i];
    P_(kVx + i, kVx + i) = 0.01f * 0.01f;
    P_(kDx + i, kDx + i) = 0.01f * 0.01f;
  }
}

template <int N>
void EkfT<N>::enable_extra(int index, float mean, float std, float random_walk_per_sqrt_s) {
  if (index < kStateDim || index >= N) return;
  const int k = index - kStateDim;
  extra_[k] = mean;
  extra_rw_[k] = random_walk_per_sqrt_s;
  extra_on_[k] = true;
  P_(index, index) = std * std;
}

template <int N>
void EkfT<N>::predict(const ImuAverage& imu, float dt_s, bool flying) {
  if (!(dt_s > 0.0f) || dt_s > 1.0f) return;  // no time passed, or a gap: nothing sane to do
  const Eigen::Matrix3f R = rotation();
  const Eigen::Vector3f& w = imu.gyro_rad_s;
  Eigen::Vector3f f = imu.accel_mps2;
  if constexpr (kExtra >= 3) {
    for (int i = 0; i < 3; ++i) {
      if (extra_on_[i]) f[i] -= extra_[i];  // the accelerometer reads specific force + bias
    }
  }
  const Eigen::Vector3f v = x_.velocity;
  const Eigen::Vector3f drag(motion_.drag_per_s[0], motion_.drag_per_s[1], motion_.drag_per_s[2]);
  if (flying) {
    f.head<2>().setZero();  // thrust-axis model
    // The stock drag term: −b ⊙ (v − ω × c), taken as a specific force along the body axes.
    const Eigen::Vector3f c(motion_.centre_of_pressure_m[0], motion_.centre_of_pressure_m[1],
                            motion_.centre_of_pressure_m[2]);
    f -= drag.cwiseProduct(v - w.cross(c));
  }
  const Eigen::Vector3f g_body = R.transpose() * Eigen::Vector3f(0.0f, 0.0f, -kGravityMps2);

  // Linearised error dynamics, F = I + A·dt:
  //   ṗ = R v           → ∂/∂v = R,       ∂/∂δ = −R [v]×
  //   v̇ = f + Rᵀg − ω×v → ∂/∂v = −[ω]× (− diag(b) flying), ∂/∂δ = [Rᵀg]×
  //   δ̇ = −ω×δ          → ∂/∂δ = −[ω]×
  //   v̇ = … − b_a        → ∂/∂b_a = −I (only the z column in the thrust-axis model)
  Matrix F = Matrix::Identity();
  F.template block<3, 3>(kPx, kVx) = R * dt_s;
  F.template block<3, 3>(kPx, kDx) = -R * skew(v) * dt_s;
  F.template block<3, 3>(kVx, kVx) += -skew(w) * dt_s;
  if (flying) {
    for (int i = 0; i < 3; ++i) F(kVx + i, kVx + i) -= drag[i] * dt_s;
  }
  F.template block<3, 3>(kVx, kDx) = skew(g_body) * dt_s;
  F.template block<3, 3>(kDx, kDx) += -skew(w) * dt_s;
  if constexpr (kExtra >= 3) {
    for (int i = 0; i < 3; ++i) {
      if (extra_on_[i] && !(flying && i < 2)) F(kVx + i, kBax + i) = -dt_s;
    }
  }
  if constexpr (N == kStateDim) {
    P_ = F.lazyProduct(P_).eval().lazyProduct(F.transpose());
  } else {
    // Only the nine nav rows of F differ from I: the extra-extra block is unchanged, so form
    // A = F_nav·P (9×N) and P⁺_nav,nav = A·F_navᵀ, P⁺_nav,extra = A_extra (a third of the dense cost).
    const Eigen::Matrix<float, kStateDim, N> Fn = F.template topRows<kStateDim>();
    const Eigen::Matrix<float, kStateDim, N> A = Fn.lazyProduct(P_);
    P_.template topLeftCorner<kStateDim, kStateDim>() = A.lazyProduct(Fn.transpose());
    P_.template topRightCorner<kStateDim, kExtra>() = A.template rightCols<kExtra>();
    P_.template bottomLeftCorner<kExtra, kStateDim>() = A.template rightCols<kExtra>().transpose();
  }

  // Mean propagation.
  const Eigen::Vector3f a_body = f + g_body - w.cross(v);
  x_.position += R * (v * dt_s + 0.5f * a_body * dt_s * dt_s);
  x_.velocity += a_body * dt_s;
  x_.attitude = (x_.attitude * small_rotation(w * dt_s)).normalized();
  if (!flying && motion_.ground_attitude_reversion > 0.0f) {
    // Ground model: pull towards the reset attitude (q and −q are one rotation: take the near one).
    const float r = motion_.ground_attitude_reversion;
    Eigen::Vector4f q0 = initial_attitude_.coeffs();
    if (q0.dot(x_.attitude.coeffs()) < 0.0f) q0 = -q0;
    x_.attitude.coeffs() = ((1.0f - r) * x_.attitude.coeffs() + r * q0).normalized();
  }

  // Process noise: white acceleration noise n (body) over dt moves the velocity by n·dt and the
  // position by R·n·dt²/2, so Q_vv = dt²·Σ, Q_pv = R·dt³/2·Σ, Q_pp = R·dt⁴/4·Σ·Rᵀ (the
  // Crazyflie keeps only the diagonal); gyro noise drives the attitude error.
  const Eigen::Vector3f sigma2(noise_.accel_xy_mps2 * noise_.accel_xy_mps2, noise_.accel_xy_mps2 * noise_.accel_xy_mps2,
                               noise_.accel_z_mps2 * noise_.accel_z_mps2);
  const Eigen::Matrix3f Sigma = sigma2.asDiagonal();
  const float dt2 = dt_s * dt_s;
  const Eigen::Matrix3f Qpv = R * Sigma * (0.5f * dt2 * dt_s);
  P_.template block<3, 3>(kPx, kPx) += R * Sigma * R.transpose() * (0.25f * dt2 * dt2);
  P_.template block<3, 3>(kPx, kVx) += Qpv;
  P_.template block<3, 3>(kVx, kPx) += Qpv.transpose();
  P_.template block<3, 3>(kVx, kVx) += Sigma * dt2;
  const float att = noise_.gyro_rad_s * dt_s;
  for (int i = kDx; i <= kDz; ++i) P_(i, i) += att * att;
  if constexpr (kExtra > 0) {
    for (int k = 0; k < kExtra; ++k) {
      if (extra_on_[k]) P_(kStateDim + k, kStateDim + k) += extra_rw_[k] * extra_rw_[k] * dt_s;  // random walk
    }
  }

  for (int i = 0; i < 3; ++i) {
    x_.position[i] = std::fmax(-kMaxPositionM, std::fmin(kMaxPositionM, x_.position[i]));
    x_.velocity[i] = std::fmax(-kMaxVelocityMps, std::fmin(kMaxVelocityMps, x_.velocity[i]));
  }
  bound_covariance();
}

template <int N>
FuseResult EkfT<N>::fuse(const ScalarMeasurement& m, float gate, SourceStatus* status, uint32_t now_us) {
  if constexpr (N == kStateDim) {
    return fuse(m, m.H, gate, status, now_us);
  } else {
    Row H = Row::Zero();
    H.template head<kStateDim>() = m.H;
    return fuse(m, H, gate, status, now_us);
  }
}

template <int N>
FuseResult EkfT<N>::fuse(const ScalarMeasurement& m, const Row& H, float gate, SourceStatus* status, uint32_t now_us) {
  SourceStatus scratch;
  SourceStatus& s = status != nullptr ? *status : scratch;
  s.fused = false;
  if (!m.valid || !(m.variance > 0.0f) || !std::isfinite(m.observation) || !std::isfinite(m.predicted)) {
    ++s.invalid_count;
    return FuseResult::Invalid;
  }
  const Vector PHt = P_.lazyProduct(H.transpose());
  const float S = H.dot(PHt.transpose()) + m.variance;
  const float y = m.observation - m.predicted;
  s.observation = m.observation;
  s.innovation = y;
  s.innovation_variance = S;
  s.test_ratio = gate > 0.0f ? y * y / (S * gate) : 0.0f;
  if (!(S > 0.0f) || s.test_ratio > 1.0f) {
    ++s.rejected_count;
    return FuseResult::Rejected;
  }
  const Vector K = PHt / S;
  const Vector dx = K * y;
  x_.position += dx.template segment<3>(kPx);
  x_.velocity += dx.template segment<3>(kVx);
  x_.attitude_error += dx.template segment<3>(kDx);
  if constexpr (kExtra > 0) {
    for (int k = 0; k < kExtra; ++k) {
      if (extra_on_[k]) extra_[k] += dx[kStateDim + k];
    }
  }
  // Joseph form: P = (I − K H) P (I − K H)ᵀ + K R Kᵀ, symmetric and positive by construction.
  if constexpr (N == kStateDim) {
    const Matrix IKH = Matrix::Identity() - K * H;
    P_ = IKH.lazyProduct(P_).eval().lazyProduct(IKH.transpose()) + (K * m.variance).lazyProduct(K.transpose());
  } else {
    // The same Joseph form expanded for a scalar update (b = P Hᵀ, S = H b + R):
    // P − K bᵀ − b Kᵀ + S K Kᵀ, O(N²) instead of two dense N³ products.
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) P_(i, j) += -K[i] * PHt[j] - PHt[i] * K[j] + S * K[i] * K[j];
    }
  }
  reset_attitude_error();
  bound_covariance();
  s.fused = true;
  ++s.fused_count;
  s.last_fused_us = now_us;
  return FuseResult::Fused;
}

template <int N>
void EkfT<N>::inflate_position(float std_m) {
  const float v = std_m * std_m;
  for (int i = kPx; i <= kPz; ++i) {
    if (P_(i, i) < v) P_(i, i) = v;
  }
}

template <int N>
void EkfT<N>::reset_attitude_error() {
  const Eigen::Vector3f d = x_.attitude_error;
  if (d.squaredNorm() < 1e-20f) return;
  // Move the error into the reference quaternion; rotate the covariance with it
  // (G = I − [δ/2]× on the attitude block, Mueller et al. 2016).
  x_.attitude = (x_.attitude * small_rotation(d)).normalized();
  Matrix G = Matrix::Identity();
  G.template block<3, 3>(kDx, kDx) -= 0.5f * skew(d);
  if constexpr (N == kStateDim) {
    P_ = G.lazyProduct(P_).eval().lazyProduct(G.transpose());
  } else {
    // G differs from I only in the attitude block: rotate those three rows, then those columns.
    const Eigen::Matrix3f Ga = G.template block<3, 3>(kDx, kDx);
    const Eigen::Matrix<float, 3, N> rows = Ga.lazyProduct(P_.template middleRows<3>(kDx));
    P_.template middleRows<3>(kDx) = rows;
    const Eigen::Matrix<float, N, 3> cols = P_.template middleCols<3>(kDx).lazyProduct(Ga.transpose());
    P_.template middleCols<3>(kDx) = cols;
  }
  x_.attitude_error.setZero();
}

template <int N>
void EkfT<N>::bound_covariance() {
  const Matrix sym = 0.5f * (P_ + P_.transpose());
  P_ = sym;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      float& p = P_(i, j);
      if constexpr (kExtra > 0) {
        // A switched-off extra state keeps exactly zero covariance (no floor on its variance).
        if ((i >= kStateDim && !extra_on_[i - kStateDim]) || (j >= kStateDim && !extra_on_[j - kStateDim])) {
          p = 0.0f;
          continue;
        }
      }
      if (!std::isfinite(p)) p = (i == j) ? noise_.max_variance : 0.0f;
      if (i == j) {
        p = std::fmax(noise_.min_variance, std::fmin(noise_.max_variance, p));
      } else {
        p = std::fmax(-noise_.max_variance, std::fmin(noise_.max_variance, p));
      }
    }
  }
}

template class EkfT<kStateDim>;
template class EkfT<kAugmentedStateDim>;

}  // namespace landloc::est
