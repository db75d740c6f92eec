// SPDX-License-Identifier: MIT
// One experiment of the paper (§V), end to end in simulation: anchor-drones get to their landing
// points in one of the three systems (or six fixed LPS anchors stand there), then the
// mission-drones fly the circle localizing on UWB ranges from them. Every drone flies on its own
// EKF; anchor positions reach the mission-drones only through the ranging frames.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/estimation/ekf/estimator_profile.hpp"
#include "core/swarm/asl/asl_role.hpp"
#include "sim/drone.hpp"
#include "sim/ranging_mode.hpp"
#include "sim/uwb/channel_model.hpp"
#include "sim/uwb/attacker.hpp"
#include "sim/uwb/foreign_transmitter.hpp"

namespace landloc::sim {

// SelfSurveying (issue 15): self-localizing with the fast ASL and the landed survey (sim/self_surveying.hpp).
enum class System : uint8_t { IdealLanding, AutomaticLanding, SelfLocalizing, Lps, SelfSurveying };
const char* to_string(System s);

// What goes wrong in the field (issue 7). The defaults are the fault-free mission.
struct FaultConfig {
  double crystal_ppm_max = 10.0;  // each device's crystal offset ~ U(−max, +max) ppm
  double foreign_frames_hz = 0.0;  // another UWB system on the channel (0: none)
  ForeignKind foreign_kind = ForeignKind::Mixed;
  double late_md_join_s = -1.0;    // ≥ 0: the last MD powers on this long after the ADs serve
  int ad_failure_index = -1;       // ≥ 0: this AD dies after landing …
  double ad_failure_after_s = 5.0; // … this long after the ADs start serving
  bool asl_leader_failure = false; // AD0 dies after take-off, before the anchor self-localization
  // An attacker who speaks the protocol (issue 18; rate_hz 0: none). The mission fills in the
  // swarm's ids and whether its forgeries carry a (wrong-key) trailer (when security is on).
  AttackerConfig attacker{};
};

// Frame authentication (issue 18, core/uwb/frame_auth.hpp). Off by default.
struct SecurityConfig {
  bool enabled = false;
  bool has_key = false;
  std::array<uint8_t, 16> key{};
  // ≥ 0: AD0's authentication state reboots this long after the ADs start serving (next epoch,
  // counter 0, senders forgotten), as a power-cycled Loco deck's would.
  double reboot_after_s = -1.0;
};

// What authentication did over the mission, summed over every device.
struct SecurityOutcome {
  bool enabled = false;
  uint64_t sealed = 0, accepted = 0;
  uint64_t rejected[uwb::kAuthRejectCount] = {};
  uint64_t false_rejections = 0;   // genuine frames rejected (must be 0)
  uint64_t attacker_accepted = 0;  // forged attacker frames that passed authentication (must be 0)
  uint64_t attacker_rejected = 0;
  uint64_t attacker_taken = 0;     // attacker frames a node acted on (with security off: the harm)
  uint64_t forgeries_taken = 0;    // … of them forged trusted frames (with security on: must be 0)
  uint64_t untrusted_forgeries_taken = 0;  // forged plain ranging frames taken (Finals; README "Security")
  uint64_t replays_accepted = 0;   // replays of frames the receiver had never got (genuine, late)
  AttackerCounters attacker{};
  bool attacker_active = false;
  bool rebooted = false;
  // Sums the counts of another mission (landloc faults: over repetitions); the flags are or-ed.
  SecurityOutcome& operator+=(const SecurityOutcome& o) {
    enabled = enabled || o.enabled;
    sealed += o.sealed;
    accepted += o.accepted;
    for (size_t r = 0; r < uwb::kAuthRejectCount; ++r) rejected[r] += o.rejected[r];
    false_rejections += o.false_rejections;
    attacker_accepted += o.attacker_accepted;
    attacker_rejected += o.attacker_rejected;
    attacker_taken += o.attacker_taken;
    forgeries_taken += o.forgeries_taken;
    untrusted_forgeries_taken += o.untrusted_forgeries_taken;
    replays_accepted += o.replays_accepted;
    attacker += o.attacker;
    attacker_active = attacker_active || o.attacker_active;
    rebooted = rebooted || o.rebooted;
    return *this;
  }
};

struct MissionConfig {
  System system = System::IdealLanding;
  int mission_drones = 4;  // 1 … swarm::kMaxMissionDrones (128)
  uint64_t seed = 1;
  ChannelParams channel{};
  // ADs are put down by hand — on their take-off points, or on the targets for ideal landing:
  // N(0, σ) per axis (assumed 5 cm). The automatic-landing EKF starts at the nominal point; the
  // self-localizing frame is tied to AD0's nominal point and the AD0→AD1 direction, so this error
  // reaches both; ideal-landing ADs announce the target.
  double placement_sigma_m = 0.05;
  // Every drone (AD or MD) is put down with its heading off by N(0, σ), which its EKF (starting at
  // yaw 0) does not know and the flow cannot observe: the UTIL drones' mocap heading at rest before
  // take-off was −1.11°, −0.79° and −2.54° (RMS 1.66°, eval/heading_drift,
  // tests/eval/heading_drift_test.cpp).
  double placement_yaw_sigma_rad = 1.7 * 0.017453292519943295;
  double ad_cruise_height_m = 0.5;
  double ad_speed_mps = 0.5;
  double circle_radius_m = 1.5;          // paper §V-A
  double circle_height_m = 0.8;
  double circle_mean_speed_mps = 0.95;
  double circle_duration_s = 30.0;
  uint32_t slot_us = 3000;               // paper §IV
  uint16_t asl_measurements_per_pair = 100;  // n_meas, paper §IV-C
  double survey_duration_s = 2.0;  // self-surveying: how long the landed ADs range among themselves
  // Self-surveying while serving (issue 15, item 2): every survey_interval_s the ADs pause
  // serving for survey_window_s of beacons, re-solve and announce a new version (0: off).
  double survey_interval_s = 5.0;
  double survey_window_s = 0.1;
  bool record_md_sensors = false;  // keep each MD's sensor streams (for --usd-logs)
  // Every drone's estimator switches motion model on a supervisor-like flying detector, as the
  // stock Crazyflie (DroneConfig::stock_flying_switch).
  bool stock_flying_switch = false;
  // The estimator profile each role's drones run (scenario key `estimator`,
  // sim/drone_estimator_profile.hpp): landloc's own, or the stock Crazyflie estimator's.
  est::EstimatorProfile md_estimator = est::EstimatorProfile::Landloc;
  est::EstimatorProfile ad_estimator = est::EstimatorProfile::Landloc;
  RangingConfig ranging{};         // scenario key `ranging` (issue 14); default: the paper's TDMA
  FaultConfig faults{};
  SecurityConfig security{};
};

struct AdOutcome {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();     // where it should land (global frame)
  Eigen::Vector3d landed = Eigen::Vector3d::Zero();     // where it really stands
  Eigen::Vector3d announced = Eigen::Vector3d::Zero();  // what it puts in its polls
  double uwb_power_w = 0.0;                             // mean while serving the MDs
  bool failed = false;                                  // died (FaultConfig): no landing/power figures
};

struct MdOutcome {
  std::vector<DroneSample> log;  // 100 Hz: truth, estimate, setpoint
  std::vector<RangeSample> range_log;  // every range handed to the EKF
  SensorRecord sensors;                // when MissionConfig::record_md_sensors
  std::vector<double> ranges_from_ad0_s;  // arrival times of the serving leader's (AD0's) ranges (round period)
  uint32_t ranges = 0;
  uint32_t tdoas = 0;        // TDoAs handed to the EKF (ranging mode tdoa)
  // Its estimator's per-anchor status at the end (est::AnchorStatus), for the anchor ids it heard.
  std::vector<std::pair<int, est::AnchorStatus>> anchor_status;
  uint32_t anchor_versions = 0;  // new versions of anchor positions it slewed to (self-surveying, MissionDroneRole)
  double uwb_power_w = 0.0;  // mean over the circle
  double eval_from_s = 0.0, eval_to_s = 0.0;  // its evaluation window (its own circle's cruise)
  bool joined_late = false;
};

struct MissionResult {
  std::string error;  // empty when the mission completed
  System system = System::IdealLanding;
  RangingMode ranging_mode = RangingMode::TdmaTwr;
  est::EstimatorProfile md_estimator = est::EstimatorProfile::Landloc;  // MissionConfig's, as run
  est::EstimatorProfile ad_estimator = est::EstimatorProfile::Landloc;
  std::vector<AdOutcome> ads;
  std::vector<MdOutcome> mds;
  double circle_from_s = 0.0, circle_to_s = 0.0;  // the evaluation window (cruise part of the circle)
  double serving_from_s = 0.0;  // when the ADs started serving the MDs
  int asl_leader = 0;  // index of the AD that led the self-localization (succession after a fault)
  bool asl_ran = false;
  bool survey_ran = false;  // self-surveying: the landed survey set the announced positions
  int survey_updates = 0;   // self-surveying: solutions announced while serving (versions after the first)
  double survey_update_max_m = 0.0;  // the largest move of an announced position by such an update
  swarm::AslTimings asl{};
  double sim_seconds = 0.0;
  SecurityOutcome security{};
};

MissionResult run_mission(const MissionConfig& config);

}  // namespace landloc::sim
