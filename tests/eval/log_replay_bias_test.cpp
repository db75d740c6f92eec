// SPDX-License-Identifier: MIT
// The optional bias states (est::BiasStateConfig) on the three real Crazyflie logs, each replayed
// with and without; one setting for all logs (the replay's defaults: ToF lever arm, TWR offset
// correction, Huber k 1.0). Bounds: the first honest measurement plus a margin
// (README "Replay" has the table). Where a feature makes a log worse, that is asserted too, so the
// README's "does not help" stays true.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "eval/log_replay.hpp"
#include "io/usd_log_reader.hpp"

namespace landloc::eval {
namespace {

const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util";
const char* kTdoa3 = "tdoa3-flight-0425-traj13/0425-traj13";
const char* kTdoa2 = "tdoa2-flight-0425-traj1/0425-traj1";
const char* kLog00 = "twr-static-0607-log00/log00";

ReplayResult replay(const std::string& log, const std::function<void(ReplayConfig&)>& setup) {
  const auto read = io::read_usd_log_file(kUtil + "/" + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  ReplayConfig cfg;
  std::string error;
  const std::string survey = log == kLog00 ? "anchors_0607.csv" : "anchors_0425.csv";  // data/README §3
  EXPECT_TRUE(load_anchors_csv(kUtil + "/surveys/" + survey, &cfg.anchors, &error)) << error;
  setup(cfg);
  const ReplayResult r = replay_log(read.log, cfg);
  EXPECT_TRUE(r.error.empty()) << r.error;
  return r;
}

void off(ReplayConfig&) {}
// What `landloc replay --range-bias` runs: the states start at 0 about the TWR offset correction
// (kLpsTwrOffsetM, from the static-LOS anchor pairs) that the replay applies by default.
void range_bias(ReplayConfig& c) { c.estimator.bias.range = true; }
void accel_bias(ReplayConfig& c) { c.estimator.bias.accel = true; }
void full_accel(ReplayConfig& c) { c.use_full_accelerometer(); }
void full_accel_with_bias(ReplayConfig& c) {
  full_accel(c);
  accel_bias(c);
}

TEST(EvalReplayBias, StaticTwrLogRangeBias) {
  const ReplayResult without = replay(kLog00, off), with = replay(kLog00, range_bias);
  RecordProperty("rmse_xy_without_m", std::to_string(without.rmse_xy_m));
  RecordProperty("rmse_xy_with_m", std::to_string(with.rmse_xy_m));
  EXPECT_NEAR(without.rmse_xy_m, 0.046, 0.005);  // the defaults' figure (README)
  EXPECT_LT(with.rmse_xy_m, 0.06);               // measured 0.044 m
  EXPECT_LT(with.rmse_z_m, 0.08);                // measured 0.067 m (z comes from the ToF)
  // Each anchor's estimated bias of the logged range (offset + state) near its median residual of
  // data/README §7 (computed from the mocap; used here only to check, not to set anything).
  const std::map<int, double> median = {{0, -0.260}, {1, -0.299}, {3, -0.301}, {4, -0.267}, {6, -0.390}, {7, -0.237}};
  for (const auto& [id, m] : median) {
    ASSERT_EQ(with.range_bias_m.count(id), 1u);
    EXPECT_NEAR(with.range_bias_m.at(id), m, 0.12) << "anchor " << id;
  }
}

TEST(EvalReplayBias, StaticTwrLogRangeBiasWithoutTheCalibratedOffsetDoesNotFindIt) {
  // No offset correction: on a static log one position plus one bias per anchor fit any ranges
  // (data/README §3), so the states cannot find the common offset themselves.
  const ReplayResult none = replay(kLog00, [](ReplayConfig& c) { c.twr_offset_m = 0.0f; });
  const ReplayResult states = replay(kLog00, [](ReplayConfig& c) {
    c.twr_offset_m = 0.0f;
    c.estimator.bias.range = true;
  });
  EXPECT_GT(none.rmse_xy_m, 0.2);   // measured 0.272 m (with the offset 0.046 m)
  EXPECT_GT(states.rmse_xy_m, 0.15);  // measured 0.188 m
  EXPECT_LT(states.rmse_xy_m, 0.25);
}

TEST(EvalReplayBias, TdoaFlightsRangeBias) {
  const ReplayResult t3 = replay(kTdoa3, range_bias), t2 = replay(kTdoa2, range_bias);
  RecordProperty("tdoa3_rmse_xy_m", std::to_string(t3.rmse_xy_m));
  RecordProperty("tdoa2_rmse_xy_m", std::to_string(t2.rmse_xy_m));
  EXPECT_LT(t3.rmse_xy_m, 0.16);  // measured 0.148 m (defaults 0.173 m): helps
  EXPECT_LT(t3.rmse_z_m, 0.06);   // measured 0.041 m
  EXPECT_GT(t2.rmse_xy_m, 0.18);  // measured 0.274 m (defaults 0.145 m): hurts TDoA2
  EXPECT_LT(t2.rmse_xy_m, 0.33);
  EXPECT_LT(t2.rmse_z_m, 0.06);   // measured 0.039 m
}

TEST(EvalReplayBias, AccelBiasWithTheThrustAxisModelChangesLittle) {
  const ReplayResult t3 = replay(kTdoa3, accel_bias), t2 = replay(kTdoa2, accel_bias), l0 = replay(kLog00, accel_bias);
  EXPECT_NEAR(t3.rmse_xy_m, 0.173, 0.01);  // defaults 0.173 m
  EXPECT_NEAR(t2.rmse_xy_m, 0.146, 0.01);  // defaults 0.145 m
  EXPECT_NEAR(l0.rmse_xy_m, 0.046, 0.01);  // defaults 0.046 m
  EXPECT_LT(std::abs(t3.accel_bias_mps2.z()), 0.2);  // within its prior σ
}

TEST(EvalReplayBias, AccelBiasKeepsTheFullAccelerometerModelFromDivergingButNotBetterThanThrustAxis) {
  const ReplayResult t2_full = replay(kTdoa2, full_accel), t2_bias = replay(kTdoa2, full_accel_with_bias);
  const ReplayResult t3_full = replay(kTdoa3, full_accel), t3_bias = replay(kTdoa3, full_accel_with_bias);
  const ReplayResult l0_bias = replay(kLog00, full_accel_with_bias);
  RecordProperty("tdoa2_full_xy_m", std::to_string(t2_full.rmse_xy_m));
  RecordProperty("tdoa2_full_bias_xy_m", std::to_string(t2_bias.rmse_xy_m));
  EXPECT_GT(t2_full.rmse_xy_m, 2.0);   // measured 8.55 m: diverges
  EXPECT_LT(t2_bias.rmse_xy_m, 0.50);  // measured 0.425 m
  EXPECT_GT(t2_bias.rmse_xy_m, 0.20);  // still far worse than thrust-axis (0.145 m)
  EXPECT_LT(t3_bias.rmse_xy_m, 0.21);  // measured 0.194 m (full 0.202, thrust-axis 0.173)
  EXPECT_LT(t3_full.rmse_xy_m, 0.22);  // measured 0.202 m
  EXPECT_GT(t3_full.rmse_xy_m, 0.18);
  EXPECT_LT(l0_bias.rmse_xy_m, 0.06);  // measured 0.048 m
  // In flight the fitted horizontal "bias" is metres per second squared, not a sensor offset
  // (≈ 20 mg): what the full model misses there is not a constant.
  EXPECT_GT(t2_bias.accel_bias_mps2.head<2>().norm(), 0.5);
}

// The ToF lever arm (on by default): the ToF reads from the deck, the estimate is the tag antenna
// (tag_offset_m.z = 0.0908 m above the body origin, UTIL's value). Without it z is 0.13–0.16 m off;
// with it xy is 7–9 mm worse (measured; not understood), 3d better on every log.
TEST(EvalReplayBias, TofLeverArmRemovesMostOfTheHeightError) {
  const auto no_arm = [](ReplayConfig& c) { c.tof_from_tag = false; };
  const ReplayResult t3 = replay(kTdoa3, off), t2 = replay(kTdoa2, off), l0 = replay(kLog00, off);
  const ReplayResult t3n = replay(kTdoa3, no_arm), t2n = replay(kTdoa2, no_arm), l0n = replay(kLog00, no_arm);
  EXPECT_LT(t3.rmse_z_m, 0.06);   // measured 0.041 m (without 0.131 m)
  EXPECT_LT(t2.rmse_z_m, 0.06);   // measured 0.039 m (without 0.129 m)
  EXPECT_LT(l0.rmse_z_m, 0.09);   // measured 0.067 m (without 0.157 m)
  EXPECT_GT(t3n.rmse_z_m, 0.11);
  EXPECT_GT(t2n.rmse_z_m, 0.11);
  EXPECT_GT(l0n.rmse_z_m, 0.13);
  EXPECT_LT(t3.rmse_xy_m, 0.19);  // measured 0.173 m (without 0.164 m)
  EXPECT_LT(t2.rmse_xy_m, 0.16);  // measured 0.145 m (without 0.137 m)
  EXPECT_LT(l0.rmse_xy_m, 0.06);  // measured 0.046 m (without 0.039 m)
  EXPECT_LT(t3.rmse_3d_m, t3n.rmse_3d_m);
  EXPECT_LT(t2.rmse_3d_m, t2n.rmse_3d_m);
  EXPECT_LT(l0.rmse_3d_m, l0n.rmse_3d_m);
  EXPECT_LT(l0.rmse_3d_m, 0.10);  // measured 0.081 m (stock profile 0.244 m)
}

}  // namespace
}  // namespace landloc::eval
