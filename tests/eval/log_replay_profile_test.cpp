// SPDX-License-Identifier: MIT
// `replay --profile crazyflie-stock | crazyflie-general-purpose` on the three shared UTIL logs.
// The reference figures are crazyflie-firmware's own kalman_core (2a18fc29) compiled on the host
// and fed the same log the same way (README "Stock profiles"); the profile must stay within 1 cm
// of them. Measured: stock 0.200 / 0.237 / 0.187 m xy vs kalman_core 0.196 / 0.236 / 0.186 m.
#include <gtest/gtest.h>

#include <string>

#include "eval/log_replay.hpp"
#include "io/usd_log_reader.hpp"

namespace landloc::eval {
namespace {

const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util";

ReplayResult replay(const std::string& log, const std::string& survey, est::EstimatorProfile p) {
  const auto read = io::read_usd_log_file(kUtil + "/" + log);
  EXPECT_TRUE(read.ok()) << read.error.message;
  ReplayConfig cfg;
  std::string error;
  EXPECT_TRUE(load_anchors_csv(kUtil + "/surveys/" + survey, &cfg.anchors, &error)) << error;
  cfg.use_profile(p);
  return replay_log(read.log, cfg);
}

struct Case {
  const char* log;
  const char* survey;
  double kalman_core_xy_m;  // stock build, host kalman_core
  double kalman_core_gp_xy_m;  // general-purpose build
};
const Case kCases[] = {
    {"tdoa3-flight-0425-traj13/0425-traj13", "anchors_0425.csv", 0.1963, 0.2962},
    {"tdoa2-flight-0425-traj1/0425-traj1", "anchors_0425.csv", 0.2360, 0.4699},
    {"twr-static-0607-log00/log00", "anchors_0607.csv", 0.1864, 0.1860},
};

TEST(EvalReplayProfile, StockProfileMatchesTheFirmwaresKalmanCoreWithinOneCentimetre) {
  for (const Case& c : kCases) {
    const ReplayResult r = replay(c.log, c.survey, est::EstimatorProfile::CrazyflieStock);
    ASSERT_TRUE(r.error.empty()) << r.error;
    RecordProperty(std::string("rmse_xy_m_") + c.survey, std::to_string(r.rmse_xy_m));
    EXPECT_NEAR(r.rmse_xy_m, c.kalman_core_xy_m, 0.01) << c.log;
  }
}

TEST(EvalReplayProfile, GeneralPurposeBuildRunsTheGroundModelThroughout) {
  // Full accelerometer in flight: worse on both flights than the stock build (kalman_core too);
  // the static log does not move, so both builds agree there. On traj1 the drifting model
  // magnifies the small differences from kalman_core: 0.501 vs 0.470 m (README).
  for (const Case& c : kCases) {
    const ReplayResult r = replay(c.log, c.survey, est::EstimatorProfile::CrazyflieGeneralPurpose);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_NEAR(r.rmse_xy_m, c.kalman_core_gp_xy_m, 0.04) << c.log;
  }
}

TEST(EvalReplayProfile, StockTwrRuleDropsWhatTheLocoDeckWould) {
  const ReplayResult r = replay(kCases[2].log, kCases[2].survey, est::EstimatorProfile::CrazyflieStock);
  ASSERT_TRUE(r.error.empty()) << r.error;
  // The host harness with the same 32-sample 4σ rule: 5 817 fused, 20 dropped (the first of each
  // anchor while its history fills, and the outliers).
  EXPECT_EQ(r.fused[static_cast<int>(est::Source::Range)], 5817u);
  EXPECT_EQ(r.rejected[static_cast<int>(est::Source::Range)], 20u);
}

}  // namespace
}  // namespace landloc::eval
