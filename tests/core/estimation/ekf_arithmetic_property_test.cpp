// SPDX-License-Identifier: MIT
// The filter's covariance arithmetic (issue 13 item 7: F's exact 1/0 entries skipped, the extra
// rows of F P Fᵀ mirrored instead of passed, P Hᵀ from P's rows, the bounds folded into the
// update and the attitude reset) against the formulation it replaced, kept here as it was: the
// full row and column passes of F, the Joseph loop followed by the 3 × 3 G of the reset and a
// bound_covariance() over all of P. Random states, random covariances (some beyond the bounds,
// so the clamps run), random extra-state sets, every measurement model, gates and Huber. Where
// the compiler cannot fuse multiply-adds (x86-64's baseline) the results must be the same bit
// for bit; elsewhere within float rounding. P must stay symmetric bit for bit after every step.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <random>

#include "core/estimation/ekf/ekf_core.hpp"
#include "core/estimation/ekf/measurements.hpp"
#include "core/estimation/ekf/mm_bias.hpp"
#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tdoa.hpp"
#include "core/estimation/ekf/mm_tof.hpp"

namespace landloc::est {
namespace {

#if defined(__FP_FAST_FMAF) || defined(__aarch64__)
constexpr bool kBitExact = false;  // the compiler may contract a·b + c differently in the two forms
#else
constexpr bool kBitExact = true;
#endif

// ---- The replaced formulation (ekf_core.cpp before the change), on a state-indexed P ----------

Eigen::Matrix3f skew3(const Eigen::Vector3f& v) {
  Eigen::Matrix3f m;
  m << 0.0f, -v.z(), v.y(), v.z(), 0.0f, -v.x(), -v.y(), v.x(), 0.0f;
  return m;
}

Eigen::Quaternionf small_rotation(const Eigen::Vector3f& theta) {
  const float angle = theta.norm();
  if (angle < 0.01f) return Eigen::Quaternionf(1.0f, 0.5f * theta.x(), 0.5f * theta.y(), 0.5f * theta.z()).normalized();
  const Eigen::Vector3f axis = theta / angle;
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis));
}

struct Transition {
  float Fpv[3][3], Fpd[3][3], Fvv[3][3], Fvd[3][3], Fdd[3][3];
  int ba[3];
  float dt;
};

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

