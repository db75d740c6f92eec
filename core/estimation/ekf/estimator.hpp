// SPDX-License-Identifier: MIT
// The estimator a drone runs: 1 kHz IMU samples averaged into 100 Hz predictions, measurements
// fused as they arrive through their model and their innovation gate, a status record per
// source. Control (when to fuse) lives here; maths in ekf_core; models in mm_*.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/estimation/ekf/ekf_core.hpp"
#include "core/estimation/ekf/measurements.hpp"
#include "core/estimation/ekf/tdoa_outlier_filter.hpp"
#include "core/estimation/ekf/twr_outlier_filter.hpp"

namespace landloc::est {

enum class Source : uint8_t { Range = 0, Flow, Tof, Tdoa, AtRest };
inline constexpr int kSourceCount = 5;

// The UWB status per anchor id (0 … kMaxStatusAnchors − 1), PX4 ekf2's per-aiding-source status
// made per anchor so that one bad anchor (NLOS, a wrong survey row) shows by its id: a TWR range
// counts for its anchor, a TDoA for both of its anchors. Innovations are counted whether fused or
// rejected; an outlier rule in front of the filter (twr_outlier_history, tdoa_outlier_integrator)
// counts as a rejection without an innovation.
inline constexpr int kMaxStatusAnchors = 16;
struct AnchorStatus {
  uint32_t fused_count = 0;
  uint32_t rejected_count = 0;        // by the gate or the outlier rule
  uint32_t innovations = 0;           // measurements whose innovation was computed
  float sum_innovation_sq = 0.0f;     // Σ y², m²
  float sum_normalised_sq = 0.0f;     // Σ y² / S (≈ 1 per measurement for a consistent filter)
  float max_test_ratio = 0.0f;        // y² / (S · gate); > 1 was rejected (0 without a gate)
  float last_innovation = 0.0f;
  float innovation_rms_m() const { return innovations > 0 ? std::sqrt(sum_innovation_sq / static_cast<float>(innovations)) : 0.0f; }
  float mean_normalised_sq() const { return innovations > 0 ? sum_normalised_sq / static_cast<float>(innovations) : 0.0f; }
};

// Optional bias states (ekf_core.hpp extra states), off by default: with both off the filter has
// the stock nine states and costs what they cost.
struct BiasStateConfig {
  // Accelerometer bias (body): all three axes; while flying only z is seen (the thrust-axis model
  // does not use x, y of the specific force), x and y only on the ground.
  // b_x, b_y trade against roll/pitch (g·tilt looks like a bias) unless the drone turns.
  // σ 0.2 m/s² ≈ 20 mg, the order of a MEMS accelerometer's offset; the walk lets it follow
  // temperature.
  bool accel = false;
  float accel_std_mps2 = 0.2f;
  float accel_random_walk = 0.002f;  // m/s² per √s
  // Range bias per anchor id (< kMaxBiasAnchors): z_twr = ‖p − a‖ + b_id, and for TDoA
  // z = ‖p − a1‖ − ‖p − a0‖ + b_id1 − b_id0. A common offset (the LPS TWR ranges are 0.24–0.39 m
  // short, data/README §7) belongs in the prior mean, from a calibration made elsewhere; σ 0.1 m
  // is the per-anchor spread around it (log00's medians lie within 0.13 m of the static-LOS
  // pairs' −0.26 m; the TDoA per-pair medians have σ 0.10–0.12 m, same section). The walk is
  // slow: a static drone cannot tell a wandering bias from a wandering position.
  bool range = false;
  float range_prior_m = 0.0f;
  float range_std_m = 0.1f;
  float range_random_walk = 0.001f;  // m per √s
};

struct EstimatorConfig {
  EkfNoise noise{};
  uint32_t predict_period_us = 10000;  // 100 Hz prediction (REFERENCE.md §4)
  // The flying / ground motion models (ekf_core.hpp MotionModel): which one runs is set_flying()'s,
  // as the stock estimator takes supervisorIsFlying() at every prediction.
  MotionModel motion{};
  // Before fusing a measurement, predict up to the last IMU sample with what has accumulated, so
  // the state is at most one IMU period (1 ms) old instead of up to one prediction period. The
  // Crazyflie does not (false): at 1 m/s a 10 ms-old state is up to 1 cm off.
  bool predict_before_update = true;
  // Innovation gates on innovation² / (H P Hᵀ + R). 16 = 4σ, Bitcraze's TWR outlier rule
  // (REFERENCE.md §4: drop if ≥ 4 std off); flow and ToF are not gated by the Crazyflie, so
  // only gross faults (10σ) are caught there.
  float range_gate = 16.0f;
  float flow_gate = 100.0f;
  float tof_gate = 100.0f;
  float tdoa_gate = 16.0f;
  // Huber down-weighting (Ekf::fuse) of what passes the gate: beyond k standard deviations of the
  // innovation a measurement pulls linearly, not quadratically (the heavy tails of NLOS and
  // multipath; TDoA: 15–19 % of the LPS samples > 0.5 m off, data/README §7). 0: off. TWR is off
  // here, the simulated drones' configuration: the simulated channel's TWR error is Gaussian at its
  // core (MILUV, data/README §7), and k = 1.0 costs its efficiency (`landloc reproduce`: automatic
  // landing 14.5 / 14.0 → 14.7 / 14.4 cm). Replay of real LPS logs turns it on (eval/log_replay.hpp).
  float tdoa_huber_k = 1.5f;
  float range_huber_k = 0.0f;
  // Re-acquisition: when most of the recent ranges fail the gate the position is taken as lost and
  // its variance raised back to `reacquire_std_m`, so the ranges can pull it back (PX4 ekf2 resets
  // an aiding source whose innovations keep failing; a gated filter otherwise stays wrong for
  // ever). "Most": a running rejection fraction (an exponential average with weight
  // 1/`range_reset_window`, i.e. over about that many ranges) above `range_reset_fraction`, and at
  // least `range_reset_window` ranges since the last reset. Counting rejections *in a row* misses
  // the common case: a filter held a metre off still fuses the ranges whose direction is across its
  // error, each restarting the count (a simulated MD was held 1.25 m off on the ground for 6 s).
  uint32_t range_reset_window = 16;  // 0: never
  float range_reset_fraction = 0.5f;
  // Add the curvature of ‖p − a‖ over the position uncertainty to a range's noise (add_range).
  // The stock estimator does not (false).
  bool range_curvature_noise = true;
  // The stock deck drivers' outlier rules in front of the filter (estimator_profile.hpp):
  // TWR, the Loco deck's 32-sample 4σ rule per anchor (twr_outlier_filter.hpp); TDoA, the
  // integrator filter (tdoa_outlier_filter.hpp). A dropped measurement counts as rejected.
  bool twr_outlier_history = false;
  bool tdoa_outlier_integrator = false;
  // false: the ground model always, whatever set_flying() says (the stock general-purpose build).
  bool use_flying_model = true;
  float reacquire_std_m = 2.0f;
  BiasStateConfig bias{};
};

class Estimator {
 public:
  explicit Estimator(const EstimatorConfig& config = {});

