// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/ekf_core.hpp"

#include <cmath>

#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {
namespace {

Eigen::Matrix3f skew(const Eigen::Vector3f& v) {
  Eigen::Matrix3f m;
  m << 0.0f, -v.z(), v.y(), v.z(), 0.0f, -v.x(), -v.y(), v.x(), 0.0f;
  return m;
}

// Rotation by the small angle vector `theta` as a quaternion (the exponential map). Below 0.01 rad
// (a 10 ms gyro step, an update's attitude correction) the normalised first-order quaternion
// (1, θ/2) is the same rotation to |θ|³/12 < 1e-7 rad, and needs no sin/cos (library calls on the
// Cortex-M4).
Eigen::Quaternionf small_rotation(const Eigen::Vector3f& theta) {
  const float angle = theta.norm();
  if (angle < 0.01f) return Eigen::Quaternionf(1.0f, 0.5f * theta.x(), 0.5f * theta.y(), 0.5f * theta.z()).normalized();
  const Eigen::Vector3f axis = theta / angle;
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis));
}

constexpr float kMaxPositionM = 100.0f;  // state bounds, as the Crazyflie's
constexpr float kMaxVelocityMps = 10.0f;

// The nav rows of F = I + A·dt, as 3 × 3 blocks (p: position, v: velocity, d: attitude error):
//   p⁺ = p + Fpv v + Fpd d,  v⁺ = Fvv v + Fvd d − dt·b_a (axes in `ba`),  d⁺ = Fdd d.
// Every other row of F is the identity's.
struct Transition {
  float Fpv[3][3], Fpd[3][3], Fvv[3][3], Fvd[3][3], Fdd[3][3];
  int ba[3];  // row in P of the accelerometer-bias state coupled into v̇ (−1: none)
  float dt;
};

// One column (stride kMaxStateDim) or one row (stride 1) of P multiplied by the nav block of F:
// P ← F·P column by column, P ← P·Fᵀ row by row. 45 multiply-adds per column/row.
void apply_transition(float* c, int stride, const Transition& T) {
  float p[3], v[3], d[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = c[(kPx + i) * stride];
    v[i] = c[(kVx + i) * stride];
    d[i] = c[(kDx + i) * stride];
  }
  for (int i = 0; i < 3; ++i) {
    float pi = p[i], vi = 0.0f, di = 0.0f;
    for (int k = 0; k < 3; ++k) {
      pi += T.Fpv[i][k] * v[k] + T.Fpd[i][k] * d[k];
      vi += T.Fvv[i][k] * v[k] + T.Fvd[i][k] * d[k];
      di += T.Fdd[i][k] * d[k];
    }
    if (T.ba[i] >= 0) vi -= T.dt * c[T.ba[i] * stride];
    c[(kPx + i) * stride] = pi;
    c[(kVx + i) * stride] = vi;
    c[(kDx + i) * stride] = di;
  }
}

void skew(const float v[3], float (&m)[3][3]) {
  m[0][0] = 0.0f, m[0][1] = -v[2], m[0][2] = v[1];
  m[1][0] = v[2], m[1][1] = 0.0f, m[1][2] = -v[0];
  m[2][0] = -v[1], m[2][1] = v[0], m[2][2] = 0.0f;
}

// The blocks of F from the attitude R (body → world), body velocity v, gyro ω, gravity in the
// body frame, drag b (flying) and dt; written element by element so that no 3 × 3 temporaries
// pile up on the stack. Kept out of line for the same reason.
__attribute__((noinline)) void make_transition(const Eigen::Matrix3f& R, const Eigen::Vector3f& v,
                                               const Eigen::Vector3f& w, const Eigen::Vector3f& g_body,
                                               const float drag[3], float dt, Transition* T) {
  float sv[3][3], sw[3][3], sg[3][3];
  skew(v.data(), sv);
  skew(w.data(), sw);
  skew(g_body.data(), sg);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const float id = i == k ? 1.0f : 0.0f;
      T->Fpv[i][k] = R(i, k) * dt;
      T->Fpd[i][k] = -(R(i, 0) * sv[0][k] + R(i, 1) * sv[1][k] + R(i, 2) * sv[2][k]) * dt;
      T->Fvv[i][k] = id - sw[i][k] * dt - (i == k ? drag[i] * dt : 0.0f);
      T->Fvd[i][k] = sg[i][k] * dt;
      T->Fdd[i][k] = id - sw[i][k] * dt;
    }
  }
  T->dt = dt;
}

}  // namespace

