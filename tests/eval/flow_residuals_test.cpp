// SPDX-License-Identifier: MIT
// The real Flow deck against the flow model (core's mm_flow) fed with mocap motion, and the
// logged-record interval: the numbers behind the simulated flow sensor's noise and the replay's
// flow σ (sim/sensors/flow_sensor.hpp, eval/log_replay.hpp).
#include "eval/flow_residuals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/sim_log/sim_usd_log.hpp"
#include "io/usd_log_reader.hpp"
#include "sim/mission.hpp"

namespace landloc::eval {
namespace {

const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util/";

FlowResidualStats real(const std::string& log) {
  const auto read = io::read_usd_log_file(kUtil + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  return flow_residuals(read.log, ReplayConfig{});
}

void expect_like_the_model(const FlowResidualStats& s) {
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_GT(s.samples, 3000u);
  for (int ax = 0; ax < 2; ++ax) {
    ::testing::Test::RecordProperty("slope_" + std::to_string(ax), std::to_string(s.slope[ax]));
    ::testing::Test::RecordProperty("sigma_" + std::to_string(ax), std::to_string(s.residual_sigma[ax]));
    // Measured slopes 1.007–1.022: the model's constants and the replay's axis mapping hold.
    EXPECT_NEAR(s.slope[ax], 1.0, 0.05) << "axis " << ax;
    // Measured σ 0.120–0.153 (what the simulator and the replay take, 0.135).
    EXPECT_NEAR(s.residual_sigma[ax], 0.135, 0.03) << "axis " << ax;
  }
}

TEST(FlowResiduals, Tdoa3FlightFollowsTheModel) { expect_like_the_model(real("tdoa3-flight-0425-traj13/0425-traj13")); }
TEST(FlowResiduals, Tdoa2FlightFollowsTheModel) { expect_like_the_model(real("tdoa2-flight-0425-traj1/0425-traj1")); }

// The logger drops estFlow records (21 % of the intervals are 20–50 ms) while each record still
// covers one 10 ms reading: taking the gap as its interval made the flow read 0.77–0.81 of the
// motion. The record interval rule undoes that.
TEST(FlowResiduals, ALoggedGapIsOneReadingNotSeveral) {
  const auto read = io::read_usd_log_file(kUtil + "tdoa3-flight-0425-traj13/0425-traj13");
  ASSERT_TRUE(read.ok());
  const io::EventLog* flow = read.log.find("estFlow");
  ASSERT_NE(flow, nullptr);
  EXPECT_NEAR(median_flow_gap_s(*flow), 0.010, 0.0005);
  EXPECT_DOUBLE_EQ(flow_record_interval_s(0.0102, 0.010), 0.0102);
  EXPECT_DOUBLE_EQ(flow_record_interval_s(0.020, 0.010), 0.010);
  EXPECT_DOUBLE_EQ(flow_record_interval_s(0.040, 0.010), 0.010);
}

// Near the floor with the motors running (take-off, the landing's last second) the deck keeps
// reporting, far from what an estimator flooring the height at 0.1 m expects: each episode would
// move such an estimator by several centimetres (README "Checked against real data"). These are
// the numbers behind the simulated deck's near-ground error (sim/sensors/flow_sensor.hpp).
NearGroundFlowStats near_ground(const std::string& log) {
  const auto read = io::read_usd_log_file(kUtil + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  return near_ground_flow(read.log, ReplayConfig{});
}

TEST(FlowNearGround, TheRealDeckMisleadsAFlooredEstimatorAtTakeOffAndLanding) {
  double motion_ss = 0, sigma_ss = 0;
  int episodes = 0;
  for (const char* log : {"tdoa3-flight-0425-traj13/0425-traj13", "tdoa2-flight-0425-traj1/0425-traj1"}) {
    const NearGroundFlowStats s = near_ground(log);
    ASSERT_TRUE(s.error.empty()) << s.error;
    ASSERT_EQ(s.episodes.size(), 2u) << log;  // the take-off and the landing
    EXPECT_LT(s.episodes[0].from_s, 2.0);
    EXPECT_GT(s.episodes[1].from_s, 40.0);
    for (const auto& e : s.episodes) {
      EXPECT_GT(e.duration_s, 0.4);
      EXPECT_LT(e.duration_s, 1.5);
      ::testing::Test::RecordProperty("episode_" + std::to_string(episodes++),
                                      std::to_string(e.duration_s) + " s, " + std::to_string(e.spurious_motion_m[0]) + " / " +
                                          std::to_string(e.spurious_motion_m[1]) + " m");
    }
    motion_ss += s.spurious_motion_rms_m * s.spurious_motion_rms_m;
    sigma_ss += 0.5 * (s.error_sigma[0] * s.error_sigma[0] + s.error_sigma[1] * s.error_sigma[1]);
    EXPECT_GT(s.lag1_correlation, 0.3);  // not white: measured 0.5
  }
  const double motion_rms = std::sqrt(motion_ss / 2), sigma = std::sqrt(sigma_ss / 2);
  ::testing::Test::RecordProperty("spurious_motion_rms_m", std::to_string(motion_rms));
  ::testing::Test::RecordProperty("error_sigma", std::to_string(sigma));
  EXPECT_NEAR(motion_rms, 0.055, 0.02);  // per axis and episode; measured 0.040–0.068 m
  EXPECT_NEAR(sigma, 1.1, 0.3);          // per reading, estimator units (in flight: 0.135)
}

// The simulated Flow deck, through the same analysis: slope near 1 (its per-drone scale error is
// a few %), σ near the real one.
TEST(FlowResiduals, TheSimulatedFlowDeckLooksLikeTheRealOne) {
  sim::MissionConfig c;
  c.system = sim::System::IdealLanding;
  c.circle_duration_s = 15.0;
  c.record_md_sensors = true;
  const sim::MissionResult r = sim::run_mission(c);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ReplayConfig cfg;
  cfg.tag_offset_m.setZero();
  // The simulated pose is the mocap origin, this far above the point the deck measures from.
  const double deck_below = sim::DroneConfig{}.mocap_origin_above_body_m;
  const FlowResidualStats s = flow_residuals(io::usd_log_of(r.mds[0].sensors, r.mds[0].range_log), cfg, deck_below);
  ASSERT_TRUE(s.error.empty()) << s.error;
  for (int ax = 0; ax < 2; ++ax) {
    EXPECT_NEAR(s.slope[ax], 1.0, 0.1) << "axis " << ax;
    EXPECT_NEAR(s.residual_sigma[ax], 0.135, 0.04) << "axis " << ax;
  }
}

}  // namespace
}  // namespace landloc::eval