  // Known start: position with σ per axis (e.g. a take-off point), level at `yaw_rad`.
  void reset_known(const Eigen::Vector3f& position, float yaw_rad, float position_std_m = 0.01f);
  // Unknown horizontal position: x, y with a large σ around `guess_xy`, height known.
  void reset_unknown_xy(const Eigen::Vector3f& guess, float yaw_rad, float xy_std_m);

  // Flying (thrust-axis model + drag) or on the ground (full accelerometer, attitude reversion);
  // the next prediction uses it. A reset keeps it. Starts on the ground, as the stock estimator.
  void set_flying(bool flying) { flying_ = flying; }
  bool flying() const { return flying_; }

  void add_imu(const ImuSample& imu, uint32_t t_us);
  FuseResult add_range(const RangeMeasurement& m, uint32_t t_us);
  // Two scalar updates (x, y); Fused when at least one was fused.
  FuseResult add_flow(const FlowMeasurement& m, uint32_t t_us);
  FuseResult add_tof(const TofMeasurement& m, uint32_t t_us);
  // The drone stands on the floor with its motors off (no flow below 0.1 m, so nothing else holds
  // the velocity): body velocity 0 with σ `std_mps` per axis. Without it a landed drone's estimate
  // walks away on the IMU bias, and an anchor-drone would announce where it drifted to.
  FuseResult add_at_rest(uint32_t t_us, float std_mps = 0.01f);
  // TDoA (mm_tdoa), gated, then down-weighted like a Huber M-estimator: beyond `tdoa_huber_k`
  // standard deviations of the innovation, the noise grows with the innovation, so the heavy
  // tails of LPS TDoA (15–19 % of samples > 0.5 m off, data/README §7) pull the estimate
  // linearly instead of quadratically, and the gate drops the gross values (0.7 % beyond 10 m).
  FuseResult add_tdoa(const TdoaMeasurement& m, uint32_t t_us);
  // Any scalar model (the door for later models), gated with that source's gate.
  FuseResult add_scalar(Source source, const ScalarMeasurement& m, uint32_t t_us);