Ekf::Ekf(const EkfNoise& noise, const MotionModel& motion) : noise_(noise), motion_(motion) {
  reset({0, 0, 0}, 0.0f, {1, 1, 1});
}

void Ekf::reset(const Eigen::Vector3f& position, float yaw_rad, const Eigen::Vector3f& position_std_m) {
  x_ = NavState{};
  n_ = kStateDim;
  for (int k = 0; k < kMaxExtraStates; ++k) {
    extra_[k] = 0.0f;
    extra_rw_[k] = 0.0f;
    pos_[k] = -1;
    slot_[k] = -1;
  }
  x_.position = position;
  x_.attitude = Eigen::Quaternionf(Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()));
  initial_attitude_ = x_.attitude;
  for (int i = 0; i < kStateDim; ++i) {
    for (int j = 0; j < kStateDim; ++j) P_[i][j] = 0.0f;
  }
  for (int i = 0; i < 3; ++i) {
    P_[kPx + i][kPx + i] = position_std_m[i] * position_std_m[i];
    P_[kVx + i][kVx + i] = 0.01f * 0.01f;
    P_[kDx + i][kDx + i] = 0.01f * 0.01f;
  }
}

float Ekf::covariance(int i, int j) const {
  const auto row = [&](int s) -> int {
    if (s >= 0 && s < kStateDim) return s;
    return extra_enabled(s) ? pos_[s - kStateDim] : -1;
  };
  const int a = row(i), b = row(j);
  return a < 0 || b < 0 ? 0.0f : P_[a][b];
}

StateMatrix Ekf::nav_covariance() const {
  StateMatrix m;
  for (int i = 0; i < kStateDim; ++i) {
    for (int j = 0; j < kStateDim; ++j) m(i, j) = P_[i][j];
  }
  return m;
}

Eigen::Matrix3f Ekf::position_covariance() const {
  Eigen::Matrix3f m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = P_[kPx + i][kPx + j];
  }
  return m;
}

void Ekf::enable_extra(int index, float mean, float std, float random_walk_per_sqrt_s) {
  if (index < kStateDim || index >= kMaxStateDim) return;
  const int k = index - kStateDim;
  if (pos_[k] < 0) {
    pos_[k] = static_cast<int8_t>(n_);
    slot_[n_ - kStateDim] = static_cast<int8_t>(k);
    ++n_;
  }
  const int r = pos_[k];
  for (int i = 0; i < n_; ++i) P_[r][i] = P_[i][r] = 0.0f;  // uncorrelated with the rest
  P_[r][r] = std * std;
  extra_[k] = mean;
  extra_rw_[k] = random_walk_per_sqrt_s;
}

