// SPDX-License-Identifier: MIT
// Dead reckoning on IMU, flow and ToF (what an automatic-landing AD flies on), measured the same
// way on the real UTIL flights and on a simulated flight's uSD log (README "Checked against real
// data"): a few centimetres per metre flown on both. Before the replay counted a dropped logger
// record as one 10 ms reading (eval/log_replay.hpp), the real flights seemed to drift 0.16–0.18 m/m.
#include "eval/dead_reckoning.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/sim_log/sim_usd_log.hpp"
#include "io/usd_log_reader.hpp"
#include "sim/mission.hpp"

namespace landloc::eval {
namespace {

const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util/";

double real_drift(const std::string& log, est::EstimatorProfile profile = est::EstimatorProfile::Landloc) {
  const auto read = io::read_usd_log_file(kUtil + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  // Without the ToF lever arm: the estimate then tracks the flow deck's height, which the flow
  // model divides by (with the arm it tracks the tag, 0.09 m higher, and the flow reads ≈ 10 % slow
  // at 1 m: drift 0.058 / 0.054 per metre instead). The stock profiles take the ToF as logged anyway.
  ReplayConfig cfg;
  cfg.use_profile(profile);
  cfg.tof_from_tag = false;
  const auto w = dead_reckoning_drift(read.log, cfg, 6.0, 1.0);
  EXPECT_GT(w.size(), 25u);
  return drift_per_metre(w);
}

TEST(DeadReckoning, RealFlightsDriftAFewCentimetresPerMetre) {
  const double d3 = real_drift("tdoa3-flight-0425-traj13/0425-traj13");
  const double d2 = real_drift("tdoa2-flight-0425-traj1/0425-traj1");
  ::testing::Test::RecordProperty("tdoa3_drift_per_m", std::to_string(d3));
  ::testing::Test::RecordProperty("tdoa2_drift_per_m", std::to_string(d2));
  EXPECT_NEAR(d3, 0.043, 0.015);  // measured 0.043 (6 s windows, 3.6 m flown on average)
  EXPECT_NEAR(d2, 0.033, 0.015);  // measured 0.033
}

TEST(DeadReckoning, TheSimulatedCrazyflieDriftsAlike) {
  sim::MissionConfig c;
  c.system = sim::System::IdealLanding;
  c.circle_duration_s = 20.0;
  c.record_md_sensors = true;
  const sim::MissionResult r = sim::run_mission(c);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ReplayConfig cfg;
  cfg.tag_offset_m.setZero();  // horizontal drift only: the pose's height offset does not matter
  const io::UsdLog log = io::usd_log_of(r.mds[0].sensors, r.mds[0].range_log);
  const auto w = dead_reckoning_drift(log, cfg, 6.0, 1.0);
  ASSERT_GT(w.size(), 10u);
  const double d = drift_per_metre(w);
  ::testing::Test::RecordProperty("sim_drift_per_m", std::to_string(d));
  EXPECT_GT(d, 0.02);   // it does drift: the flow and IMU models are not perfect
  EXPECT_LT(d, 0.10);   // measured 0.063 (its flow scale error is drawn, σ 3 %; the real drone's is 1–2 %)
}


// MD 0 of a 20 s ideal-landing mission flown on `profile`, its uSD log replayed with that profile.
double simulated_drift(est::EstimatorProfile profile, uint64_t seed) {
  sim::MissionConfig c;
  c.system = sim::System::IdealLanding;
  c.circle_duration_s = 20.0;
  c.record_md_sensors = true;
  c.seed = seed;
  c.md_estimator = profile;
  const sim::MissionResult r = sim::run_mission(c);
  EXPECT_TRUE(r.error.empty()) << r.error;
  ReplayConfig cfg;
  cfg.use_profile(profile);
  cfg.tag_offset_m.setZero();
  const io::UsdLog log = io::usd_log_of(r.mds[0].sensors, r.mds[0].range_log);
  const auto w = dead_reckoning_drift(log, cfg, 6.0, 1.0);
  EXPECT_GT(w.size(), 10u);
  return drift_per_metre(w);
}

// The same windows with the stock estimator's settings (replay --profile crazyflie-stock: flow σ 2
// raw counts, stock process noise, the thrust-axis model; the UTIL logs carry no flying state, so
// it flies throughout, and the simulated log's own switch puts it in the air for these windows):
// the simulated IMU, flow and airframe drift as the real ones do (issue 16 item 3), at about twice
// landloc's drift on both (the flow σ 0.2 against the measured 0.135 weighs the flow less).
TEST(DeadReckoning, UnderTheStockProfileTheSimulatedCrazyflieDriftsLikeTheRealOnes) {
  const double d3 = real_drift("tdoa3-flight-0425-traj13/0425-traj13", est::EstimatorProfile::CrazyflieStock);
  const double d2 = real_drift("tdoa2-flight-0425-traj1/0425-traj1", est::EstimatorProfile::CrazyflieStock);
  const double s1 = simulated_drift(est::EstimatorProfile::CrazyflieStock, 1);
  const double s2 = simulated_drift(est::EstimatorProfile::CrazyflieStock, 2);
  ::testing::Test::RecordProperty("stock_tdoa3_drift_per_m", std::to_string(d3));
  ::testing::Test::RecordProperty("stock_tdoa2_drift_per_m", std::to_string(d2));
  ::testing::Test::RecordProperty("stock_sim_drift_per_m", std::to_string(s1) + " " + std::to_string(s2));
  EXPECT_NEAR(d3, 0.094, 0.02);  // measured 0.094
  EXPECT_NEAR(d2, 0.089, 0.02);  // measured 0.089
  // Measured 0.090 / 0.119 (seeds 1, 2): within the real pair's range give or take a third.
  const double real = 0.5 * (d3 + d2);
  EXPECT_GT(0.5 * (s1 + s2), 0.67 * real);
  EXPECT_LT(0.5 * (s1 + s2), 1.5 * real);
}

}  // namespace
}  // namespace landloc::eval