void make_transition(const Eigen::Matrix3f& R, const Eigen::Vector3f& v, const Eigen::Vector3f& w,
                     const Eigen::Vector3f& g_body, const float drag[3], float dt, Transition* T) {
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

// P over every state index (kMaxStateDim), entries of states that are off unused. The loops run
// over the states that are on, in index order, which gives what the filter's row order gave —
// except in the Joseph step, whose entry (i, j) is computed from row i's gain: there `order` (the
// filter's rows: the nav states, then the extras in the order they were switched on) is used.
struct Legacy {
  float P[kMaxStateDim][kMaxStateDim] = {};
  bool on[kMaxStateDim] = {};
  int order[kMaxStateDim] = {};
  int n = kStateDim;
  float rw[kMaxStateDim] = {};
  EkfNoise noise;
  MotionModel motion;
  NavState x;
  float extra[kMaxStateDim] = {};

  void load(const Ekf& f) {
    for (int i = 0; i < kMaxStateDim; ++i) {
      on[i] = i < kStateDim || f.extra_enabled(i);
      extra[i] = f.extra(i);
      for (int j = 0; j < kMaxStateDim; ++j) P[i][j] = f.covariance(i, j);
    }
    x = f.state();
    noise = f.noise();
    motion = f.motion_model();
  }

  void bound() {
    const float hi = noise.max_variance, lo = noise.min_variance;
    for (int i = 0; i < kMaxStateDim; ++i) {
      if (!on[i]) continue;
      float d = P[i][i];
      d = d - d != 0.0f ? hi : (d > hi ? hi : (d < lo ? lo : d));
      P[i][i] = d;
      for (int j = i + 1; j < kMaxStateDim; ++j) {
        if (!on[j]) continue;
        float p = 0.5f * (P[i][j] + P[j][i]);
        p = p - p != 0.0f ? 0.0f : (p > hi ? hi : (p < -hi ? -hi : p));
        P[i][j] = p;
        P[j][i] = p;
      }
    }
  }

  // The covariance part of predict (the mean propagation did not change).
  void predict(const ImuAverage& imu, float dt_s, bool flying) {
    const Eigen::Matrix3f R = x.attitude.toRotationMatrix();
    const Eigen::Vector3f& w = imu.gyro_rad_s;
    int ba[3];
    for (int i = 0; i < 3; ++i) ba[i] = on[kBax + i] ? kBax + i : -1;
    if (flying) ba[0] = ba[1] = -1;
    const Eigen::Vector3f g_body = R.transpose() * Eigen::Vector3f(0.0f, 0.0f, -kGravityMps2);
    Transition T;
    const float no_drag[3] = {0.0f, 0.0f, 0.0f};
    make_transition(R, x.velocity, w, g_body, flying ? motion.drag_per_s : no_drag, dt_s, &T);
    for (int i = 0; i < 3; ++i) T.ba[i] = ba[i];
    for (int j = 0; j < kMaxStateDim; ++j) {
      if (on[j]) apply_transition(&P[0][j], kMaxStateDim, T);
    }
    for (int i = 0; i < kMaxStateDim; ++i) {
      if (on[i]) apply_transition(&P[i][0], 1, T);
    }
    add_process_noise(R, dt_s);
    bound();
  }

  void add_process_noise(const Eigen::Matrix3f& R, float dt_s) {
    const float sxy = noise.accel_xy_mps2 * noise.accel_xy_mps2, sz = noise.accel_z_mps2 * noise.accel_z_mps2;
    const float sigma2[3] = {sxy, sxy, sz};
    if (noise.process_noise_step_s > 0.0f) {
      const float tau = noise.process_noise_step_s, steps = dt_s / tau, t2 = tau * tau;
      for (int i = 0; i < 3; ++i) {
        P[kPx + i][kPx + i] += steps * sigma2[i] * t2 * t2;
        P[kVx + i][kVx + i] += steps * sigma2[i] * t2;
      }
      const float g = noise.gyro_rad_s * tau;
      for (int i = kDx; i <= kDz; ++i) P[i][i] += steps * g * g;
      for (int r = kStateDim; r < kMaxStateDim; ++r) {
        if (on[r]) P[r][r] += rw[r] * rw[r] * dt_s;
      }
      return;
    }
    const float dt2 = dt_s * dt_s, cpp = 0.25f * dt2 * dt2, cpv = 0.5f * dt2 * dt_s;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const float qpp = (R(i, 0) * sigma2[0] * R(j, 0) + R(i, 1) * sigma2[1] * R(j, 1) + R(i, 2) * sigma2[2] * R(j, 2)) * cpp;
        const float qpv = R(i, j) * sigma2[j] * cpv;
        P[kPx + i][kPx + j] += qpp;
        P[kPx + i][kVx + j] += qpv;
        P[kVx + j][kPx + i] += qpv;
      }
      P[kVx + i][kVx + i] += sigma2[i] * dt2;
    }
    const float att = noise.gyro_rad_s * dt_s;
    for (int i = kDx; i <= kDz; ++i) P[i][i] += att * att;
    for (int r = kStateDim; r < kMaxStateDim; ++r) {
      if (on[r]) P[r][r] += rw[r] * rw[r] * dt_s;
    }
  }

  FuseResult fuse(const ScalarMeasurement& m, float gate, float huber_k) {
    if (!m.valid || !(m.variance > 0.0f) || !std::isfinite(m.observation) || !std::isfinite(m.predicted)) {
      return FuseResult::Invalid;
    }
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
      if (t.h != 0.0f && t.index >= kStateDim && t.index < kMaxStateDim && on[t.index]) {
        nz_row[nnz] = t.index;
        nz_h[nnz++] = t.h;
      }
    }
    float b[kMaxStateDim] = {};
    for (int i = 0; i < kMaxStateDim; ++i) {
      if (!on[i]) continue;
      float acc = 0.0f;
      for (int k = 0; k < nnz; ++k) acc += P[i][nz_row[k]] * nz_h[k];
      b[i] = acc;
    }
    float S = m.variance;
    for (int k = 0; k < nnz; ++k) S += nz_h[k] * b[nz_row[k]];
    const float y = m.observation - m.predicted;
    const float test_ratio = gate > 0.0f && S > 0.0f ? y * y / (S * gate) : 0.0f;
    if (!(S > 0.0f) || test_ratio > 1.0f) return FuseResult::Rejected;
    if (huber_k > 0.0f && y * y > huber_k * huber_k * S) {
      const float ratio = std::sqrt(y * y / S) / huber_k;
      S *= ratio;
    }
    const float inv_s = 1.0f / S;
    float K[kMaxStateDim] = {};
    for (int i = 0; i < kMaxStateDim; ++i) K[i] = b[i] * inv_s;
    for (int i = 0; i < 3; ++i) {
      x.position[i] += K[kPx + i] * y;
      x.velocity[i] += K[kVx + i] * y;
      x.attitude_error[i] += K[kDx + i] * y;
    }
    for (int r = kStateDim; r < kMaxStateDim; ++r) {
      if (on[r]) extra[r] += K[r] * y;
    }
    for (int r = 0; r < n; ++r) {
      const int i = order[r];
      const float ki = K[i], bi = b[i], ski = S * ki;
      for (int c = r; c < n; ++c) {
        const int j = order[c];
        const float p = P[i][j] - ki * b[j] - bi * K[j] + ski * K[j];
        P[i][j] = p;
        P[j][i] = p;
      }
    }
    reset_attitude_error();
    bound();
    return FuseResult::Fused;
  }

  void reset_attitude_error() {
    const Eigen::Vector3f d = x.attitude_error;
    if (d.squaredNorm() < 1e-20f) return;
    x.attitude = (x.attitude * small_rotation(d)).normalized();
    const Eigen::Matrix3f G = Eigen::Matrix3f::Identity() - 0.5f * skew3(d);
    for (int j = 0; j < kMaxStateDim; ++j) {
      if (!on[j]) continue;
      const float a0 = P[kDx][j], a1 = P[kDy][j], a2 = P[kDz][j];
      for (int i = 0; i < 3; ++i) P[kDx + i][j] = G(i, 0) * a0 + G(i, 1) * a1 + G(i, 2) * a2;
    }
    for (int i = 0; i < kMaxStateDim; ++i) {
      if (!on[i] || (i >= kDx && i <= kDz)) continue;
      for (int k = 0; k < 3; ++k) P[i][kDx + k] = P[kDx + k][i];
    }
    float blk[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        blk[i][k] = P[kDx + i][kDx] * G(k, 0) + P[kDx + i][kDy] * G(k, 1) + P[kDx + i][kDz] * G(k, 2);
      }
    }
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) P[kDx + i][kDx + k] = blk[i][k];
    }
    x.attitude_error.setZero();
  }
};

