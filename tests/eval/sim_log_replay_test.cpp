// SPDX-License-Identifier: MIT
// A simulated flight written as a Crazyflie uSD log (--usd-logs) reads back with the real logs'
// events and units, and replaying it through the estimator retraces the on-line estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "eval/log_replay.hpp"
#include "io/sim_log/sim_usd_log.hpp"
#include "io/usd_log_reader.hpp"
#include "io/usd_log_writer.hpp"
#include "sim/mission.hpp"

namespace landloc {
namespace {

// Flies a short mission, writes MD 0's uSD log, reads it back and replays it as the drone ran.
// `profile`: the MDs' estimator profile, replayed with `replay --profile`'s settings.
void expect_replay_retraces_the_online_estimate(bool stock_flying_switch,
                                                est::EstimatorProfile profile = est::EstimatorProfile::Landloc) {
  sim::MissionConfig c;
  c.md_estimator = profile;
  c.system = sim::System::IdealLanding;
  c.mission_drones = 2;
  c.circle_duration_s = 8.0;
  c.record_md_sensors = true;
  c.stock_flying_switch = stock_flying_switch;
  const sim::MissionResult m = sim::run_mission(c);
  ASSERT_TRUE(m.error.empty()) << m.error;
  const sim::MdOutcome& md = m.mds[0];

  std::vector<uint8_t> bytes;
  ASSERT_FALSE(io::encode_usd_log(io::usd_log_of(md.sensors, md.range_log), bytes));
  const io::ReadResult read = io::read_usd_log(bytes);
  ASSERT_TRUE(read.ok()) << read.error.message;
  const io::UsdLog& log = read.log;
  ASSERT_NE(log.find("estGyroscope"), nullptr);
  EXPECT_EQ(log.find("estGyroscope")->size(), md.sensors.imu.size());
  EXPECT_EQ(log.find("estDistance")->size(), md.range_log.size());
  // Units of the real logs: the accelerometer reads ≈ +1 g on z at rest, ToF in mm.
  EXPECT_NEAR((*log.column("estAcceleration", "acc.z"))[0], 1.0, 0.05);
  EXPECT_NEAR((*log.column("estTOF", "range.zrange"))[0], md.sensors.tof[0].second.distance_m * 1e3, 0.51);

  // The flying state: in the log when the drone switched models (first on the ground, then the
  // take-off, then the landing 2 s after the motors stopped, if the log lasts that long).
  const io::EventLog* flying = log.find("supervisor");
  if (stock_flying_switch) {
    ASSERT_NE(flying, nullptr);
    const auto& v = *flying->column("sys.isFlying");
    ASSERT_GE(v.size(), 2u);
    EXPECT_EQ(v[0], 0.0);
    EXPECT_EQ(v[1], 1.0);
  } else {
    EXPECT_EQ(flying, nullptr);
  }

  // Replay with the on-line drone's settings: its motion models (from the log's flying state, or
  // the full-accelerometer model throughout), its range σ, the anchors as the MD received them,
  // the estimate compared at the pose, the same unknown start.
  eval::ReplayConfig cfg;
  for (const auto& r : md.range_log) cfg.anchors[r.anchor_id] = r.anchor_m.cast<double>();
  cfg.tag_offset_m.setZero();
  if (profile == est::EstimatorProfile::Landloc) {
    cfg.estimator = est::EstimatorConfig{};
    if (!stock_flying_switch) cfg.use_full_accelerometer();
    cfg.range_std_m = 0.13f;  // sim/drone.hpp
    cfg.flow_std_px = 0.135f;
    cfg.twr_offset_m = 0.0f;  // the simulated ranges carry no LPS offset
  } else {
    cfg.use_profile(profile);  // what `landloc replay --profile` runs
  }
  cfg.initial_xy_std_m = 2.0;
  const eval::ReplayResult r = eval::replay_log(log, cfg);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.flying_from_log, stock_flying_switch);
  // Compare with the on-line estimate at the same instants (both logged at 100 Hz) over the circle.
  std::map<long long, Eigen::Vector3d> online;
  for (const auto& s : md.log) online[std::llround(s.t_s * 1e3)] = s.estimate;
  const double t0 = md.sensors.imu.front().first;  // the replay's clock starts at the first record
  double sq = 0;
  int n = 0;
  for (const auto& s : r.samples) {
    const double t = s.t_s + t0;
    if (t < m.circle_from_s || t > m.circle_to_s) continue;
    const auto it = online.find(std::llround(t * 1e3));
    if (it == online.end()) continue;
    sq += (s.estimate - it->second).squaredNorm();
    ++n;
  }
  ASSERT_GT(n, 300);
  const double rms_difference = std::sqrt(sq / n);
  ::testing::Test::RecordProperty("online_vs_replay_rms_m", std::to_string(rms_difference));
  ::testing::Test::RecordProperty("replay_rmse_xy_m", std::to_string(r.rmse_xy_m));
  // Float tolerance: the log rounds gyro/accelerometer through deg/s and g in float32 and ToF to
  // whole mm, and it does not carry the on-line zero-velocity updates on the floor; by the circle
  // those traces are gone (measured: 0.04 mm RMS). The stock profile: 7.8 mm, steady over the
  // circle (6.2–8.1 mm at 1 s steps), not isolated; the stock filter predicts on a fixed 10 ms grid
  // and fuses on a state up to 10 ms old (no predict-before-update), so it keeps what the log does
  // not carry exactly (the replay skips the first flow record after a gap, e.g. at take-off; the
  // log rounds times to whole µs) where landloc's filter, predicting to the measurement, does not.
  EXPECT_LT(rms_difference, profile == est::EstimatorProfile::Landloc ? 1e-3 : 0.015);
  EXPECT_LT(r.rmse_xy_m, 0.15);
}

TEST(EvalSimLog, ASimulatedFlightReplaysLikeTheOnlineRun) { expect_replay_retraces_the_online_estimate(false); }

// With the stock switch of motion model the log carries the flying state and the replay follows it.
TEST(EvalSimLog, AFlyingSwitchingFlightReplaysLikeTheOnlineRun) { expect_replay_retraces_the_online_estimate(true); }

// MDs on the stock profile (scenario key `estimator`) run the filter `replay --profile
// crazyflie-stock` runs: the flying switch (the profile turns it on), the σ's, the outlier rule.
TEST(EvalSimLog, AStockProfileFlightReplaysLikeReplayProfileStock) {
  expect_replay_retraces_the_online_estimate(true, est::EstimatorProfile::CrazyflieStock);
}

}  // namespace
}  // namespace landloc
