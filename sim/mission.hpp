// SPDX-License-Identifier: MIT
// One experiment of the paper (§V), end to end in simulation: anchor-drones get to their landing
// points in one of the three systems (or six fixed LPS anchors stand there), then the
// mission-drones fly the circle localizing on UWB ranges from them. Every drone flies on its own
// EKF; anchor positions reach the mission-drones only through the ranging frames.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/swarm/asl/asl_role.hpp"
#include "sim/drone.hpp"
#include "sim/uwb/channel_model.hpp"

namespace landloc::sim {

enum class System : uint8_t { IdealLanding, AutomaticLanding, SelfLocalizing, Lps };
const char* to_string(System s);

struct MissionConfig {
  System system = System::IdealLanding;
  int mission_drones = 4;  // 1 … 16
  uint64_t seed = 1;
  ChannelParams channel{};
  // ADs are put down by hand at their take-off points: N(0, σ) per axis (assumed 5 cm). The
  // automatic-landing EKF starts at the nominal point; the self-localizing frame is tied to AD0's
  // nominal point and the AD0→AD1 direction, so this error reaches both.
  double placement_sigma_m = 0.05;
  double ad_cruise_height_m = 0.5;
  double ad_speed_mps = 0.5;
  double circle_radius_m = 1.5;          // paper §V-A
  double circle_height_m = 0.8;
  double circle_mean_speed_mps = 0.95;
  double circle_duration_s = 30.0;
  uint32_t slot_us = 3000;               // paper §IV
  uint16_t asl_measurements_per_pair = 100;  // n_meas, paper §IV-C
  bool record_md_sensors = false;  // keep each MD's sensor streams (for --usd-logs)
};

struct AdOutcome {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();     // where it should land (global frame)
  Eigen::Vector3d landed = Eigen::Vector3d::Zero();     // where it really stands
  Eigen::Vector3d announced = Eigen::Vector3d::Zero();  // what it puts in its polls
  double uwb_power_w = 0.0;                             // mean while serving the MDs
};

struct MdOutcome {
  std::vector<DroneSample> log;  // 100 Hz: truth, estimate, setpoint
  std::vector<RangeSample> range_log;  // every range handed to the EKF
  SensorRecord sensors;                // when MissionConfig::record_md_sensors
  std::vector<double> ranges_from_ad0_s;  // arrival times of AD0's ranges (round period)
  uint32_t ranges = 0;
  double uwb_power_w = 0.0;  // mean over the circle
};

struct MissionResult {
  std::string error;  // empty when the mission completed
  System system = System::IdealLanding;
  std::vector<AdOutcome> ads;
  std::vector<MdOutcome> mds;
  double circle_from_s = 0.0, circle_to_s = 0.0;  // the evaluation window (cruise part of the circle)
  bool asl_ran = false;
  swarm::AslTimings asl{};
  double sim_seconds = 0.0;
};

MissionResult run_mission(const MissionConfig& config);

}  // namespace landloc::sim
