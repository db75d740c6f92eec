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

TEST(EvalSimLog, ASimulatedFlightReplaysLikeTheOnlineRun) {
  sim::MissionConfig c;
  c.system = sim::System::IdealLanding;
  c.mission_drones = 2;
  c.circle_duration_s = 8.0;
  c.record_md_sensors = true;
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

  // Replay with the on-line drone's settings: full-accelerometer model, its range σ, the
  // anchors as the MD received them, the estimate compared at the pose, the same unknown start.
  eval::ReplayConfig cfg;
  for (const auto& r : md.range_log) cfg.anchors[r.anchor_id] = r.anchor_m.cast<double>();
  cfg.tag_offset_m.setZero();
  cfg.estimator = est::EstimatorConfig{};
  cfg.range_std_m = 0.13f;  // sim/drone.hpp
  cfg.initial_xy_std_m = 2.0;
  const eval::ReplayResult r = eval::replay_log(log, cfg);
  ASSERT_TRUE(r.error.empty()) << r.error;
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
  RecordProperty("online_vs_replay_rms_m", std::to_string(rms_difference));
  RecordProperty("replay_rmse_xy_m", std::to_string(r.rmse_xy_m));
  // Float tolerance: the log rounds gyro/accelerometer through deg/s and g in float32 and ToF to
  // whole mm, and it does not carry the on-line zero-velocity updates on the floor; by the circle
  // those traces are gone (measured: 0.04 mm RMS).
  EXPECT_LT(rms_difference, 1e-3);
  EXPECT_LT(r.rmse_xy_m, 0.15);
}

}  // namespace
}  // namespace landloc