// ---- Comparison -------------------------------------------------------------------------------

bool same(float a, float b, float scale) {
  if (kBitExact) return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0.0f && b == 0.0f);
  return std::abs(a - b) <= 1e-5f * scale + 1e-12f;
}

// Returns the number of mismatching entries (0 expected) and checks P's bit-for-bit symmetry.
int compare(const Ekf& f, const Legacy& ref, const char* step, int trial) {
  int bad = 0;
  for (int i = 0; i < kMaxStateDim; ++i) {
    if (!ref.on[i]) continue;
    for (int j = 0; j < kMaxStateDim; ++j) {
      if (!ref.on[j]) continue;
      const float a = f.covariance(i, j), b = ref.P[i][j];
      const float scale = std::sqrt(std::abs(ref.P[i][i] * ref.P[j][j]));
      if (!same(a, b, scale)) {
        if (bad < 5) ADD_FAILURE() << step << " trial " << trial << ": P(" << i << "," << j << ") = " << a << ", legacy " << b;
        ++bad;
      }
      const float t = f.covariance(j, i);
      if (std::memcmp(&a, &t, sizeof a) != 0) {
        if (bad < 5) ADD_FAILURE() << step << " trial " << trial << ": P not symmetric at (" << i << "," << j << ")";
        ++bad;
      }
    }
  }
  return bad;
}

