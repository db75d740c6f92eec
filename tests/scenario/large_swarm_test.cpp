// SPDX-License-Identifier: MIT
// A swarm beyond the paper's 8 mission-drones (32 MDs, ids 10 … 41; shortened circle): the mission
// runs, the round stretches to 4 ADs × 32 MDs × 3 ms, and every MD hears every AD each round.
// Figures for larger swarms come from landloc_bench_swarm.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/swarm/tdma_schedule.hpp"
#include "sim/mission.hpp"

namespace landloc::sim {
namespace {

TEST(LargeSwarm, ThirtyTwoMissionDronesEachRangeWithAllFourAds) {
  MissionConfig c;
  c.system = System::IdealLanding;
  c.mission_drones = 32;
  c.seed = 5;
  c.circle_duration_s = 5.0;
  const MissionResult r = run_mission(c);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.mds.size(), 32u);
  const double round_s = swarm::TdmaSchedule{4, 32, c.slot_us}.round_period_us() * 1e-6;  // 0.384 s
  // From the first ranges (2 s before take-off) to the end of the circle's evaluation window.
  const double rounds = (r.circle_to_s - (r.circle_from_s - 6.5)) / round_s;
  for (size_t j = 0; j < r.mds.size(); ++j) {
    std::array<int, 4> per_ad{};
    for (const auto& x : r.mds[j].range_log) {
      ASSERT_LT(x.anchor_id, 4) << "MD" << j;
      if (x.t_s <= r.circle_to_s) ++per_ad[x.anchor_id];
    }
    for (int i = 0; i < 4; ++i) EXPECT_GT(per_ad[i], 0.8 * rounds) << "MD" << j << " from AD" << i;
    const auto& last = r.mds[j].log.back();
    EXPECT_TRUE(last.estimate.allFinite()) << "MD" << j;
  }
  std::vector<double> dt;
  const auto& t = r.mds[0].ranges_from_ad0_s;
  for (size_t i = 1; i < t.size(); ++i) dt.push_back(t[i] - t[i - 1]);
  ASSERT_FALSE(dt.empty());
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  EXPECT_NEAR(dt[dt.size() / 2], round_s, 0.003);
}

TEST(LargeSwarm, TheLimitIsTheSchedulesAndIsRefusedBeyond) {
  MissionConfig c;
  c.mission_drones = swarm::kMaxMissionDrones + 1;
  EXPECT_NE(run_mission(c).error.find("128"), std::string::npos);
}

}  // namespace
}  // namespace landloc::sim
