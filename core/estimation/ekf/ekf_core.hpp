// SPDX-License-Identifier: MIT
// The filter itself: IMU prediction, one scalar update in Joseph form with an innovation gate and
// an optional Huber down-weighting, attitude reset, covariance bounds. Knows nothing of sensors;
// mm_*.cpp say what is measured.
//
// One filter for every configuration: the nine error states (ekf_state.hpp) and up to eleven
// optional bias states, stored after them in the order they were switched on. Every step runs
// over the states that are on only (n = 9 … 20), so the stock configuration costs what a 9-state
// filter costs. The covariance steps exploit what is known of their matrices: F differs from I
// in 3 × 3 blocks of the nine nav rows, H has a few non-zeros, P is symmetric (only j ≥ i is
// computed). No step keeps a matrix on the stack (the Crazyflie's estimator task has 2.4 kB).
// Between steps P is symmetric bit for bit (both halves get one value) and within the EkfNoise
// bounds: so P Hᵀ can be read from P's rows, predict can mirror its extra rows instead of passing
// them through F, and bound only what it changed — the same results, bit for bit, as the full
// passes (tests/core/estimation/ekf_arithmetic_property_test.cpp).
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
  // 0: the noise of each prediction's interval dt (Q_vv = σ²·dt², with the position and
  // cross terms). > 0: the stock estimator's way (estimator_kalman.c, kalmanCoreAddProcessNoise):
  // diagonal only, (σ·τ)² on velocity, (σ·τ²)² on position and (σ_gyro·τ)² on attitude added
  // every τ (its task loop, 1 ms), i.e. dt/τ times per prediction.
  float process_noise_step_s = 0.0f;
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

// Optional states after the nine of the error state: an accelerometer bias (body, m/s²,
// subtracted from the specific force) and one range bias per anchor id 0…kMaxBiasAnchors−1 (m,
// added to a TWR range; a TDoA sees the difference of its two anchors'). Each is a random walk. A
// state that is off is not in the filter at all: value 0, no covariance, no cost.
inline constexpr int kMaxBiasAnchors = 8;
enum ExtraStateIndex : int { kBax = kStateDim, kBay, kBaz, kRangeBias0 };
inline constexpr int kMaxStateDim = kRangeBias0 + kMaxBiasAnchors;  // 20
inline constexpr int kMaxExtraStates = kMaxStateDim - kStateDim;

class Ekf {
 public:
  explicit Ekf(const EkfNoise& noise = {}, const MotionModel& motion = {});

  // Level attitude at `yaw_rad`, at rest, with the given position standard deviations; the
  // attitude starts with σ 0.01 rad roll/pitch and 0.01 rad yaw, velocity with σ 0.01 m/s.
  // Every extra state off.
  void reset(const Eigen::Vector3f& position, float yaw_rad, const Eigen::Vector3f& position_std_m);

  // Propagate over dt with the mean IMU of that interval, with the flying or the ground model
  // (MotionModel).
  void predict(const ImuAverage& imu, float dt_s, bool flying = false);

  // One scalar measurement (its terms on extra states that are off are ignored). Gate: reject if
  // innovation² > gate · (H P Hᵀ + R); gate ≤ 0 disables it. Huber (huber_k > 0): what passes the
  // gate with |innovation| > k·√S is fused with its noise raised so that it pulls linearly, not
  // quadratically (an M-estimator's weight k·√S/|y|), for heavy-tailed ranges.
  FuseResult fuse(const ScalarMeasurement& m, float gate, SourceStatus* status, uint32_t now_us, float huber_k = 0.0f);

  const NavState& state() const { return x_; }
  Eigen::Vector3f velocity_world() const { return x_.attitude * x_.velocity; }
  Eigen::Matrix3f rotation() const { return x_.attitude.toRotationMatrix(); }
  const EkfNoise& noise() const { return noise_; }
  const MotionModel& motion_model() const { return motion_; }
  // The attitude the ground model reverts to: the one of the last reset.
  const Eigen::Quaternionf& initial_attitude() const { return initial_attitude_; }

  // Covariance between states i and j (StateIndex / ExtraStateIndex; 0 for a state that is off).
  float covariance(int i, int j) const;
  StateMatrix nav_covariance() const;  // the nine error states
  Eigen::Matrix3f position_covariance() const;
  int dimension() const { return n_; }  // states on: 9 + the extra states switched on

  // Raise the position variance to at least std² on each axis (re-acquisition after a loss).
  void inflate_position(float std_m);
  // For tests and offline tools: overwrite the state (the covariance stays).
  void set_state(const NavState& x) { x_ = x; }
  // For tests and offline tools: overwrite the covariance of states i and j, both halves (P stays
  // symmetric bit for bit, which the steps rely on); nothing for a state that is off.
  void set_covariance(int i, int j, float value);

  // Extra state `index` (kBax…kMaxStateDim−1): switch it on with a prior and a random walk (σ per
  // √s), uncorrelated with the rest. Again on an active state: its value and variance restart.
  void enable_extra(int index, float mean, float std, float random_walk_per_sqrt_s);
  bool extra_enabled(int index) const {
    return index >= kStateDim && index < kMaxStateDim && pos_[index - kStateDim] >= 0;
  }
  float extra(int index) const { return extra_enabled(index) ? extra_[index - kStateDim] : 0.0f; }
  Eigen::Vector3f accel_bias() const { return {extra(kBax), extra(kBay), extra(kBaz)}; }
  bool any_extra_enabled() const { return n_ > kStateDim; }

 private:
  int row_of(int index) const;  // state index → row in P, −1 when off
  FuseResult fuse_recorded(const ScalarMeasurement& m, float gate, SourceStatus& s, uint32_t now_us, float huber_k);
  void add_process_noise(const Eigen::Matrix3f& R, float dt_s);
  // Moves the attitude error into the quaternion and rotates P with it, bounding the attitude
  // rows as bound_covariance() does; false (nothing done) when there is no error to move.
  bool reset_attitude_error();
  // Columns j0…j1−1 of row i (and their mirror) of the scalar update's Joseph step; Bound: with
  // bound_covariance()'s bounds.
  template <bool Bound>
  void joseph_row(int i, int j0, int j1, float ki, float bi, float ski, const float* b, const float* K, float hi);
  // Symmetric, finite and within the EkfNoise bounds: rows 0…rows−1 and their columns, and every
  // variance (rows = n: all of P).
  void bound_covariance(int rows);
  void bound_attitude_rows();  // the same on the attitude rows and columns only

  EkfNoise noise_;
  MotionModel motion_;
  NavState x_;
  Eigen::Quaternionf initial_attitude_ = Eigen::Quaternionf::Identity();
  int n_ = kStateDim;
  // P over the states that are on: rows/columns 0…n−1 (nav states first, then the extras in the
  // order they were switched on). Entries beyond n are never read.
  float P_[kMaxStateDim][kMaxStateDim] = {};
  int8_t pos_[kMaxExtraStates] = {};   // extra state → its row in P, −1 when off
  int8_t slot_[kMaxExtraStates] = {};  // row n (≥ 9) − 9 → extra state
  float extra_[kMaxExtraStates] = {};
  float extra_rw_[kMaxExtraStates] = {};
};

}  // namespace landloc::est