  // The filter (one for every configuration: the bias states are extra states in it).
  const Ekf& ekf() const { return ekf_; }
  Ekf& ekf() { return ekf_; }  // for offline tools and tests (e.g. a known initial velocity)
  const NavState& state() const { return ekf_.state(); }
  Eigen::Vector3f velocity_world() const { return ekf_.velocity_world(); }
  Eigen::Matrix3f position_covariance() const { return ekf_.position_covariance(); }
  bool augmented() const { return ekf_.any_extra_enabled(); }  // a bias state is on
  // Estimated biases (0 when that state is off): accelerometer, body, m/s²; range, m.
  Eigen::Vector3f accel_bias() const { return ekf_.accel_bias(); }
  float range_bias(int anchor_id) const;
  const SourceStatus& status(Source s) const { return status_[static_cast<int>(s)]; }
  // Per anchor id (AnchorStatus); an id ≥ kMaxStatusAnchors has none (an all-zero record).
  const AnchorStatus& anchor_status(int anchor_id) const;
  const EstimatorConfig& config() const { return config_; }
  uint32_t predictions() const { return predictions_; }
  uint32_t position_resets() const { return position_resets_; }

 private:
  float gate(Source s) const;
  void restart_clock();
  void flush_imu();
  void enable_bias_states();
  void count_range_outcome(FuseResult r);
  // After a fuse() of source `s`: the innovation it computed, for these anchors (−1: none).
  void record_anchor(FuseResult r, const SourceStatus& s, float gate, int id_a, int id_b);
  void record_anchor_rejection(int id_a, int id_b);

  EstimatorConfig config_;
  bool flying_ = false;
  Ekf ekf_;
  SourceStatus status_[kSourceCount] = {};
  Eigen::Vector3f gyro_sum_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f accel_sum_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f last_gyro_ = Eigen::Vector3f::Zero();
  uint32_t imu_count_ = 0;
  uint32_t last_predict_us_ = 0;
  uint32_t last_imu_us_ = 0;
  bool clock_started_ = false;
  uint32_t predictions_ = 0;
  float range_rejection_rate_ = 0.0f;
  uint32_t ranges_since_reset_ = 0;
  AnchorStatus anchor_status_[kMaxStatusAnchors] = {};
  uint32_t position_resets_ = 0;
  TwrOutlierFilter twr_outliers_;
  TdoaOutlierFilter tdoa_outliers_;
};

}  // namespace landloc::est