void Ekf::predict(const ImuAverage& imu, float dt_s, bool flying) {
  if (!(dt_s > 0.0f) || dt_s > 1.0f) return;  // no time passed, or a gap: nothing sane to do
  const Eigen::Matrix3f R = rotation();
  const Eigen::Vector3f& w = imu.gyro_rad_s;
  Eigen::Vector3f f = imu.accel_mps2;
  int ba[3];
  for (int i = 0; i < 3; ++i) {
    ba[i] = pos_[kBax - kStateDim + i];
    if (ba[i] >= 0) f[i] -= extra_[kBax - kStateDim + i];  // the accelerometer reads specific force + bias
  }
  const Eigen::Vector3f v = x_.velocity;
  if (flying) {
    const Eigen::Vector3f drag(motion_.drag_per_s[0], motion_.drag_per_s[1], motion_.drag_per_s[2]);
    f.head<2>().setZero();  // thrust-axis model: x, y of the specific force (and their bias) unused
    ba[0] = ba[1] = -1;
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
  {
    Transition T;
    const float no_drag[3] = {0.0f, 0.0f, 0.0f};
    make_transition(R, v, w, g_body, flying ? motion_.drag_per_s : no_drag, dt_s, &T);
    for (int i = 0; i < 3; ++i) T.ba[i] = ba[i];
    // P ← F P Fᵀ in place: columns through F (nav rows only: the others are the identity's),
    // then rows through Fᵀ.
    for (int j = 0; j < n_; ++j) apply_transition(&P_[0][j], kMaxStateDim, T);
    for (int i = 0; i < n_; ++i) apply_transition(&P_[i][0], 1, T);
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

  add_process_noise(R, dt_s);

  const auto clamp = [](float x, float m) { return x > m ? m : (x < -m ? -m : x); };
  for (int i = 0; i < 3; ++i) {
    x_.position[i] = clamp(x_.position[i], kMaxPositionM);
    x_.velocity[i] = clamp(x_.velocity[i], kMaxVelocityMps);
  }
  bound_covariance();
}

void Ekf::add_process_noise(const Eigen::Matrix3f& R, float dt_s) {
  // White acceleration noise n (body) over dt moves the velocity by n·dt and the position by
  // R·n·dt²/2, so Q_vv = dt²·Σ, Q_pv = R·dt³/2·Σ, Q_pp = R·dt⁴/4·Σ·Rᵀ (the Crazyflie keeps only
  // the diagonal); gyro noise drives the attitude error; the extra states walk.
  const float sxy = noise_.accel_xy_mps2 * noise_.accel_xy_mps2, sz = noise_.accel_z_mps2 * noise_.accel_z_mps2;
  const float sigma2[3] = {sxy, sxy, sz};
  if (noise_.process_noise_step_s > 0.0f) {
    const float tau = noise_.process_noise_step_s, steps = dt_s / tau, t2 = tau * tau;
    for (int i = 0; i < 3; ++i) {
      P_[kPx + i][kPx + i] += steps * sigma2[i] * t2 * t2;
      P_[kVx + i][kVx + i] += steps * sigma2[i] * t2;
    }
    const float g = noise_.gyro_rad_s * tau;
    for (int i = kDx; i <= kDz; ++i) P_[i][i] += steps * g * g;
    for (int r = kStateDim; r < n_; ++r) {
      const float rw = extra_rw_[slot_[r - kStateDim]];
      P_[r][r] += rw * rw * dt_s;
    }
    return;
  }
  const float dt2 = dt_s * dt_s, cpp = 0.25f * dt2 * dt2, cpv = 0.5f * dt2 * dt_s;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const float qpp = (R(i, 0) * sigma2[0] * R(j, 0) + R(i, 1) * sigma2[1] * R(j, 1) + R(i, 2) * sigma2[2] * R(j, 2)) * cpp;
      const float qpv = R(i, j) * sigma2[j] * cpv;
      P_[kPx + i][kPx + j] += qpp;
      P_[kPx + i][kVx + j] += qpv;
      P_[kVx + j][kPx + i] += qpv;
    }
    P_[kVx + i][kVx + i] += sigma2[i] * dt2;
  }
  const float att = noise_.gyro_rad_s * dt_s;
  for (int i = kDx; i <= kDz; ++i) P_[i][i] += att * att;
  for (int r = kStateDim; r < n_; ++r) {
    const float rw = extra_rw_[slot_[r - kStateDim]];
    P_[r][r] += rw * rw * dt_s;  // random walk
  }
}

FuseResult Ekf::fuse(const ScalarMeasurement& m, float gate, SourceStatus* status, uint32_t now_us, float huber_k) {
  SourceStatus scratch;
  SourceStatus& s = status != nullptr ? *status : scratch;
  s.fused = false;
  if (!m.valid || !(m.variance > 0.0f) || !std::isfinite(m.observation) || !std::isfinite(m.predicted)) {
    ++s.invalid_count;
    return FuseResult::Invalid;
  }
  // H's non-zeros (a range has 3, flow 4–5, ToF 1–3), by row of P.
  int nz_row[kStateDim + 2];
  float nz_h[kStateDim + 2];
  int nnz = 0;
  for (int i = 0; i < kStateDim; ++i) {
    if (m.H(i) != 0.0f) {
      nz_row[nnz] = i;
      nz_h[nnz++] = m.H(i);
    }
  }
  for (const ExtraTerm& t : m.extra) {
    if (t.h != 0.0f && extra_enabled(t.index)) {
      nz_row[nnz] = pos_[t.index - kStateDim];
      nz_h[nnz++] = t.h;
    }
  }
  // b = P Hᵀ, S = H b + R.
  float b[kMaxStateDim];
  for (int i = 0; i < n_; ++i) {
    float acc = 0.0f;
    for (int k = 0; k < nnz; ++k) acc += P_[i][nz_row[k]] * nz_h[k];
    b[i] = acc;
  }
  float S = m.variance;
  for (int k = 0; k < nnz; ++k) S += nz_h[k] * b[nz_row[k]];
  const float y = m.observation - m.predicted;
  s.observation = m.observation;
  s.innovation = y;
  s.innovation_variance = S;
  s.test_ratio = gate > 0.0f && S > 0.0f ? y * y / (S * gate) : 0.0f;
  if (!(S > 0.0f) || s.test_ratio > 1.0f) {
    ++s.rejected_count;
    return FuseResult::Rejected;
  }
  if (huber_k > 0.0f && y * y > huber_k * huber_k * S) {
    // Huber weight w = k·√S/|y| taken as R/w on the whole innovation variance: S → S/w, so the
    // update moves by k·√S·sign(y)·(P Hᵀ/S) instead of y·P Hᵀ/S.
    const float ratio = std::sqrt(y * y / S) / huber_k;
    S *= ratio;
  }
  const float inv_s = 1.0f / S;
  float K[kMaxStateDim];
  for (int i = 0; i < n_; ++i) K[i] = b[i] * inv_s;
  for (int i = 0; i < 3; ++i) {
    x_.position[i] += K[kPx + i] * y;
    x_.velocity[i] += K[kVx + i] * y;
    x_.attitude_error[i] += K[kDx + i] * y;
  }
  for (int r = kStateDim; r < n_; ++r) extra_[slot_[r - kStateDim]] += K[r] * y;
  // Joseph form P = (I − K H) P (I − K H)ᵀ + K R Kᵀ, expanded for a scalar update (b = P Hᵀ,
  // S = H b + R): P − K bᵀ − b Kᵀ + S K Kᵀ. Symmetric: j ≥ i only.
  for (int i = 0; i < n_; ++i) {
    const float ki = K[i], bi = b[i], ski = S * ki;
    for (int j = i; j < n_; ++j) {
      const float p = P_[i][j] - ki * b[j] - bi * K[j] + ski * K[j];
      P_[i][j] = p;
      P_[j][i] = p;
    }
  }
  reset_attitude_error();
  bound_covariance();
  s.fused = true;
  ++s.fused_count;
  s.last_fused_us = now_us;
  return FuseResult::Fused;
}