int compare_state(const Ekf& f, const Legacy& ref, int trial) {
  int bad = 0;
  const auto check = [&](float a, float b, const char* what, int k) {
    if (!same(a, b, 1.0f)) {
      if (bad < 5) ADD_FAILURE() << "fuse trial " << trial << ": " << what << "[" << k << "] = " << a << ", legacy " << b;
      ++bad;
    }
  };
  for (int k = 0; k < 3; ++k) {
    check(f.state().position[k], ref.x.position[k], "position", k);
    check(f.state().velocity[k], ref.x.velocity[k], "velocity", k);
  }
  for (int k = 0; k < 4; ++k) check(f.state().attitude.coeffs()[k], ref.x.attitude.coeffs()[k], "attitude", k);
  for (int i = kStateDim; i < kMaxStateDim; ++i) check(f.extra(i), ref.extra[i], "extra", i);
  return bad;
}

// ---- Random filters ---------------------------------------------------------------------------

struct RandomFilter {
  Ekf f;
  Legacy ref;
};

float uniform(std::mt19937& g, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(g); }

// A random filter: random noise bounds (sometimes tight, so the clamps act), random extra states
// switched on in a random order, a random attitude and velocity, and a random symmetric P
// (A·Aᵀ scaled per state, plus off-diagonal entries beyond ±max now and then).
void make_random(std::mt19937& g, RandomFilter* out) {
  EkfNoise noise;
  if (g() % 4 == 0) noise.max_variance = uniform(g, 0.05f, 1.0f);
  if (g() % 4 == 0) noise.min_variance = uniform(g, 1e-5f, 1e-3f);
  if (g() % 3 == 0) noise.process_noise_step_s = 0.001f;
  MotionModel motion;
  if (g() % 2 == 0) {
    for (float& b : motion.drag_per_s) b = uniform(g, 0.0f, 0.5f);
  }
  out->f = Ekf(noise, motion);
  Ekf& f = out->f;
  f.reset({uniform(g, -3, 3), uniform(g, -3, 3), uniform(g, 0.05f, 2.5f)}, uniform(g, -3, 3), {0.1f, 0.1f, 0.1f});
  int order[kMaxExtraStates];
  for (int k = 0; k < kMaxExtraStates; ++k) order[k] = k;
  std::shuffle(order, order + kMaxExtraStates, g);
  const int extras = static_cast<int>(g() % (kMaxExtraStates + 1));
  float rw[kMaxStateDim] = {};
  for (int k = 0; k < extras; ++k) {
    const int index = kStateDim + order[k];
    rw[index] = uniform(g, 0.0f, 0.01f);
    f.enable_extra(index, uniform(g, -0.3f, 0.3f), 0.1f, rw[index]);
  }
  NavState x = f.state();
  x.velocity = {uniform(g, -2, 2), uniform(g, -2, 2), uniform(g, -1, 1)};
  const Eigen::Vector3f tilt(uniform(g, -0.4f, 0.4f), uniform(g, -0.4f, 0.4f), uniform(g, -3, 3));
  x.attitude = Eigen::Quaternionf(Eigen::AngleAxisf(tilt.norm(), tilt.normalized()));
  f.set_state(x);
  // P = D·(A Aᵀ + ε I)·D over the states that are on.
  int idx[kMaxStateDim], n = 0;
  for (int i = 0; i < kMaxStateDim; ++i) {
    if (i < kStateDim || f.extra_enabled(i)) idx[n++] = i;
  }
  Eigen::MatrixXf A(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = uniform(g, -1, 1);
  }
  Eigen::MatrixXf C = A * A.transpose() / float(n) + 0.05f * Eigen::MatrixXf::Identity(n, n);
  Eigen::VectorXf sd(n);
  for (int i = 0; i < n; ++i) sd(i) = std::pow(10.0f, uniform(g, -2.5f, 0.5f));
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      float v = C(i, j) * sd(i) * sd(j);
      if (i != j && g() % 40 == 0) v = uniform(g, -3, 3) * noise.max_variance;  // beyond ±max now and then
      // Between two extra states only within the bounds: no step changes those covariances but
      // the update, so every step leaves them bounded and a prediction need not look at them.
      if (idx[i] >= kStateDim && i != j) v = std::clamp(v, -noise.max_variance, noise.max_variance);
      f.set_covariance(idx[i], idx[j], v);
    }
  }
  out->ref.load(f);
  for (int i = 0; i < kMaxStateDim; ++i) out->ref.rw[i] = rw[i];
  for (int i = 0; i < kStateDim; ++i) out->ref.order[i] = i;
  for (int k = 0; k < extras; ++k) out->ref.order[kStateDim + k] = kStateDim + order[k];
  out->ref.n = kStateDim + extras;
}

