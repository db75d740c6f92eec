// SPDX-License-Identifier: MIT
// The real Flow deck against the flow model (core's mm_flow) fed with mocap motion, and the
// logged-record interval: the numbers behind the simulated flow sensor's noise and the replay's
// flow σ (sim/sensors/flow_sensor.hpp, eval/log_replay.hpp).
#include "eval/flow_residuals.hpp"

#include <gtest/gtest.h>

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
  const FlowResidualStats s = flow_residuals(io::usd_log_of(r.mds[0].sensors, r.mds[0].range_log), cfg, 0.0);
  ASSERT_TRUE(s.error.empty()) << s.error;
  for (int ax = 0; ax < 2; ++ax) {
    EXPECT_NEAR(s.slope[ax], 1.0, 0.1) << "axis " << ax;
    EXPECT_NEAR(s.residual_sigma[ax], 0.135, 0.04) << "axis " << ax;
  }
}

}  // namespace
}  // namespace landloc::eval
