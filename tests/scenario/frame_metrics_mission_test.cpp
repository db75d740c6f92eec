// SPDX-License-Identifier: MIT
// The frame metrics of a whole mission (apps/landloc/experiment: anchor_frame_error_m and
// l_rmse_aligned_m, eval/frame_metrics.hpp): a short self-localizing mission, whose frame is fixed
// by the leader's nominal take-off point and so sits off the truth, and an ideal landing, whose
// anchors announce where they stand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "apps/landloc/experiment.hpp"
#include "sim/mission.hpp"

namespace landloc {
namespace {

TEST(FrameMetricsMission, SelfLocalizingFrameErrorIsTheAnchorsOffsetAndAlignmentRemovesIt) {
  sim::MissionConfig c;
  c.system = sim::System::SelfLocalizing;
  c.mission_drones = 2;
  c.seed = 3;
  c.circle_duration_s = 12.0;
  const sim::MissionResult r = sim::run_mission(c);
  std::string error;
  const auto m = app::measure(r, &error);
  ASSERT_TRUE(m) << error;
  ASSERT_TRUE(m->anchor_frame_error_m && m->l_rmse_aligned_m);
  double sq = 0;
  for (const auto& ad : r.ads) sq += (ad.announced - ad.landed).squaredNorm();
  EXPECT_NEAR(*m->anchor_frame_error_m, std::sqrt(sq / static_cast<double>(r.ads.size())), 1e-12);
  EXPECT_GT(*m->anchor_frame_error_m, 0.02);  // dead-reckoned landing: cm to dm off
  // The best alignment can only reduce the error, and a frame off by dm leaves the MDs' own error.
  EXPECT_LT(*m->l_rmse_aligned_m, m->l_rmse_m);
  EXPECT_LT(*m->l_rmse_aligned_m, 0.2);

  const auto row = app::aggregate(c.system, 2, {*m, *m});
  EXPECT_DOUBLE_EQ(row["anchor_frame_error_m"]["mean"].get<double>(), *m->anchor_frame_error_m);
  EXPECT_DOUBLE_EQ(row["l_rmse_aligned_m"]["mean"].get<double>(), *m->l_rmse_aligned_m);
}

TEST(FrameMetricsMission, IdealLandingAnnouncesWhereTheAnchorsStand) {
  sim::MissionConfig c;
  c.system = sim::System::IdealLanding;
  c.mission_drones = 2;
  c.seed = 3;
  c.circle_duration_s = 12.0;
  std::string error;
  const auto m = app::measure(sim::run_mission(c), &error);
  ASSERT_TRUE(m) << error;
  ASSERT_TRUE(m->anchor_frame_error_m);
  EXPECT_LT(*m->anchor_frame_error_m, 1e-9);
  EXPECT_LE(*m->l_rmse_aligned_m, m->l_rmse_m + 1e-12);
}

}  // namespace
}  // namespace landloc
