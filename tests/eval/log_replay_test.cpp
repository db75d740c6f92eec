// SPDX-License-Identifier: MIT
// core's estimator on the three real Crazyflie logs of shared/data (UTIL): bounds set from the
// first honest measurement plus a margin (README "Replay" has the figures).
#include "eval/log_replay.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/usd_log_reader.hpp"

namespace landloc::eval {
namespace {

const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util";

ReplayResult replay(const std::string& log, const std::string& survey, bool init_from_truth = false) {
  const auto read = io::read_usd_log_file(kUtil + "/" + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  ReplayConfig cfg;
  std::string error;
  EXPECT_TRUE(load_anchors_csv(kUtil + "/surveys/" + survey, &cfg.anchors, &error)) << error;
  cfg.init_from_truth = init_from_truth;
  return replay_log(read.log, cfg);
}

TEST(EvalReplay, Tdoa3FlightWithoutGroundTruthInitialisation) {
  const ReplayResult r = replay("tdoa3-flight-0425-traj13/0425-traj13", "anchors_0425.csv");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.mode, "tdoa");
  RecordProperty("rmse_xy_m", std::to_string(r.rmse_xy_m));
  RecordProperty("rmse_3d_m", std::to_string(r.rmse_3d_m));
  EXPECT_GT(r.evaluated, 10000u);  // 42 s airborne, pose at ≈ 278 Hz
  EXPECT_LT(r.rmse_xy_m, 0.25);   // measured 0.173 m (stock profile 0.200 m)
  EXPECT_LT(r.rmse_z_m, 0.06);    // measured 0.041 m (the ToF lever arm; without it 0.131 m)
  EXPECT_GT(r.rejected[static_cast<int>(est::Source::Tdoa)], 0u);  // the gross TDoA3 values
}

TEST(EvalReplay, Tdoa2Flight) {
  const ReplayResult r = replay("tdoa2-flight-0425-traj1/0425-traj1", "anchors_0425.csv");
  ASSERT_TRUE(r.error.empty()) << r.error;
  RecordProperty("rmse_xy_m", std::to_string(r.rmse_xy_m));
  EXPECT_LT(r.rmse_xy_m, 0.20);  // measured 0.145 m
  EXPECT_LT(r.rmse_z_m, 0.06);   // measured 0.039 m
}

TEST(EvalReplay, StaticTwrLogHorizontalErrorIsReportedAndBounded) {
  const ReplayResult r = replay("twr-static-0607-log00/log00", "anchors_0607.csv");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.mode, "twr");
  RecordProperty("rmse_xy_m", std::to_string(r.rmse_xy_m));
  // Never airborne: every pose sample is evaluated. The LPS ranges are 0.24–0.39 m short
  // (data/README §7); the replay removes the static-LOS pairs' −0.26 m (kLpsTwrOffsetM): measured
  // 0.046 m (0.272 m without the correction).
  EXPECT_GT(r.evaluated, 10000u);
  EXPECT_LT(r.rmse_xy_m, 0.07);
  EXPECT_GT(r.fused[static_cast<int>(est::Source::Range)], 5000u);
}

TEST(EvalReplay, TruthInitialisationIsAnOption) {
  const ReplayResult r = replay("tdoa2-flight-0425-traj1/0425-traj1", "anchors_0425.csv", true);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_LT(r.rmse_xy_m, 0.20);  // measured 0.120 m
}

TEST(EvalReplay, BadInputIsNamed) {
  std::map<int, Eigen::Vector3d> anchors;
  std::string error;
  EXPECT_FALSE(load_anchors_csv("/nonexistent.csv", &anchors, &error));
  EXPECT_NE(error.find("/nonexistent.csv"), std::string::npos);
  io::UsdLog empty;
  ReplayConfig cfg;
  EXPECT_FALSE(replay_log(empty, cfg).error.empty());
}

// An anchors file that lacks ids the log ranges to (a user giving only anchor 0 for an 8-anchor
// log): the ids are named and nothing is replayed; with drop_unknown_anchors the replay runs
// without them and says how many measurements that cost.
TEST(EvalReplay, AnchorIdsMissingFromTheAnchorsFileAreNamed) {
  io::UsdLog log;
  const auto f = io::VarType::F32;
  log.add_event({1, "estAcceleration", {{"acc.x", f}, {"acc.y", f}, {"acc.z", f}}});
  log.add_event({5, "estGyroscope", {{"gyro.x", f}, {"gyro.y", f}, {"gyro.z", f}}});
  log.add_event({3, "estDistance", {{"id", io::VarType::U8}, {"distance", f}}});
  for (uint64_t t = 1000; t <= 100000; t += 1000) {
    log.append(1, t, {0.0, 0.0, 1.0});
    log.append(5, t, {0.0, 0.0, 0.0});
    if (t % 10000 == 0) log.append(3, t, {static_cast<double>(t / 10000 % 3 == 0 ? 0 : (t / 10000 % 3 == 1 ? 3 : 5)), 2.0});
  }
  ReplayConfig cfg;
  cfg.anchors[0] = {1.0, 1.0, 1.0};
  const ReplayResult r = replay_log(log, cfg);
  EXPECT_NE(r.error.find("anchor ids 3, 5"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("--drop-unknown-anchors"), std::string::npos) << r.error;
  cfg.drop_unknown_anchors = true;
  const ReplayResult d = replay_log(log, cfg);
  ASSERT_TRUE(d.error.empty()) << d.error;
  EXPECT_EQ(d.unknown_anchor_ids, (std::vector<int>{3, 5}));
  EXPECT_EQ(d.dropped_unknown_anchor, 7u);  // of the 10 ranges, ids 3 and 5: t = 10, 20, 40, 50, 70, 80, 100 ms
  EXPECT_EQ(d.fused[static_cast<int>(est::Source::Range)] + d.rejected[static_cast<int>(est::Source::Range)], 3u);
}

}  // namespace
}  // namespace landloc::eval