void Ekf::inflate_position(float std_m) {
  const float v = std_m * std_m;
  for (int i = kPx; i <= kPz; ++i) {
    if (P_[i][i] < v) P_[i][i] = v;
  }
}

void Ekf::reset_attitude_error() {
  const Eigen::Vector3f d = x_.attitude_error;
  if (d.squaredNorm() < 1e-20f) return;
  // Move the error into the reference quaternion; rotate the covariance with it
  // (G = I − [δ/2]× on the attitude block, Mueller et al. 2016): P ← G P Gᵀ, i.e. the three
  // attitude rows through G, then the three attitude columns (P stays symmetric: mirror them).
  x_.attitude = (x_.attitude * small_rotation(d)).normalized();
  const Eigen::Matrix3f G = Eigen::Matrix3f::Identity() - 0.5f * skew(d);
  for (int j = 0; j < n_; ++j) {
    const float a0 = P_[kDx][j], a1 = P_[kDy][j], a2 = P_[kDz][j];
    for (int i = 0; i < 3; ++i) P_[kDx + i][j] = G(i, 0) * a0 + G(i, 1) * a1 + G(i, 2) * a2;
  }
  // Columns: (G P) Gᵀ; for rows outside the attitude block it is the transpose of the row step.
  for (int i = 0; i < n_; ++i) {
    if (i >= kDx && i <= kDz) continue;
    for (int k = 0; k < 3; ++k) P_[i][kDx + k] = P_[kDx + k][i];
  }
  float blk[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      blk[i][k] = P_[kDx + i][kDx] * G(k, 0) + P_[kDx + i][kDy] * G(k, 1) + P_[kDx + i][kDz] * G(k, 2);
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) P_[kDx + i][kDx + k] = blk[i][k];
  }
  x_.attitude_error.setZero();
}

void Ekf::bound_covariance() {
  // Symmetric, finite, variances within [min, max], covariances within ±max (a non-finite
  // variance becomes max, a non-finite covariance 0). Plain comparisons: x − x ≠ 0 exactly when x
  // is infinite or NaN, and fmin/fmax are library calls on the Cortex-M4.
  const float hi = noise_.max_variance, lo = noise_.min_variance;
  for (int i = 0; i < n_; ++i) {
    float d = P_[i][i];
    d = d - d != 0.0f ? hi : (d > hi ? hi : (d < lo ? lo : d));
    P_[i][i] = d;
    for (int j = i + 1; j < n_; ++j) {
      float p = 0.5f * (P_[i][j] + P_[j][i]);
      p = p - p != 0.0f ? 0.0f : (p > hi ? hi : (p < -hi ? -hi : p));
      P_[i][j] = p;
      P_[j][i] = p;
    }
  }
}

}  // namespace landloc::est
