// SPDX-License-Identifier: MIT
// The filter itself: IMU prediction, one scalar update in Joseph form with an innovation gate,
// attitude reset, covariance bounds. Knows nothing of sensors; mm_*.cpp say what is measured.
#pragma once

#include "core/estimation/ekf/ekf_state.hpp"

namespace landloc::est {

struct EkfNoise {
  // Process noise, REFERENCE.md §4 (Crazyflie defaults): acceleration xy 0.5, z 1.0 m/s²,
  // gyro 0.1 rad/s.
  float accel_xy_mps2 = 0.5f;
  float accel_z_mps2 = 1.0f;
  float gyro_rad_s = 0.1f;
  // Covariance bounds (Crazyflie: 1e-6 … 100).
  float min_variance = 1e-6f;
  float max_variance = 100.0f;
};

// The two motion models of the Crazyflie's kalman_core (predictDt), chosen by the supervisor's
// "is flying" at every prediction (REFERENCE.md §4):
// - flying: thrust-axis model: only the body-z specific force is used (rotors push along body z;
//   the x, y accelerometer reads vibration and drag, useless for the attitude), plus the stock
//   linear drag on the body velocity, v̇ −= b ⊙ (v − ω × c). On the Crazyflie 2.x b = 0 and c = 0
//   (platform_defaults.h; only the Flapper sets them), so the term is inert there.
// - on the ground: every axis of the accelerometer (carried, thrown, falling), and after the
//   gyro integration the attitude quaternion is pulled towards the one the filter was reset with,
//   q ← normalise((1 − r)·q + r·q₀), r = 0.001 per prediction (kalman_core's attitudeReversion):
//   a drone that stands still keeps a level attitude instead of drifting on the gyro bias.
struct MotionModel {
  float drag_per_s[3] = {0.0f, 0.0f, 0.0f};  // b, applied as kalman_core applies dragB (per second)
  float centre_of_pressure_m[3] = {0.0f, 0.0f, 0.0f};  // c, body frame
  float ground_attitude_reversion = 0.001f;  // r; 0 makes the ground model the pure full-accelerometer one
};

struct ImuAverage {
  Eigen::Vector3f gyro_rad_s = Eigen::Vector3f::Zero();
  Eigen::Vector3f accel_mps2 = Eigen::Vector3f::Zero();  // specific force, body
};

enum class FuseResult : uint8_t { Fused, Rejected, Invalid };

// Optional states after the nine of the error state (EkfT<kAugmentedStateDim>): an accelerometer
// bias (body, m/s², subtracted from the specific force) and one range bias per anchor id
// 0…kMaxBiasAnchors−1 (m, added to a TWR range; a TDoA sees the difference of its two anchors').
// Each is a random walk; a state that is not switched on keeps zero variance and value, so it
// never moves and never moves anything else.
inline constexpr int kMaxBiasAnchors = 8;
enum ExtraStateIndex : int { kBax = kStateDim, kBay, kBaz, kRangeBias0 };
inline constexpr int kAugmentedStateDim = kRangeBias0 + kMaxBiasAnchors;

// N = kStateDim is the stock filter (Ekf); N = kAugmentedStateDim carries the bias states.
template <int N>
class EkfT {
 public:
  using Vector = Eigen::Matrix<float, N, 1>;
  using Matrix = Eigen::Matrix<float, N, N>;
  using Row = Eigen::Matrix<float, 1, N>;
  static constexpr int kExtra = N - kStateDim;

  explicit EkfT(const EkfNoise& noise = {}, const MotionModel& motion = {}) : noise_(noise), motion_(motion) {
    reset({0, 0, 0}, 0.0f, {1, 1, 1});
  }

  // Level attitude at `yaw_rad`, at rest, with the given position standard deviations; the
  // attitude starts with σ 0.01 rad roll/pitch and 0.01 rad yaw, velocity with σ 0.01 m/s.
  // Extra states: value 0, variance 0, switched off.
  void reset(const Eigen::Vector3f& position, float yaw_rad, const Eigen::Vector3f& position_std_m);

  // Propagate over dt with the mean IMU of that interval, with the flying or the ground model
  // (MotionModel).
  void predict(const ImuAverage& imu, float dt_s, bool flying = false);

  // Gate: reject if innovation² > gate · (H P Hᵀ + R); gate ≤ 0 disables it.
  FuseResult fuse(const ScalarMeasurement& m, float gate, SourceStatus* status, uint32_t now_us);
  // The same with a full-length row (H over the extra states too): `m.H` is ignored.
  FuseResult fuse(const ScalarMeasurement& m, const Row& H, float gate, SourceStatus* status, uint32_t now_us);

  const NavState& state() const { return x_; }
  const Matrix& covariance() const { return P_; }
  Eigen::Vector3f velocity_world() const { return x_.attitude * x_.velocity; }
  Eigen::Matrix3f rotation() const { return x_.attitude.toRotationMatrix(); }
  const EkfNoise& noise() const { return noise_; }
  const MotionModel& motion_model() const { return motion_; }
  // The attitude the ground model reverts to: the one of the last reset.
  const Eigen::Quaternionf& initial_attitude() const { return initial_attitude_; }

  // Raise the position variance to at least std² on each axis (re-acquisition after a loss).
  void inflate_position(float std_m);
  // For tests and offline tools: overwrite the state (the covariance stays).
  void set_state(const NavState& x) { x_ = x; }

  // Extra state `index` (kBax…N−1): switch it on with a prior and a random walk (σ per √s).
  void enable_extra(int index, float mean, float std, float random_walk_per_sqrt_s);
  bool extra_enabled(int index) const { return index >= kStateDim && index < N && extra_on_[index - kStateDim]; }
  float extra(int index) const { return extra_enabled(index) ? extra_[index - kStateDim] : 0.0f; }
  Eigen::Vector3f accel_bias() const { return {extra(kBax), extra(kBay), extra(kBaz)}; }

 private:
  void reset_attitude_error();
  void bound_covariance();

  EkfNoise noise_;
  MotionModel motion_;
  NavState x_;
  Eigen::Quaternionf initial_attitude_ = Eigen::Quaternionf::Identity();
  Matrix P_;
  // Extra states (unused for N = kStateDim: one dummy element).
  static constexpr int kExtraStorage = kExtra > 0 ? kExtra : 1;
  float extra_[kExtraStorage] = {};
  float extra_rw_[kExtraStorage] = {};
  bool extra_on_[kExtraStorage] = {};
};

using Ekf = EkfT<kStateDim>;
using AugmentedEkf = EkfT<kAugmentedStateDim>;
extern template class EkfT<kStateDim>;
extern template class EkfT<kAugmentedStateDim>;

}  // namespace landloc::est