ScalarMeasurement random_measurement(std::mt19937& g, const Ekf& f, const ImuAverage& imu) {
  const NavState& x = f.state();
  const Eigen::Vector3f a0(uniform(g, -5, 5), uniform(g, -5, 5), uniform(g, 0, 3));
  const Eigen::Vector3f a1(uniform(g, -5, 5), uniform(g, -5, 5), uniform(g, 0, 3));
  switch (g() % 5) {
    case 0: {
      RangeMeasurement r;
      for (int k = 0; k < 3; ++k) r.anchor_m[k] = a0[k];
      r.anchor_id = static_cast<uint8_t>(g() % kMaxBiasAnchors);
      r.distance_m = (x.position - a0).norm() + uniform(g, -0.3f, 0.3f);
      r.std_m = uniform(g, 0.02f, 0.3f);
      return with_range_bias(range_model(x, r), f, r.anchor_id, -1);
    }
    case 1: {
      TdoaMeasurement t;
      for (int k = 0; k < 3; ++k) {
        t.anchor0_m[k] = a0[k];
        t.anchor1_m[k] = a1[k];
      }
      t.id0 = static_cast<uint8_t>(g() % kMaxBiasAnchors);
      t.id1 = static_cast<uint8_t>(g() % kMaxBiasAnchors);
      t.distance_diff_m = (x.position - a1).norm() - (x.position - a0).norm() + uniform(g, -0.3f, 0.3f);
      t.std_m = uniform(g, 0.05f, 0.3f);
      return with_range_bias(tdoa_model(x, t), f, t.id1, t.id0);
    }
    case 2:
    case 3: {
      FlowMeasurement fl;
      fl.dt_s = 0.01f;
      fl.dpixel_x = uniform(g, -3, 3);
      fl.dpixel_y = uniform(g, -3, 3);
      fl.std_px = uniform(g, 0.5f, 3.0f);
      return flow_model(x, fl, imu.gyro_rad_s, static_cast<int>(g() % 2));
    }
    default: {
      TofMeasurement t;
      t.distance_m = x.position.z() + uniform(g, -0.05f, 0.05f);
      t.std_m = uniform(g, 0.005f, 0.05f);
      return tof_model(x, t);
    }
  }
}

