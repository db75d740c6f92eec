// SPDX-License-Identifier: MIT
// core's estimator run offline over a real Crazyflie uSD log: IMU, flow, ToF and either LPS TWR
// distances or TDoA (whichever the log holds), initialised without ground truth unless asked;
// the estimate compared with the log's mocap pose (estPose) at the tag antenna.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/estimation/ekf/estimator.hpp"
#include "core/estimation/ekf/estimator_profile.hpp"
#include "eval/log_flying_state.hpp"
#include "io/usd_log.hpp"

namespace landloc::eval {

// The LPS TWR offset measured on other recordings than these logs: the static-LOS anchor pairs'
// TWR is 0.260 / 0.268 / 0.260 m short (data/README §7, distT1–3). The prior mean of the range-bias
// states when the replay switches them on: calibrated there, evaluated on log00.
inline constexpr float kLpsTwrOffsetM = -0.26f;

// The interval one estFlow record covers. The Flow deck reads the PMW3901 every 10 ms and each
// reading holds the motion since the previous read, but the uSD logger drops records: in the UTIL
// logs 21 % of the intervals are 20–50 ms (e.g. 0425-traj13: 2 784 of 10 ms, 512 of 20 ms, 65 of
// 30 ms). Taking the gap as the interval then reads every record after a drop as slower motion:
// fitted against mocap, the flow came out 0.77–0.81 of the model (README "Replay"). So a gap of
// more than 1.5 typical intervals counts as one typical interval (the log's median).
double flow_record_interval_s(double gap_s, double median_gap_s);
double median_flow_gap_s(const io::EventLog& flow);

inline constexpr float kReplayHuberK = 1.0f;
inline est::EstimatorConfig replay_estimator_config() {
  est::EstimatorConfig c;
  c.tdoa_huber_k = kReplayHuberK;
  c.range_huber_k = kReplayHuberK;
  return c;
}

struct ReplayConfig {
  std::map<int, Eigen::Vector3d> anchors;  // id → position (m), e.g. from util/surveys/anchors_*.csv
  // Tag antenna relative to the body origin, body frame (shared/data/README §2: UTIL's ESKF value).
  Eigen::Vector3d tag_offset_m{-0.01245, 0.00127, 0.0908};
  bool init_from_truth = false;
  double initial_xy_std_m = 3.0;  // without truth: x, y unknown around the anchors' centroid
  bool use_flow = true;
  // How the logged motion.deltaX/Y map to the estimator's body axes (README "Replay": measured on
  // 0425-traj13 against mocap). swap: body x from deltaY, body y from deltaX.
  bool flow_swap_axes = true;
  float flow_x_sign = -1.0f, flow_y_sign = -1.0f;
  // The estimator's flow σ (scaled units, measurements.hpp): the robust σ of the UTIL flights' flow
  // about the mocap-predicted flow, 0.145 / 0.120 (TDoA3 x / y) and 0.153 / 0.121 (TDoA2), mean
  // 0.135 (eval/flow_residuals, tests/eval/flow_residuals_test.cpp); the stock 2 raw counts is 0.2.
  float flow_std_px = 0.135f;
  bool use_tof = true;
  bool use_uwb = true;  // false: IMU, flow and ToF only (dead reckoning)
  // Only the records in [from_s, to_s] of log time (from its first record); with init_from_truth
  // the first pose at or after from_s starts the filter.
  double from_s = 0.0;
  double to_s = 1e300;
  // The ToF reads from the deck below the body origin, the estimate is the tag antenna 0.09 m above
  // it: add the tag's lever arm to each reading (false: the reading is taken as the tag's height,
  // as the stock firmware takes it; z RMSE 0.13 m instead of 0.04 m on the UTIL flights).
  bool tof_from_tag = true;
  // Where the ToF measures from, below the body origin along body z (with tof_from_tag the lever arm
  // is this plus tag_offset_m.z).
  double tof_below_origin_m = 0.0;
  // The LPS TWR offset (kLpsTwrOffsetM, from the static-LOS anchor pairs, not from these logs):
  // each TWR distance is corrected by −twr_offset_m before it is fused (0: as logged, as the
  // stock firmware fuses it). With the range-bias states on, they estimate what remains.
  float twr_offset_m = kLpsTwrOffsetM;
  float range_std_m = 0.25f;  // REFERENCE §4 stock TWR σ
  // TDoA σ: the logs' robust σ, 0.29 m (shared/data/README §7); the stock 0.15 m rejects far
  // more of the heavy tail (measured on 0425-traj13: 1 166 vs 568 rejections, xy 0.168 vs 0.162 m).
  float tdoa_std_m = 0.30f;
  // No TDoA below this ToF height: on the ground the April logs' TDoA is unusable (robust σ 3–4 m,
  // 56–67 % of samples > 1 m off, README §7) and would lock the filter into a wrong place.
  double tdoa_min_height_m = 0.3;
  double airborne_min_z_m = 0.3;  // evaluation: pose z above this (flights); all samples if never
  // The log ranges to an anchor id that `anchors` lacks: an error naming the ids (false), or drop
  // those measurements and count them (true: ReplayResult::dropped_unknown_anchor).
  bool drop_unknown_anchors = false;
  // The simulated drones' estimator configuration (est::EstimatorConfig{}) except the Huber k of
  // TWR and TDoA: kReplayHuberK, chosen by leave-one-log-out on the UTIL logs (`landloc holdout`,
  // README "Replay"); the real LPS ranges have the heavy tails the simulated channel lacks.
  est::EstimatorConfig estimator = replay_estimator_config();
  // Which motion model runs when (est::Estimator::set_flying):
  // - FromLog: the drone's own flying state where the log carries it (the simulator's logs: event
  //   "supervisor", sys.isFlying), else flying throughout: the thrust-axis model, the default for
  //   the UTIL logs, which carry no flying state (on their real IMUs the full-accelerometer model
  //   drifts: 0425-traj13, truth init, xy 0.296 vs 0.168 m).
  // - Always / Never: flying (thrust-axis) / on the ground (full accelerometer) throughout.
  // - FromTof: from the ToF height (eval/log_flying_state.hpp), for logs that do not record it.
  enum class Flying { FromLog, Always, Never, FromTof };
  Flying flying = Flying::FromLog;
  // The estimator profile that ran (est::EstimatorProfile); set with use_profile().
  est::EstimatorProfile profile = est::EstimatorProfile::Landloc;
  // --profile: the profile's estimator configuration and measurement σ's (estimator_profile.hpp);
  // landloc keeps this struct's defaults. Call before the options that change single settings.
  void use_profile(est::EstimatorProfile p);
  // --full-accel: the ground model throughout, without the attitude reversion a standing drone
  // has (that pulls a flying one's attitude towards its start).
  void use_full_accelerometer() {
    flying = Flying::Never;
    estimator.motion.ground_attitude_reversion = 0.0f;
  }
};

struct ReplaySample {
  double t_s = 0;
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();  // tag antenna, as the EKF tracks it
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();     // mocap pose + R·tag offset
  bool evaluated = false;
};

struct ReplayResult {
  std::string error;   // empty on success
  std::string mode;    // "twr" or "tdoa"
  std::vector<ReplaySample> samples;
  size_t evaluated = 0;
  double rmse_3d_m = 0, rmse_xy_m = 0, rmse_z_m = 0;
  uint32_t fused[est::kSourceCount] = {}, rejected[est::kSourceCount] = {};
  bool had_truth = false;
  bool flying_from_log = false;  // the log carried the flying state and the replay followed it
  std::vector<FlyingChange> flying_from_tof;  // Flying::FromTof: the changes it detected
  // With drop_unknown_anchors: the ids the anchors file lacks, and the measurements that cost.
  std::vector<int> unknown_anchor_ids;
  size_t dropped_unknown_anchor = 0;
  // The estimator's bias states at the end of the log (est::BiasStateConfig; 0 when off).
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  std::map<int, double> range_bias_m;  // anchor id → bias, for the anchors the log used
  // The estimator's per-anchor status (est::AnchorStatus), for every anchor id the log used.
  std::map<int, est::AnchorStatus> anchor_status;
  // Per anchor id: the RMS innovation of the measurements that were fused (the status above counts
  // the gross ones the gate rejects too: tens of metres in TDoA3, which hide a merely bad anchor).
  std::map<int, double> fused_innovation_rms_m;
};

ReplayResult replay_log(const io::UsdLog& log, const ReplayConfig& config);

// `id,x,y,z` rows (a header line allowed); an error names the line.
bool load_anchors_csv(const std::string& path, std::map<int, Eigen::Vector3d>* out, std::string* error);

}  // namespace landloc::eval
