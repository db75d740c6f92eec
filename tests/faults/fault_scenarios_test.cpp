// SPDX-License-Identifier: MIT
// The fault scenarios of scenarios/faults/ (issue 7), flown with a shortened circle: each mission
// completes (or stops with a stated reason), no EKF diverges, the localization stays bounded
// next to the fault-free twin on the same seed, and the fault did what it says. The full-length
// degradation table comes from `landloc faults scenarios/faults --out DIR` (README).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/mission.hpp"
#include "sim/scenario.hpp"

namespace landloc::sim {
namespace {

constexpr double kCircleS = 12.0;

struct Flown {
  MissionResult faulty, clean;
};

Flown fly(const std::string& name) {
  const ScenarioResult s = load_scenario(std::string(LANDLOC_SOURCE_DIR) + "/scenarios/faults/" + name + ".yaml");
  EXPECT_TRUE(s.ok) << s.error;
  MissionConfig c = s.config;
  c.circle_duration_s = kCircleS;
  MissionConfig clean = c;
  clean.channel = ChannelParams{};
  clean.faults = FaultConfig{};
  return {run_mission(c), run_mission(clean)};
}

// RMS and worst 3D error of every MD over its own evaluation window.
struct Errors {
  double rmse = NAN, worst = 0;
};
Errors errors(const MissionResult& r) {
  Errors e;
  double se = 0;
  int k = 0;
  for (const auto& md : r.mds) {
    for (const auto& x : md.log) {
      if (x.t_s < md.eval_from_s || x.t_s > md.eval_to_s) continue;
      const double d = (x.estimate - x.truth).norm();
      se += d * d;
      ++k;
      e.worst = std::isfinite(d) ? std::max(e.worst, d) : INFINITY;
    }
  }
  if (k > 0) e.rmse = std::sqrt(se / k);
  return e;
}

int ranges_from(const MdOutcome& md, int anchor, double from_s, double to_s) {
  return static_cast<int>(std::count_if(md.range_log.begin(), md.range_log.end(), [&](const RangeSample& x) {
    return x.anchor_id == anchor && x.t_s >= from_s && x.t_s <= to_s;
  }));
}

// Completed, not diverged, and within `ratio` × the clean twin's l-RMSE + 3 cm.
void expect_bounded(const Flown& f, double ratio, double worst_m = 0.7) {
  ASSERT_TRUE(f.faulty.error.empty()) << f.faulty.error;
  ASSERT_TRUE(f.clean.error.empty()) << f.clean.error;
  const Errors a = errors(f.faulty), b = errors(f.clean);
  ::testing::Test::RecordProperty("l_rmse_fault_m", std::to_string(a.rmse));
  ::testing::Test::RecordProperty("l_rmse_clean_m", std::to_string(b.rmse));
  EXPECT_LT(a.worst, worst_m) << "an estimate diverged";
  EXPECT_LT(a.rmse, ratio * b.rmse + 0.03) << "fault " << a.rmse << " m vs clean " << b.rmse << " m";
}

int all_ranges(const MissionResult& r) {
  int n = 0;
  for (const auto& md : r.mds) n += static_cast<int>(md.range_log.size());
  return n;
}

TEST(Fault, PacketLossTenPercent) {
  const Flown f = fly("packet_loss_10");
  expect_bounded(f, 1.3);
  EXPECT_LT(all_ranges(f.faulty), all_ranges(f.clean));
}

TEST(Fault, PacketLossThirtyPercent) {
  const Flown f = fly("packet_loss_30");
  expect_bounded(f, 1.5);
  // A 3-frame exchange survives 0.7³ ≈ 34 % of the time (each frame 30 % lost).
  const double kept = static_cast<double>(all_ranges(f.faulty)) / all_ranges(f.clean);
  EXPECT_GT(kept, 0.2);
  EXPECT_LT(kept, 0.5);
}

TEST(Fault, NlosOutliersOnFivePercent) { expect_bounded(fly("nlos_5"), 1.3); }
TEST(Fault, NlosOutliersOnFifteenPercent) { expect_bounded(fly("nlos_15"), 1.5); }

TEST(Fault, CrystalOffsetsOfFortyPpm) {
  // DS-TWR cancels the clock offsets to first order: the error must not grow.
  expect_bounded(fly("crystal_40ppm"), 1.2);
}

TEST(Fault, ForeignFramesAtOneKilohertz) {
  for (const char* kind : {"foreign_bad_control_byte", "foreign_unknown_type", "foreign_bad_length"}) {
    SCOPED_TRACE(kind);
    const Flown f = fly(kind);
    expect_bounded(f, 1.4);
    // Foreign frames occupy the air: fewer exchanges complete, but a good share still does.
    const double kept = static_cast<double>(all_ranges(f.faulty)) / all_ranges(f.clean);
    EXPECT_GT(kept, 0.15);
    EXPECT_LT(kept, 0.9);
  }
}

TEST(Fault, AMissionDroneJoinsLate) {
  const Flown f = fly("md_joins_late");
  expect_bounded(f, 1.3);
  const MdOutcome& late = f.faulty.mds.back();
  ASSERT_TRUE(late.joined_late);
  const double join = f.faulty.serving_from_s + 10.0;
  ASSERT_FALSE(late.range_log.empty());
  EXPECT_GE(late.range_log.front().t_s, join);  // powered off before
  EXPECT_GT(late.eval_from_s, f.faulty.circle_from_s + 9.0);
  // After AD0's broadcast every AD polls it: ranges from all four during its circle.
  for (int i = 0; i < 4; ++i) EXPECT_GT(ranges_from(late, i, late.eval_from_s, late.eval_to_s), 50) << "AD" << i;
}

TEST(Fault, AnAnchorDroneFailsAfterLanding) {
  const Flown f = fly("ad_fails_after_landing");
  expect_bounded(f, 1.6);
  EXPECT_TRUE(f.faulty.ads[2].failed);
  const double dead = f.faulty.serving_from_s + 5.0;
  for (const auto& md : f.faulty.mds) {
    EXPECT_EQ(ranges_from(md, 2, dead + 0.01, 1e9), 0);
    for (int i : {0, 1, 3}) EXPECT_GT(ranges_from(md, i, md.eval_from_s, md.eval_to_s), 100) << "AD" << i;
  }
}

TEST(Fault, TheScheduleLeaderAd0FailsAfterLanding) {
  const Flown f = fly("ad0_fails_after_landing");
  expect_bounded(f, 1.6);
  const double dead = f.faulty.serving_from_s + 5.0;
  for (const auto& md : f.faulty.mds) {
    EXPECT_EQ(ranges_from(md, 0, dead + 0.01, 1e9), 0);
    // The followers keep their slots without AD0: a full rate from each over the circle.
    const double rounds = (md.eval_to_s - md.eval_from_s) / 0.048;
    for (int i = 1; i < 4; ++i) EXPECT_GT(ranges_from(md, i, md.eval_from_s, md.eval_to_s), 0.8 * rounds) << "AD" << i;
  }
}

TEST(Fault, Ad0FailsBeforeTheSelfLocalizationAndAd1TakesOver) {
  const Flown f = fly("asl_leader_fails");
  expect_bounded(f, 1.6);
  EXPECT_EQ(f.faulty.asl_leader, 1);
  EXPECT_TRUE(f.faulty.ads[0].failed);
  // Three ADs in the leader's frame land near their targets and serve; AD0 is never heard.
  for (int i = 1; i < 4; ++i) {
    EXPECT_LT((f.faulty.ads[i].landed - f.faulty.ads[i].announced).head<2>().norm(), 0.6) << "AD" << i;
  }
  for (const auto& md : f.faulty.mds) EXPECT_EQ(ranges_from(md, 0, 0, 1e9), 0);
  // One leader timeout (0.5 s) later than the normal 2.48 s; three ADs range 3 pairs, not 6.
  EXPECT_GT(f.faulty.asl.coordinates_sent_us * 1e-6, 1.7);
  EXPECT_LT(f.faulty.asl.coordinates_sent_us * 1e-6, 2.5);
}

// A fault that cannot happen in the chosen system is a clear error, not a silent no-op.
TEST(Fault, ImpossibleFaultsAreRefusedWithAReason) {
  MissionConfig c;
  c.system = System::AutomaticLanding;
  c.faults.asl_leader_failure = true;
  EXPECT_NE(run_mission(c).error.find("asl_leader_failure"), std::string::npos);
  c = MissionConfig{};
  c.faults.ad_failure_index = 4;
  EXPECT_NE(run_mission(c).error.find("ad_failure.index"), std::string::npos);
  c = MissionConfig{};
  c.mission_drones = 1;
  c.faults.late_md_join_s = 3;
  EXPECT_NE(run_mission(c).error.find("late_md_join_s"), std::string::npos);
}

}  // namespace
}  // namespace landloc::sim
