// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/ekf_core.hpp"

#include <cmath>

#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {
namespace {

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

// The covariance bounds of one entry (Ekf::bound_covariance): a variance within [lo, hi] (a
// non-finite one becomes hi), a covariance within ±hi (a non-finite one 0). The common case, an
// entry already within them, is two comparisons (NaN fails both). Plain comparisons: x − x ≠ 0
// exactly when x is infinite or NaN, and fmin/fmax are library calls on the Cortex-M4.
[[gnu::always_inline]] inline float bounded_variance(float d, float lo, float hi) {
  if (d >= lo && d <= hi) return d;
  return d - d != 0.0f ? hi : (d > hi ? hi : lo);
}
[[gnu::always_inline]] inline float bounded_covariance(float p, float hi) {
  if (p <= hi && p >= -hi) return p;
  return p - p != 0.0f ? 0.0f : (p > hi ? hi : -hi);
}

// The rows of the attitude error (kDx…kDz): the attitude reset rotates them after an update.
inline bool attitude_row(int i) { return static_cast<unsigned>(i - kDx) < 3u; }

// The nav rows of F = I + A·dt, as 3 × 3 blocks (p: position, v: velocity, d: attitude error):
//   p⁺ = p + Fpv v + Fpd d,  v⁺ = Fvv v + Fvd d − dt·b_a (axes in `ba`),  d⁺ = Fdd d.
// Every other row of F is the identity's.
struct Transition {
  float Fpv[3][3], Fpd[3][3], Fvv[3][3], Fvd[3][3], Fdd[3][3];
  int ba[3];  // row in P of the accelerometer-bias state coupled into v̇ (−1: none)
  float dt;
};

// One column (Stride kMaxStateDim) or one row (Stride 1) of P multiplied by the nav block of F:
// P ← F·P column by column, P ← P·Fᵀ row by row. Written out term by term, in the order of the
// plain 3 × 3 products (Σ_k over k = 0, 1, 2, position and velocity terms pairwise): Fdd =
// I − [ω]×·dt has an exact 1 on its diagonal and Fvd = [Rᵀg]×·dt an exact 0, so those terms are
// added without their product — the same sums bit for bit, 39 multiplications instead of 45.
// Out of line: inlined, its two copies would double predict()'s stack frame.
template <int Stride>
__attribute__((noinline)) void apply_transition(float* c, const Transition& T) {
  const float p0 = c[kPx * Stride], p1 = c[kPy * Stride], p2 = c[kPz * Stride];
  const float v0 = c[kVx * Stride], v1 = c[kVy * Stride], v2 = c[kVz * Stride];
  const float d0 = c[kDx * Stride], d1 = c[kDy * Stride], d2 = c[kDz * Stride];
  float out[9];
  for (int i = 0; i < 3; ++i) {
    const float(&pv)[3] = T.Fpv[i];
    const float(&pd)[3] = T.Fpd[i];
    float pi = i == 0 ? p0 : (i == 1 ? p1 : p2);
    pi += pv[0] * v0 + pd[0] * d0;
    pi += pv[1] * v1 + pd[1] * d1;
    pi += pv[2] * v2 + pd[2] * d2;
    out[i] = pi;
  }
  const auto& vv = T.Fvv;
  const auto& vd = T.Fvd;
  const auto& dd = T.Fdd;
  out[3] = vv[0][0] * v0;
  out[3] += vv[0][1] * v1 + vd[0][1] * d1;
  out[3] += vv[0][2] * v2 + vd[0][2] * d2;
  out[4] = vv[1][0] * v0 + vd[1][0] * d0;
  out[4] += vv[1][1] * v1;
  out[4] += vv[1][2] * v2 + vd[1][2] * d2;
  out[5] = vv[2][0] * v0 + vd[2][0] * d0;
  out[5] += vv[2][1] * v1 + vd[2][1] * d1;
  out[5] += vv[2][2] * v2;
  out[6] = d0 + dd[0][1] * d1;
  out[6] += dd[0][2] * d2;
  out[7] = dd[1][0] * d0 + d1;
  out[7] += dd[1][2] * d2;
  out[8] = dd[2][0] * d0 + dd[2][1] * d1;
  out[8] += d2;
  for (int i = 0; i < 3; ++i) {
    if (T.ba[i] >= 0) out[3 + i] -= T.dt * c[T.ba[i] * Stride];
  }
  for (int i = 0; i < 9; ++i) c[i * Stride] = out[i];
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

int Ekf::row_of(int index) const {
  if (index >= 0 && index < kStateDim) return index;
  return extra_enabled(index) ? pos_[index - kStateDim] : -1;
}

float Ekf::covariance(int i, int j) const {
  const int a = row_of(i), b = row_of(j);
  return a < 0 || b < 0 ? 0.0f : P_[a][b];
}

void Ekf::set_covariance(int i, int j, float value) {
  const int a = row_of(i), b = row_of(j);
  if (a < 0 || b < 0) return;
  P_[a][b] = value;
  P_[b][a] = value;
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
    // then the nav rows through Fᵀ. An extra row i needs no pass of its own: its nav entries
    // (F P Fᵀ)[i][r] = (F P)[r][i], the column pass's result, computed from P[·][i] as the row
    // pass would from P[i][·], the same values in the same order (P is symmetric bit for bit
    // between steps): mirroring them gives what the row pass would, for 9·m copies instead of m
    // passes. The extra × extra block is F's identity rows on both sides: unchanged.
    for (int j = 0; j < n_; ++j) apply_transition<kMaxStateDim>(&P_[0][j], T);
    for (int i = 0; i < kStateDim; ++i) apply_transition<1>(&P_[i][0], T);
    for (int i = kStateDim; i < n_; ++i) {
      for (int r = 0; r < kStateDim; ++r) P_[i][r] = P_[r][i];
    }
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
  // bound_covariance() over what the prediction changed: the nav rows (and their mirror) and the
  // extra states' variances; the extra × extra covariances are as the last step left them.
  bound_covariance(kStateDim);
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

template <bool Bound>
[[gnu::always_inline]] inline void Ekf::joseph_row(int i, int j0, int j1, float ki, float bi, float ski, const float* b,
                                                   const float* K, float hi) {
  float* row = P_[i];
  for (int j = j0; j < j1; ++j) {
    float p = row[j] - ki * b[j] - bi * K[j] + ski * K[j];
    if (Bound) p = bounded_covariance(p, hi);
    row[j] = p;
    P_[j][i] = p;
  }
}

FuseResult Ekf::fuse(const ScalarMeasurement& m, float gate, SourceStatus* status, uint32_t now_us, float huber_k) {
  if (status != nullptr) return fuse_recorded(m, gate, *status, now_us, huber_k);
  SourceStatus scratch;  // a record nobody reads: set up only then
  return fuse_recorded(m, gate, scratch, now_us, huber_k);
}

FuseResult Ekf::fuse_recorded(const ScalarMeasurement& m, float gate, SourceStatus& s, uint32_t now_us, float huber_k) {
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
  // b = P Hᵀ, S = H b + R. P is symmetric bit for bit, so b is summed from P's rows (contiguous)
  // rather than its columns: the same terms in the same order.
  float b[kMaxStateDim];
  for (int i = 0; i < n_; ++i) b[i] = 0.0f;
  for (int k = 0; k < nnz; ++k) {
    const float* row = P_[nz_row[k]];
    const float h = nz_h[k];
    for (int i = 0; i < n_; ++i) b[i] += row[i] * h;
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
  // S = H b + R): P − K bᵀ − b Kᵀ + S K Kᵀ. Symmetric: j ≥ i only. The bounds of
  // bound_covariance() are applied here, in the same pass, to every entry the attitude reset
  // leaves alone (it reads and writes only the attitude rows and columns); those get theirs
  // after it.
  const float hi = noise_.max_variance, lo = noise_.min_variance;
  for (int i = 0; i < n_; ++i) {
    const float ki = K[i], bi = b[i], ski = S * ki;
    const float d = P_[i][i] - ki * bi - bi * ki + ski * ki;
    if (attitude_row(i)) {
      P_[i][i] = d;
      joseph_row<false>(i, i + 1, n_, ki, bi, ski, b, K, hi);
    } else {
      P_[i][i] = bounded_variance(d, lo, hi);
      if (i < kDx) {  // a position or velocity row: the attitude columns are left to the reset
        joseph_row<true>(i, i + 1, kDx, ki, bi, ski, b, K, hi);
        joseph_row<false>(i, kDx, kDz + 1, ki, bi, ski, b, K, hi);
      }
      joseph_row<true>(i, i < kStateDim ? kStateDim : i + 1, n_, ki, bi, ski, b, K, hi);
    }
  }
  if (!reset_attitude_error()) bound_attitude_rows();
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

bool Ekf::reset_attitude_error() {
  const Eigen::Vector3f d = x_.attitude_error;
  if (d.squaredNorm() < 1e-20f) return false;
  // Move the error into the reference quaternion; rotate the covariance with it
  // (G = I − [δ/2]× on the attitude block, Mueller et al. 2016): P ← G P Gᵀ, i.e. the three
  // attitude rows through G, then the three attitude columns (P stays symmetric: mirror them).
  // G's diagonal is exactly 1: its terms are added without their product (the same sums, bit for
  // bit, as the full 3 × 3 product). Outside the attitude block the rows are final after the row
  // step: bound_covariance()'s bounds are applied there and then, the block's after Gᵀ.
  x_.attitude = (x_.attitude * small_rotation(d)).normalized();
  const float h0 = 0.5f * d.x(), h1 = 0.5f * d.y(), h2 = 0.5f * d.z();
  // G = [1, h2, −h1; −h2, 1, h0; h1, −h0, 1].
  const float g01 = h2, g02 = -h1, g10 = -h2, g12 = h0, g20 = h1, g21 = -h0;
  const float hi = noise_.max_variance;
  for (int j = 0; j < n_; ++j) {
    const float a0 = P_[kDx][j], a1 = P_[kDy][j], a2 = P_[kDz][j];
    float r0 = a0 + g01 * a1 + g02 * a2;
    float r1 = g10 * a0 + a1 + g12 * a2;
    float r2 = g20 * a0 + g21 * a1 + a2;
    if (attitude_row(j)) {
      P_[kDx][j] = r0;
      P_[kDy][j] = r1;
      P_[kDz][j] = r2;
      continue;
    }
    r0 = bounded_covariance(r0, hi);
    r1 = bounded_covariance(r1, hi);
    r2 = bounded_covariance(r2, hi);
    // Columns: (G P) Gᵀ; for rows outside the attitude block it is the transpose of the row step.
    P_[kDx][j] = P_[j][kDx] = r0;
    P_[kDy][j] = P_[j][kDy] = r1;
    P_[kDz][j] = P_[j][kDz] = r2;
  }
  float blk[3][3];
  for (int i = 0; i < 3; ++i) {
    const float a0 = P_[kDx + i][kDx], a1 = P_[kDx + i][kDy], a2 = P_[kDx + i][kDz];
    blk[i][0] = a0 + a1 * g01 + a2 * g02;
    blk[i][1] = a0 * g10 + a1 + a2 * g12;
    blk[i][2] = a0 * g20 + a1 * g21 + a2;
  }
  const float lo = noise_.min_variance;
  for (int i = 0; i < 3; ++i) {
    P_[kDx + i][kDx + i] = bounded_variance(blk[i][i], lo, hi);
    for (int k = i + 1; k < 3; ++k) {  // G P Gᵀ is symmetric only to rounding here: as bound_covariance()
      P_[kDx + i][kDx + k] = P_[kDx + k][kDx + i] = bounded_covariance(0.5f * (blk[i][k] + blk[k][i]), hi);
    }
  }
  x_.attitude_error.setZero();
  return true;
}

void Ekf::bound_covariance(int rows) {
  // Symmetric, finite, variances within [min, max], covariances within ±max (a non-finite
  // variance becomes max, a non-finite covariance 0), over rows 0…rows−1 and their mirror
  // columns, and every variance.
  const float hi = noise_.max_variance, lo = noise_.min_variance;
  for (int i = 0; i < rows; ++i) {
    P_[i][i] = bounded_variance(P_[i][i], lo, hi);
    for (int j = i + 1; j < n_; ++j) {
      const float p = bounded_covariance(0.5f * (P_[i][j] + P_[j][i]), hi);
      P_[i][j] = p;
      P_[j][i] = p;
    }
  }
  for (int i = rows; i < n_; ++i) P_[i][i] = bounded_variance(P_[i][i], lo, hi);
}

void Ekf::bound_attitude_rows() {
  // bound_covariance() on the attitude rows and columns (the others are bounded already); outside
  // the attitude block they are symmetric bit for bit (the update writes both halves).
  const float hi = noise_.max_variance, lo = noise_.min_variance;
  for (int i = kDx; i <= kDz; ++i) {
    P_[i][i] = bounded_variance(P_[i][i], lo, hi);
    for (int j = 0; j < n_; ++j) {
      if (attitude_row(j)) {
        if (j > i) P_[i][j] = P_[j][i] = bounded_covariance(0.5f * (P_[i][j] + P_[j][i]), hi);
        continue;
      }
      P_[i][j] = P_[j][i] = bounded_covariance(P_[i][j], hi);
    }
  }
}

}  // namespace landloc::est