ImuAverage random_imu(std::mt19937& g) {
  ImuAverage imu;
  imu.accel_mps2 = {uniform(g, -2, 2), uniform(g, -2, 2), uniform(g, 7, 12)};
  imu.gyro_rad_s = {uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1)};
  return imu;
}

TEST(EkfArithmeticProperty, PredictEqualsTheFullRowAndColumnPasses) {
  std::mt19937 g(1301);
  int bad = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RandomFilter r;
    make_random(g, &r);
    const ImuAverage imu = random_imu(g);
    const float dt = uniform(g, 0.001f, 0.05f);
    const bool flying = g() % 2 == 0;
    r.ref.predict(imu, dt, flying);
    r.f.predict(imu, dt, flying);
    bad += compare(r.f, r.ref, "predict", trial);
  }
  EXPECT_EQ(bad, 0);
}

TEST(EkfArithmeticProperty, UpdateEqualsTheFullJosephStepResetAndBounds) {
  std::mt19937 g(1302);
  int bad = 0, fused = 0, rejected = 0, huber = 0;
  for (int trial = 0; trial < 600; ++trial) {
    RandomFilter r;
    make_random(g, &r);
    const ImuAverage imu = random_imu(g);
    const ScalarMeasurement m = random_measurement(g, r.f, imu);
    const float gate = g() % 3 == 0 ? 0.0f : uniform(g, 1.0f, 100.0f);
    const float k = g() % 2 == 0 ? 0.0f : uniform(g, 0.5f, 3.0f);
    SourceStatus st;
    const FuseResult expected = r.ref.fuse(m, gate, k);
    const FuseResult got = r.f.fuse(m, gate, g() % 2 == 0 ? &st : nullptr, 0, k);
    ASSERT_EQ(got, expected) << trial;
    fused += got == FuseResult::Fused;
    rejected += got == FuseResult::Rejected;
    huber += got == FuseResult::Fused && k > 0.0f;
    bad += compare(r.f, r.ref, "fuse", trial);
    bad += compare_state(r.f, r.ref, trial);
  }
  EXPECT_EQ(bad, 0);
  // The draw covers both outcomes and the Huber weighting.
  EXPECT_GT(fused, 200);
  EXPECT_GT(rejected, 20);
  EXPECT_GT(huber, 50);
}

// Long runs: the steps chained (each relies on the previous one leaving P symmetric bit for bit).
TEST(EkfArithmeticProperty, ChainedStepsStayEqual) {
  std::mt19937 g(1303);
  int bad = 0;
  for (int run = 0; run < 20; ++run) {
    RandomFilter r;
    make_random(g, &r);
    for (int step = 0; step < 100; ++step) {
      const ImuAverage imu = random_imu(g);
      if (step % 3 == 0) {
        const bool flying = g() % 2 == 0;
        r.ref.x = r.f.state();  // the mean propagation is not under test: take the filter's
        r.ref.predict(imu, 0.01f, flying);
        r.f.predict(imu, 0.01f, flying);
        r.ref.x = r.f.state();
        for (int i = kStateDim; i < kMaxStateDim; ++i) r.ref.extra[i] = r.f.extra(i);
        bad += compare(r.f, r.ref, "chained predict", run * 1000 + step);
      } else {
        const ScalarMeasurement m = random_measurement(g, r.f, imu);
        ASSERT_EQ(r.f.fuse(m, 50.0f, nullptr, 0), r.ref.fuse(m, 50.0f, 0.0f)) << step;
        bad += compare(r.f, r.ref, "chained fuse", run * 1000 + step);
        bad += compare_state(r.f, r.ref, run * 1000 + step);
      }
      if (bad > 0) break;
    }
  }
  EXPECT_EQ(bad, 0);
}

}  // namespace
}  // namespace landloc::est
