// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/estimator.hpp"

#include <cmath>

#include "core/estimation/ekf/mm_bias.hpp"
#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tdoa.hpp"
#include "core/estimation/ekf/mm_tof.hpp"

namespace landloc::est {
namespace {
constexpr AnchorStatus kNoAnchorStatus{};  // constant-initialised: no guard, no static constructor
}  // namespace

Estimator::Estimator(const EstimatorConfig& config)
    : config_(config), ekf_(config.noise, config.motion) {
  enable_bias_states();
}

void Estimator::enable_bias_states() {
  const BiasStateConfig& b = config_.bias;
  if (b.accel) {
    for (int i = 0; i < 3; ++i) ekf_.enable_extra(kBax + i, 0.0f, b.accel_std_mps2, b.accel_random_walk);
  }
  if (b.range) {
    for (int k = 0; k < kMaxBiasAnchors; ++k) {
      ekf_.enable_extra(kRangeBias0 + k, b.range_prior_m, b.range_std_m, b.range_random_walk);
    }
  }
}

float Estimator::range_bias(int anchor_id) const {
  if (anchor_id < 0 || anchor_id >= kMaxBiasAnchors) return 0.0f;
  return ekf_.extra(kRangeBias0 + anchor_id);
}

void Estimator::restart_clock() {
  gyro_sum_.setZero();
  accel_sum_.setZero();
  imu_count_ = 0;
  clock_started_ = false;
  for (auto& s : status_) s = SourceStatus{};
  for (auto& a : anchor_status_) a = AnchorStatus{};
  range_rejection_rate_ = 0.0f;
  ranges_since_reset_ = 0;
  twr_outliers_.reset();
  tdoa_outliers_.reset();
}

void Estimator::reset_known(const Eigen::Vector3f& position, float yaw_rad, float position_std_m) {
  ekf_.reset(position, yaw_rad, Eigen::Vector3f::Constant(position_std_m));
  enable_bias_states();
  restart_clock();
}

void Estimator::reset_unknown_xy(const Eigen::Vector3f& guess, float yaw_rad, float xy_std_m) {
  ekf_.reset(guess, yaw_rad, Eigen::Vector3f(xy_std_m, xy_std_m, 0.01f));
  enable_bias_states();
  restart_clock();
}

void Estimator::add_imu(const ImuSample& imu, uint32_t t_us) {
  const Eigen::Vector3f g(imu.gyro_rad_s[0], imu.gyro_rad_s[1], imu.gyro_rad_s[2]);
  const Eigen::Vector3f a(imu.accel_mps2[0], imu.accel_mps2[1], imu.accel_mps2[2]);
  last_gyro_ = g;
  if (!clock_started_) {
    clock_started_ = true;
    last_predict_us_ = t_us;
  }
  gyro_sum_ += g;
  accel_sum_ += a;
  ++imu_count_;
  last_imu_us_ = t_us;
  if (t_us - last_predict_us_ < config_.predict_period_us) return;  // wrap-safe difference
  flush_imu();
}

void Estimator::flush_imu() {
  const uint32_t elapsed = last_imu_us_ - last_predict_us_;
  if (imu_count_ == 0 || elapsed == 0) return;
  ImuAverage avg;
  avg.gyro_rad_s = gyro_sum_ / static_cast<float>(imu_count_);
  avg.accel_mps2 = accel_sum_ / static_cast<float>(imu_count_);
  ekf_.predict(avg, static_cast<float>(elapsed) * 1e-6f, flying_ && config_.use_flying_model);
  ++predictions_;
  gyro_sum_.setZero();
  accel_sum_.setZero();
  imu_count_ = 0;
  last_predict_us_ = last_imu_us_;
}

float Estimator::gate(Source s) const {
  switch (s) {
    case Source::Range: return config_.range_gate;
    case Source::Flow: return config_.flow_gate;
    case Source::Tof: return config_.tof_gate;
    case Source::Tdoa: return config_.tdoa_gate;
    case Source::AtRest: return 0.0f;  // a fact, not a measurement: never gated
  }
  return 0.0f;
}

FuseResult Estimator::add_scalar(Source source, const ScalarMeasurement& m, uint32_t t_us) {
  return ekf_.fuse(m, gate(source), &status_[static_cast<int>(source)], t_us);
}

const AnchorStatus& Estimator::anchor_status(int anchor_id) const {
  return anchor_id >= 0 && anchor_id < kMaxStatusAnchors ? anchor_status_[anchor_id] : kNoAnchorStatus;
}

void Estimator::record_anchor(FuseResult r, const SourceStatus& s, float gate, int id_a, int id_b) {
  if (r == FuseResult::Invalid) return;
  const float y = s.innovation, S = s.innovation_variance;
  const float nis = S > 0.0f ? y * y / S : 0.0f;
  const float ratio = gate > 0.0f ? nis / gate : 0.0f;
  for (const int id : {id_a, id_b}) {
    if (id < 0 || id >= kMaxStatusAnchors) continue;
    AnchorStatus& a = anchor_status_[id];
    ++a.innovations;
    a.sum_innovation_sq += y * y;
    a.sum_normalised_sq += nis;
    if (ratio > a.max_test_ratio) a.max_test_ratio = ratio;  // not fmax: a library call on the Cortex-M4
    a.last_innovation = y;
    if (r == FuseResult::Fused) {
      ++a.fused_count;
    } else {
      ++a.rejected_count;
    }
  }
}

void Estimator::record_anchor_rejection(int id_a, int id_b) {
  for (const int id : {id_a, id_b}) {
    if (id >= 0 && id < kMaxStatusAnchors) ++anchor_status_[id].rejected_count;
  }
}

void Estimator::count_range_outcome(FuseResult r) {
  if (config_.range_reset_window == 0 || r == FuseResult::Invalid) return;
  const float w = 1.0f / static_cast<float>(config_.range_reset_window);
  range_rejection_rate_ += w * ((r == FuseResult::Rejected ? 1.0f : 0.0f) - range_rejection_rate_);
  ++ranges_since_reset_;
  if (range_rejection_rate_ > config_.range_reset_fraction && ranges_since_reset_ >= config_.range_reset_window) {
    ekf_.inflate_position(config_.reacquire_std_m);
    range_rejection_rate_ = 0.0f;
    ranges_since_reset_ = 0;
    ++position_resets_;
  }
}

FuseResult Estimator::add_range(const RangeMeasurement& m, uint32_t t_us) {
  if (config_.twr_outlier_history && !twr_outliers_.accept(m.anchor_id, m.distance_m)) {
    ++status_[static_cast<int>(Source::Range)].rejected_count;
    record_anchor_rejection(m.anchor_id, -1);
    return FuseResult::Rejected;
  }
  if (config_.predict_before_update) flush_imu();
  ScalarMeasurement s = range_model(state(), m);
  if (s.valid && config_.range_curvature_noise) {
    // ‖p − a‖ is far from linear over a position uncertainty comparable to the distance: its
    // curvature error is ≈ σ²/(2d), added to the noise so an uncertain filter takes small steps
    // (an unknown start otherwise overshoots into a wrong place and the gate locks it there).
    const Eigen::Matrix3f P = position_covariance();
    const float curvature = (P(kPx, kPx) + P(kPy, kPy) + P(kPz, kPz)) / (2.0f * s.predicted);
    s.variance += curvature * curvature;
  }
  // Gated on the raw innovation, then Huber-weighted (Ekf::fuse), as TDoA.
  SourceStatus& st = status_[static_cast<int>(Source::Range)];
  const FuseResult r =
      ekf_.fuse(with_range_bias(s, ekf_, m.anchor_id, -1), config_.range_gate, &st, t_us, config_.range_huber_k);
  record_anchor(r, st, config_.range_gate, m.anchor_id, -1);
  count_range_outcome(r);
  return r;
}

FuseResult Estimator::add_tdoa(const TdoaMeasurement& m, uint32_t t_us) {
  if (config_.predict_before_update) flush_imu();
  // Gated on the raw innovation, then Huber-weighted (Ekf::fuse).
  const ScalarMeasurement s = with_range_bias(tdoa_model(state(), m), ekf_, m.id1, m.id0);
  if (config_.tdoa_outlier_integrator && s.valid &&
      !tdoa_outliers_.accept(m, s.observation - s.predicted, t_us / 1000u)) {
    ++status_[static_cast<int>(Source::Tdoa)].rejected_count;
    record_anchor_rejection(m.id0, m.id1);
    return FuseResult::Rejected;
  }
  SourceStatus& st = status_[static_cast<int>(Source::Tdoa)];
  const FuseResult r = ekf_.fuse(s, config_.tdoa_gate, &st, t_us, config_.tdoa_huber_k);
  record_anchor(r, st, config_.tdoa_gate, m.id0, m.id1);
  return r;
}

FuseResult Estimator::add_tof(const TofMeasurement& m, uint32_t t_us) {
  if (config_.predict_before_update) flush_imu();
  return add_scalar(Source::Tof, tof_model(state(), m), t_us);
}

FuseResult Estimator::add_flow(const FlowMeasurement& m, uint32_t t_us) {
  if (config_.predict_before_update) flush_imu();
  const FuseResult x = add_scalar(Source::Flow, flow_model(state(), m, last_gyro_, 0), t_us);
  const FuseResult y = add_scalar(Source::Flow, flow_model(state(), m, last_gyro_, 1), t_us);
  if (x == FuseResult::Fused || y == FuseResult::Fused) return FuseResult::Fused;
  return (x == FuseResult::Rejected || y == FuseResult::Rejected) ? FuseResult::Rejected : FuseResult::Invalid;
}

}  // namespace landloc::est

namespace landloc::est {

FuseResult Estimator::add_at_rest(uint32_t t_us, float std_mps) {
  if (config_.predict_before_update) flush_imu();
  FuseResult out = FuseResult::Invalid;
  for (int axis = 0; axis < 3; ++axis) {
    ScalarMeasurement m;
    m.H(kVx + axis) = 1.0f;
    m.observation = 0.0f;
    m.predicted = state().velocity[axis];
    m.variance = std_mps * std_mps;
    m.valid = true;
    if (add_scalar(Source::AtRest, m, t_us) == FuseResult::Fused) out = FuseResult::Fused;
  }
  return out;
}

}  // namespace landloc::est
